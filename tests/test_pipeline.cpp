// The whole pipeline in memory (hexdom/pipeline.hpp): the boundary resampled or kept, the frame field, the points,
// TetGen and the recombination together, on the paper's shapes and generated ones.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "fixtures.hpp"
#include "hexdom/error.hpp"
#include "hexdom/inside.hpp"
#include "hexdom/io.hpp"
#include "hexdom/pipeline.hpp"
#include "hexdom/quality.hpp"
#include "hexdom/size_field.hpp"
#include "invariants.hpp"
#include "lattice.hpp"
#include "pipeline_runs.hpp"

using namespace hexdom;

namespace {

// At h = 0.1 the curves divide into whole segments of h; at 0.08 they are split into 13 of 0.0769, and the surface
// rows and the volume lattice must take that spacing, or the rows from opposite faces meet in a seam of prisms.
TEST(Pipeline, ResampledCubeIsAlmostAllHexes) {
  for (double h : {0.1, 0.08}) {
    MeshOptions o;
    o.size = h;
    o.boundary = BoundaryMode::resample;
    const MeshResult r = mesh(read_surface(fixtures::data("paper/cube_h0.1.stl")), o);
    EXPECT_TRUE(r.resample_note.empty()) << r.resample_note;
    lattice::expect_solver_ready(r.mesh);
    EXPECT_NEAR(r.stats.volume, 1.0, 1e-9);
    std::printf("cube (h0.1 STL) resampled, h = %g: %zu vertices, %zu cells, hex ratio %.1f %% / %.1f %%\n", h,
                r.stats.vertices, r.stats.cells, 100 * r.stats.hex_ratio_number, 100 * r.stats.hex_ratio_volume);
    EXPECT_GE(r.stats.hex_ratio_volume, 0.99) << h;
    EXPECT_GE(r.stats.hex_ratio_number, 0.9) << h;
  }
}

// The same from a box of two triangles a face (a CAD export): hexahedra all through.
TEST(Pipeline, CoarseBoxIsAlmostAllHexes) {
  MeshOptions o;
  o.size = 0.25;
  const MeshResult r = mesh(fixtures::box(2, 1, 1), o);
  lattice::expect_solver_ready(r.mesh);
  EXPECT_NEAR(r.stats.volume, 2.0, 1e-9);
  std::printf("box of 12 triangles, h = 0.25: %zu cells, hex ratio %.1f %% / %.1f %%\n", r.stats.cells,
              100 * r.stats.hex_ratio_number, 100 * r.stats.hex_ratio_volume);
  EXPECT_GE(r.stats.hex_ratio_volume, 0.95);
}

// The paper's Fig. 6 case at a size the default suite can afford (3.5 k vertices): valid, conforming, the volume
// kept, the hex ratio above a floor, and the smooth order ahead of the frontal one with everything else equal.
TEST(Pipeline, ResampledCubeHemisphere) {
  MeshOptions o;
  o.size = 0.08;
  o.boundary = BoundaryMode::resample;
  const auto [r, frontal] = smooth_and_frontal(fixtures::data("paper/cube_hemisphere_h0.05.stl"), o,
                                               "cube + half-sphere resampled, h = 0.08");
  for (const MeshResult* m : {&r, &frontal}) {
    EXPECT_TRUE(m->resample_note.empty()) << m->resample_note;
    lattice::expect_solver_ready(m->mesh);
    EXPECT_NEAR(m->stats.boundary_volume, m->stats.volume, 1e-9 * m->stats.volume);
    // Within the resampling's discretisation error of the input's volume.
    EXPECT_NEAR(m->stats.volume, m->surface.volume, 5e-3 * m->surface.volume);
    lattice::expect_cells_within_limits(m->mesh);
  }
  EXPECT_GE(r.stats.hex_ratio_number, 0.60);
  EXPECT_GE(r.stats.hex_ratio_volume, 0.90);
  EXPECT_GT(r.stats.hex_ratio_number, frontal.stats.hex_ratio_number);
  EXPECT_GT(r.stats.hex_ratio_volume, frontal.stats.hex_ratio_volume);
}

// The fold limit of the candidates' quad faces is honoured at any setting, and the default (45 degrees) lets more
// hexahedra in than the first one (20) on the curved case: most lost hexes were folded by the curvature, not bad.
TEST(Pipeline, QuadFoldLimitIsHonoured) {
  MeshOptions o;
  o.size = 0.08;
  const auto [loose, tight] = mesh_as_given_and_changed(fixtures::data("paper/cube_hemisphere_h0.05.stl"), o,
                                                        [](MeshOptions& x) { x.recombine.max_warp_degrees = 20; });
  lattice::expect_cells_within_limits(loose.mesh, RecombineOptions{}.max_warp_degrees);
  lattice::expect_cells_within_limits(tight.mesh, 20);
  lattice::expect_solver_ready(tight.mesh);
  std::printf("fold limit 45: %.1f %% / %.1f %%, 20: %.1f %% / %.1f %%\n", 100 * loose.stats.hex_ratio_number,
              100 * loose.stats.hex_ratio_volume, 100 * tight.stats.hex_ratio_number,
              100 * tight.stats.hex_ratio_volume);
  EXPECT_GT(loose.stats.hex_ratio_volume, tight.stats.hex_ratio_volume + 0.02);
}

// The paper's size (h = 0.045, about 16 k vertices, the paper's Table 1 row): labelled `paper` in ctest. Conforming,
// the paper's 95.5 % by volume is reached (95.8 measured), its 81.1 % by number is not (79.7 with the second
// selection, the default; 79.0 with one: docs/benchmarks.md); the floors are what this implementation does, with
// margin.
TEST(PaperSize, CubeHemisphereSmoothBeatsFrontal) {
  MeshOptions o;
  o.size = 0.045;
  const auto [smooth, frontal] =
      smooth_and_frontal(fixtures::data("paper/cube_hemisphere_h0.05.stl"), o, "cube + half-sphere, h = 0.045");
  for (const MeshResult* m : {&smooth, &frontal}) {
    lattice::expect_solver_ready(m->mesh);
    EXPECT_GT(m->stats.vertices, 14000u);
    EXPECT_LT(m->stats.vertices, 19000u);
    lattice::expect_cells_within_limits(m->mesh);
  }
  EXPECT_GE(smooth.stats.hex_ratio_number, 0.785);
  EXPECT_GE(smooth.stats.hex_ratio_volume, 0.955);
  EXPECT_GT(smooth.stats.hex_ratio_number, frontal.stats.hex_ratio_number + 0.08);
  EXPECT_GT(smooth.stats.hex_ratio_volume, frontal.stats.hex_ratio_volume);
}

// Counted as the paper's Gmsh counts (its recombination leaves quad faces hanging against triangles unless asked):
// `--conformity none` at the paper's size. Labelled `paper`; the floors are the paper's own figures, 81.1 % / 95.5 %
// (81.7 / 95.8 measured).
TEST(PaperSize, CubeHemisphereCountedAsGmshCounts) {
  MeshOptions o;
  o.size = 0.045;
  o.recombine.conformity = Conformity::none;
  const MeshResult r = mesh(read_surface(fixtures::data("paper/cube_hemisphere_h0.05.stl")), o);
  std::printf(
      "cube + half-sphere, h = 0.045, --conformity none: %zu vertices, %zu cells, %.1f %% / %.1f %%, %zu hanging "
      "quads\n",
      r.stats.vertices, r.stats.cells, 100 * r.stats.hex_ratio_number, 100 * r.stats.hex_ratio_volume,
      r.stats.hanging_quads);
  lattice::expect_solver_ready(r.mesh, false);
  EXPECT_EQ(r.stats.non_manifold_faces, 0u);
  EXPECT_GT(r.stats.hanging_quads, 0u);  // what the count allows, and says
  EXPECT_NEAR(r.stats.volume, r.surface.volume, 5e-3 * r.surface.volume);
  EXPECT_GE(r.stats.hex_ratio_number, 0.811);
  EXPECT_GE(r.stats.hex_ratio_volume, 0.955);
}

// Finer than the paper's size the share of hexahedra grows (the layer under the half-sphere is thinner beside the
// rest): the interior must not take the half-sphere or the cube's top, whose cross field turns round the rim, for
// its flat sources (at h = 0.02 that gave 74.7 % by number; 89.0 % measured).
TEST(PaperSize, CubeHemisphereFinerHasMoreHexahedra) {
  MeshOptions o;
  o.size = 0.02;
  const MeshResult r = mesh(read_surface(fixtures::data("paper/cube_hemisphere_h0.05.stl")), o);
  std::printf("cube + half-sphere, h = 0.02: %zu vertices, %zu cells, %.1f %% / %.1f %%\n", r.stats.vertices,
              r.stats.cells, 100 * r.stats.hex_ratio_number, 100 * r.stats.hex_ratio_volume);
  lattice::expect_solver_ready(r.mesh);
  EXPECT_NEAR(r.stats.volume, r.surface.volume, 5e-3 * r.surface.volume);
  lattice::expect_cells_within_limits(r.mesh);
  EXPECT_GE(r.stats.hex_ratio_number, 0.85);
  EXPECT_GE(r.stats.hex_ratio_volume, 0.97);
}

TEST(Pipeline, GridCubeIsAlmostAllHexes) {
  MeshOptions o;
  o.size = 0.1;
  o.boundary = BoundaryMode::keep;  // the grid (n x n squares per face, quad-friendly) is the boundary
  const MeshResult r = mesh(lattice::grid_box_surface(10, 0.1), o);
  EXPECT_EQ(r.inserted_points, 729u);  // the 9^3 interior lattice, exactly
  lattice::expect_solver_ready(r.mesh);
  EXPECT_NEAR(r.stats.volume, 1.0, 1e-9);
  EXPECT_NEAR(r.stats.boundary_volume, r.stats.volume, 1e-9);
  EXPECT_GE(r.stats.hex_ratio_volume, 0.95);
  std::printf("grid cube, h = 0.1: %zu cells, hex ratio %.1f %% / %.1f %%\n", r.stats.cells,
              100 * r.stats.hex_ratio_number, 100 * r.stats.hex_ratio_volume);
}

// The paper's claim on its Fig. 6 case: ordering by smoothness gives more hexahedra than the frontal order, all else
// equal, with the input STL kept as the boundary (`--surface keep`).
TEST(Pipeline, SmoothBeatsFrontalOnTheCubeHemisphere) {
  MeshOptions o;
  o.size = 0.08;
  o.boundary = BoundaryMode::keep;
  const auto [smooth, frontal] = smooth_and_frontal(fixtures::data("paper/cube_hemisphere_h0.05.stl"), o,
                                                    "cube + half-sphere, --surface keep, h = 0.08");
  for (const MeshResult* r : {&smooth, &frontal}) {
    lattice::expect_solver_ready(r->mesh);
    EXPECT_NEAR(r->stats.boundary_volume, r->stats.volume, 1e-9 * r->stats.volume);
    // The boundary is the input's, but a boundary quad on the curved half-sphere is bilinear where the input had two
    // flat triangles: the volumes differ by that bulge only.
    EXPECT_NEAR(r->stats.volume, r->surface.volume, 2e-4 * r->surface.volume);
  }
  EXPECT_GT(smooth.stats.hex_ratio_volume, frontal.stats.hex_ratio_volume);
  EXPECT_GE(smooth.stats.hex_ratio_volume, 0.25);
}

}  // namespace

namespace {

// A user size field on the unit cube: 0.05 for x < 0.5, 0.2 beyond, as point samples, the jump let through (a
// gradation of 10; at the default 1.3 the sizes reach 0.2 only at the far face, and ideal hexahedra would give 6.4
// times the cells). The fine half gets many times the cells of the coarse one (64 for ideal hexahedra; 8.2 measured:
// the tets and pyramids of the transition layer sit on the coarse side), valid and conforming, the volume exact.
TEST(SizeField, UserFieldRefinesHalfTheCube) {
  MeshOptions o;
  o.size = 0.2;
  o.sizing.gradation = 10;
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j)
      for (int k = 0; k <= 20; ++k) {
        const Point p{i / 20.0, j / 20.0, k / 20.0};
        o.sizing.user.points.push_back(p);
        o.sizing.user.size.push_back(p[0] < 0.5 ? 0.05 : 0.2);
      }
  const MeshResult r = mesh(read_surface(fixtures::data("paper/cube_h0.1.stl")), o);
  lattice::expect_solver_ready(r.mesh);
  EXPECT_NEAR(r.stats.volume, 1.0, 1e-9);
  std::size_t fine = 0, coarse = 0;
  for (const Cell& c : r.mesh.cells) {
    double x = 0;
    for (int k = 0; k < node_count(c.type); ++k) x += r.mesh.points[c.v[k]][0] / node_count(c.type);
    ++(x < 0.5 ? fine : coarse);
  }
  std::printf(
      "cube with a user size field: %zu cells in the fine half, %zu in the coarse one; h %.3g / %.3g / %.3g, "
      "user share %.2f\n",
      fine, coarse, r.size_min, r.size_mean, r.size_max, r.size_share[static_cast<int>(SizeSource::user)]);
  EXPECT_GE(fine, 6 * coarse);
  // The smallest size is the field's, or the boundary's own spacing where it is a little finer (its curves cut into
  // whole numbers of segments, the volume points following it).
  EXPECT_LE(r.size_min, 0.05 + 1e-12);
  EXPECT_GE(r.size_min, 0.05 * 0.98);
  EXPECT_NEAR(r.size_max, 0.2, 1e-12);
  EXPECT_GT(r.size_share[static_cast<int>(SizeSource::user)], 0.3);
}

// An input kept with triangles finer than h (the half-sphere at 0.05 kept, h = 0.2) and a size source on: the volume
// points follow the boundary's spacing with a size field too, graded to the field's sizes. A lattice at the field's
// sizes against the fine triangles left 7.5 % of the cells below a scaled Jacobian of 0.1 (27.8 % hexahedra by
// volume); following them, 0.31 % (38.4 %).
TEST(SizeField, VolumePointsFollowAFineBoundaryWithASizeField) {
  MeshOptions o;
  o.size = 0.2;
  o.boundary = BoundaryMode::keep;
  o.sizing.cells_across = 1;
  const Surface s = read_surface(fixtures::data("paper/cube_hemisphere_h0.05.stl"));
  const MeshResult r = mesh(s, o);
  lattice::expect_solver_ready(r.mesh);
  EXPECT_NEAR(r.stats.volume, r.stats.boundary_volume, 1e-9 * r.stats.volume);  // the cells fill their boundary
  EXPECT_NEAR(r.stats.volume, enclosed_volume(s), 5e-3 * enclosed_volume(s));   // which slid on the input's
  const double below = static_cast<double>(r.stats.cells_below_0_1()) / static_cast<double>(r.stats.cells);
  std::printf("half-sphere kept at 0.05, h = 0.2, --cells-across 1: %zu cells, %.2f %% below 0.1, %.1f %% hex vol\n",
              r.stats.cells, 100 * below, 100 * r.stats.hex_ratio_volume);
  EXPECT_LT(below, 0.01);
  EXPECT_GT(r.stats.hex_ratio_volume, 0.33);
}

}  // namespace

namespace {

// A plate a quarter of h thick (a 1 x 1 x 0.05 box at h = 0.2) with --cells-across 3: every background node's size
// is at most a third of the thickness, and the mesh's vertices stand in at least two layers inside the plate, so at
// least three cells across it.
TEST(SizeField, ThicknessPutsThreeCellsAcrossAThinPlate) {
  Surface plate = lattice::grid_box_surface(10, 0.1);
  const double t = 0.05;
  for (Point& p : plate.points) p[2] *= t;
  MeshOptions o;
  o.size = 0.2;
  o.sizing.cells_across = 3;
  const MeshResult r = mesh(plate, o);
  lattice::expect_solver_ready(r.mesh);
  EXPECT_NEAR(r.stats.volume, t, 1e-9 * t);
  EXPECT_LE(r.size_min, t / 3 * (1 + 1e-9));
  EXPECT_GE(r.thinnest_wall_cells, 3 * (1 - 1e-9));  // the report: cells across the thinnest wall
  std::vector<int> layers;
  for (const Point& p : r.mesh.points)
    if (p[2] > 1e-9 && p[2] < t - 1e-9) layers.push_back(static_cast<int>(std::lround(p[2] / t * 12)));
  std::sort(layers.begin(), layers.end());
  layers.erase(std::unique(layers.begin(), layers.end()), layers.end());
  std::printf("plate h/4 thick, --cells-across 3: %zu cells, h %.3g / %.3g, %zu vertex levels inside (in twelfths)\n",
              r.stats.cells, r.size_min, r.size_max, layers.size());
  EXPECT_GE(layers.size(), 2u);
}

// A source that is nowhere under the global size decides nothing, and the mesh is the uniform size's, bit for bit:
// the thickness source on a sphere of radius 1 at h = 0.2 (every wall 2 thick). It used to make the field
// non-uniform all the same, and the boundary's sizes taken from it resampled the sphere otherwise.
TEST(SizeField, ASourceNowhereUnderTheGlobalSizeChangesNothing) {
  const Surface sphere = fixtures::icosphere(4);
  MeshOptions o;
  o.size = 0.2;
  o.sizing.cells_across = 0;
  const MeshResult off = mesh(sphere, o);
  o.sizing.cells_across = 1;
  const MeshResult on = mesh(sphere, o);
  EXPECT_EQ(on.mesh.points, off.mesh.points);
  ASSERT_EQ(on.mesh.cells.size(), off.mesh.cells.size());
  for (std::size_t i = 0; i < on.mesh.cells.size(); ++i) {
    EXPECT_EQ(on.mesh.cells[i].type, off.mesh.cells[i].type);
    EXPECT_EQ(on.mesh.cells[i].v, off.mesh.cells[i].v);
  }
}

// knot1's boundary at the default h moves the volume past the tolerance and is remeshed whole at h/4. With
// --size-from-boundary on the volume is meshed at h/4 on that boundary: over twice the share of the volume in
// hexahedra, on the quality floor, the boundary within the resampling's deviation of h/4 (docs/benchmarks.md, "The
// part at its boundary's size").
TEST(SizeField, APartIsMeshedAtItsBoundarysSize) {
  const std::string file = fixtures::data("real/knot1.off");
  const Surface knot = read_surface(file);
  MeshOptions o;
  o.sizing.from_boundary = false;
  o.sizing.min_cubes = 0;  // the mesh at h alone
  const MeshResult at_h = mesh(knot, o);
  o.sizing.from_boundary = true;
  const MeshResult finer = mesh(knot, o);
  EXPECT_EQ(at_h.boundary, BoundaryOutcome::remeshed) << at_h.resample_note;
  EXPECT_NEAR(at_h.boundary_size, at_h.size / 4, 1e-9 * at_h.size);
  EXPECT_FALSE(at_h.at_boundary_size);
  ASSERT_TRUE(finer.at_boundary_size) << finer.size_note;
  EXPECT_DOUBLE_EQ(finer.size, at_h.boundary_size);
  EXPECT_NE(finer.size_note.find("meshed at h = "), std::string::npos) << finer.size_note;
  lattice::expect_solver_ready(finer.mesh);
  // The volume from the cells against the input file's, read again (the result's own figures are what mesh() took
  // it by).
  const Surface input = read_valid_surface(file);
  double volume = 0;
  for (const Cell& c : finer.mesh.cells) volume += cell_volume(finer.mesh, c);
  EXPECT_NEAR(volume, enclosed_volume(input), 5e-3 * enclosed_volume(input));
  EXPECT_GE(finer.stats.hex_ratio_volume, 2 * at_h.stats.hex_ratio_volume);
  std::size_t poor = 0, under = 0;
  for (const Cell& c : finer.mesh.cells) {
    const double q = scaled_jacobian(finer.mesh, c);
    poor += q < 0.1, under += q < 0.02;
  }
  EXPECT_EQ(under, 0u);
  EXPECT_LE(static_cast<double>(poor), 5e-3 * static_cast<double>(finer.stats.cells));
  std::vector<Point> corners;
  for (const BoundaryFace& f : finer.mesh.boundary)
    for (int k = 0; k < f.size; ++k) corners.push_back(finer.mesh.points[f.v[k]]);
  EXPECT_LT(InsideTest(input).farthest(corners), 1e-6 * finer.size);  // the boundary's vertices on the input
  std::printf("knot1: %.1f %% of the volume in hexahedra at h = %.4g, %.1f %% at h = %.4g\n",
              100 * at_h.stats.hex_ratio_volume, at_h.size, 100 * finer.stats.hex_ratio_volume, finer.size);
}

// pinion holds 493 cubes of the default h: with --min-cubes 2000 (the default) it is meshed at the size that makes
// 2,000 too, and that mesh is kept, on the quality floor with over 1.5 times the share of the volume in hexahedra
// (39.4 -> 64.3 %); with --min-cubes 0 h stays.
TEST(SizeField, APartWithFewCubesIsMeshedFiner) {
  const std::string file = fixtures::data("real/pinion.off");
  const Surface pinion = read_surface(file);
  MeshOptions o;
  o.sizing.min_cubes = 0;
  const MeshResult at_h = mesh(pinion, o);
  o.sizing.min_cubes = 2000;
  const MeshResult finer = mesh(pinion, o);
  EXPECT_FALSE(at_h.at_boundary_size);
  EXPECT_LT(at_h.estimate.cubes, 2000);
  EXPECT_NEAR(finer.size, at_h.size * std::cbrt(at_h.estimate.cubes / 2000), 1e-9 * at_h.size);
  EXPECT_NE(finer.size_note.find("kept at h = "), std::string::npos) << finer.size_note;
  lattice::expect_solver_ready(finer.mesh);
  const Surface input = read_valid_surface(file);
  double volume = 0;
  std::size_t poor = 0, under = 0;
  for (const Cell& c : finer.mesh.cells) {
    volume += cell_volume(finer.mesh, c);
    const double q = scaled_jacobian(finer.mesh, c);
    poor += q < 0.1, under += q < 0.02;
  }
  EXPECT_NEAR(volume, enclosed_volume(input), 5e-3 * enclosed_volume(input));
  EXPECT_EQ(under, 0u);
  EXPECT_LE(static_cast<double>(poor), 5e-3 * static_cast<double>(finer.stats.cells));
  EXPECT_GE(finer.stats.hex_ratio_volume, 1.5 * at_h.stats.hex_ratio_volume);
}

// The curvature source on a sphere of radius 1 at h = 0.4: h <= R * 5 degrees on the surface, so the boundary is
// resampled within the 0.5 % volume rule where the uniform size is not (at 10 degrees: -1.28 %, still refused).
TEST(SizeField, CurvatureRefinesASphere) {
  const Surface sphere = fixtures::icosphere(4);
  MeshOptions o;
  o.size = 0.4;
  const MeshResult uniform = mesh(sphere, o);
  o.sizing.curvature_angle = 5;
  const MeshResult curved = mesh(sphere, o);
  std::printf("sphere at h = 0.4: uniform %s (%s), with --curvature-angle 5 %s (%s); h %.3g / %.3g\n",
              boundary_outcome_name(uniform.boundary), uniform.resample_note.c_str(),
              boundary_outcome_name(curved.boundary), curved.resample_note.c_str(), curved.size_min, curved.size_max);
  lattice::expect_solver_ready(curved.mesh);
  EXPECT_LE(curved.size_min, 5 * pi / 180 * 1.05);
  EXPECT_EQ(curved.boundary, BoundaryOutcome::resampled) << curved.resample_note;
}

}  // namespace

namespace {

// A sphere of radius 1 at h = 0.2 (no flat face): grown from its curved boundary, the interior frames are a
// patchwork of the boundary's, and hexahedra stop at every seam; from the solid's principal axes (the default when
// there is no flat region) the interior is one lattice.
TEST(Pipeline, ASphereIsOneLatticeInside) {
  const Surface sphere = fixtures::icosphere(4);
  MeshOptions o;
  o.size = 0.2;
  const MeshResult by_default = mesh(sphere, o);
  o.frames.init = FrameInit::smoothest;
  const MeshResult grown = mesh(sphere, o);
  std::printf("sphere at h = 0.2: %.1f %% hexahedra by volume (%zu cells), grown from the boundary %.1f %% (%zu)\n",
              100 * by_default.stats.hex_ratio_volume, by_default.stats.cells, 100 * grown.stats.hex_ratio_volume,
              grown.stats.cells);
  lattice::expect_solver_ready(by_default.mesh);
  EXPECT_GE(by_default.stats.hex_ratio_volume, 0.5);
  EXPECT_GE(by_default.stats.hex_ratio_volume, grown.stats.hex_ratio_volume + 0.1);
  EXPECT_LE(by_default.stats.cells_below_0_1(), by_default.stats.cells / 200);  // the quality floor of the real parts
  EXPECT_GE(by_default.stats.worst_quality(), 0.02);
}

}  // namespace
