// Boundary resampling: a valid, watertight boundary of the same topology, on the input surface, features kept.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "fixtures.hpp"
#include "hexdom/boundary_resample.hpp"
#include "hexdom/inside.hpp"
#include "hexdom/io.hpp"
#include "hexdom/pipeline.hpp"
#include "hexdom/validate.hpp"
#include "invariants.hpp"
#include "resample/patch_cuts.hpp"
#include "resample/patch_map.hpp"
#include "resample/patch_triangulation.hpp"
#include "resample/surface_delaunay.hpp"

using namespace hexdom;

namespace {

ResampledBoundary resample(const Surface& s, double h, bool remesh_kept = false) {
  const FeatureGraph f = detect_features(s);
  const SurfaceCrossField c = solve_cross_field(s, f);
  ResampleOptions o;
  o.size = h;
  o.remesh_kept = remesh_kept;
  return resample_boundary(s, f, c, o);
}

// Largest distance from the points of `a` to the surface `b`.
double one_sided(const Surface& a, const Surface& b) {
  const InsideTest on_b(b);
  double worst = 0;
  for (const Point& p : a.points) worst = std::max(worst, on_b.distance(p));
  return worst;
}

TEST(BoundaryResample, CubeFacesBecomeGrids) {
  const Surface cube = read_valid_surface(fixtures::data("paper/cube_h0.1.stl"));
  const ResampledBoundary r = resample(cube, 0.1);
  ASSERT_TRUE(r.resampled) << r.why_not;
  Surface s = r.surface;
  const SurfaceReport rep = check_surface(s);
  EXPECT_TRUE(rep.valid()) << rep.refusal;
  EXPECT_EQ(rep.genus, 0);
  EXPECT_EQ(rep.flipped_triangles, 0u);
  EXPECT_NEAR(rep.volume, 1.0, 1e-12);  // planar faces: the new boundary is the cube exactly
  // A regular 10 x 10 grid on every face has 8 + 12*9 + 6*81 = 602 points.
  EXPECT_EQ(r.curve_points, 8u + 12u * 9u);
  EXPECT_EQ(s.points.size(), 602u);
  EXPECT_EQ(r.patch_points, 6u * 81u);
  EXPECT_GT(rep.min_angle, 30.0);  // near right isosceles pairs
  EXPECT_GE(quad_pairing_ratio(r.surface), 0.99);
  EXPECT_LT(one_sided(s, cube), 1e-12);
  EXPECT_LT(one_sided(cube, s), 1e-12);
}

// A box as CAD programs export it, two triangles a face: every vertex is a corner, whose cross is a compromise
// between three faces (diagonal to each); the faces' points still line up with their edges.
TEST(BoundaryResample, TwoTrianglesAFaceBecomeGrids) {
  const Surface box = fixtures::box(2, 1, 1);
  const ResampledBoundary r = resample(box, 0.25);
  ASSERT_TRUE(r.resampled) << r.why_not;
  // Edges of 2 take 7 points, edges of 1 three; the four 2 x 1 faces a 7 x 3 grid inside, the two 1 x 1 a 3 x 3.
  EXPECT_EQ(r.curve_points, 8u + 4u * 7u + 8u * 3u);
  EXPECT_EQ(r.patch_points, 4u * 21u + 2u * 9u);
  EXPECT_GE(quad_pairing_ratio(r.surface), 0.99);
  Surface s = r.surface;
  const SurfaceReport rep = check_surface(s);
  EXPECT_TRUE(rep.valid()) << rep.refusal;
  EXPECT_NEAR(rep.volume, 2.0, 1e-12);
}

TEST(BoundaryResample, CubeHemisphereKeepsTheRimAndTheShape) {
  const Surface input = read_valid_surface(fixtures::data("paper/cube_hemisphere_h0.05.stl"));
  const double h = 0.08;
  const ResampledBoundary r = resample(input, h);
  ASSERT_TRUE(r.resampled) << r.why_not;
  Surface s = r.surface;
  const SurfaceReport rep = check_surface(s);
  EXPECT_TRUE(rep.valid()) << rep.refusal;
  EXPECT_EQ(rep.genus, 0);
  EXPECT_EQ(rep.components, 1u);
  // Every new point is on the input surface; the input is within a tenth of h of the new one.
  EXPECT_LT(one_sided(s, input), 1e-9);
  const double back = one_sided(input, s);
  std::printf("cube + half-sphere, h = %g: %zu points (%zu on curves), input to new surface %.3g h\n", h,
              s.points.size(), r.curve_points, back / h);
  EXPECT_LT(back, 0.1 * h);
  const double pairing = quad_pairing_ratio(r.surface);
  std::printf("quad-pairing ratio: %.1f %% (input %.1f %%)\n", 100 * pairing, 100 * quad_pairing_ratio(input));
  EXPECT_GE(pairing, 0.90);
  // The rim circle (centre (0.5, 0.5, 1), radius 0.5) is kept as a chain of mesh edges: its points are curve points.
  std::size_t on_rim = 0;
  for (std::size_t i = 0; i < r.curve_points; ++i) {
    const Point& p = r.surface.points[i];  // (check_surface renumbers its copy)
    if (std::fabs(p[2] - 1) < 1e-9 && std::fabs(std::hypot(p[0] - 0.5, p[1] - 0.5) - 0.5) < 1e-3) ++on_rim;
  }
  EXPECT_NEAR(static_cast<double>(on_rim), 3.14159 / h, 2.0);
}

// A cylinder's side (two border loops) is cut by two seams into two disks, each resampled; the result is a valid
// closed surface of the same genus whose circles are still chains of edges.
// The boundary's queue takes the seed as the volume's does: another tie-break order gives other points, the same
// seed the same ones, and every order a valid closed surface.
TEST(BoundaryResample, SeedChangesTheOrderNotTheValidity) {
  const Surface input = read_surface(fixtures::data("paper/cube_hemisphere_h0.05.stl"));
  SurfaceOptions o;
  o.resample.size = 0.08;
  const SurfaceResult by_age = hexdom::resample(input, o);
  o.resample.seed = 7;
  const SurfaceResult seeded = hexdom::resample(input, o), again = hexdom::resample(input, o);
  ASSERT_TRUE(by_age.result.resampled && seeded.result.resampled);
  EXPECT_EQ(seeded.result.surface.points, again.result.surface.points);
  EXPECT_NE(seeded.result.surface.points, by_age.result.surface.points);
  Surface s = seeded.result.surface;
  EXPECT_TRUE(check_surface(s).valid());
}

TEST(BoundaryResample, CutsACylinderSideIntoDisks) {
  Surface cyl = fixtures::cylinder(32, 4);
  ASSERT_TRUE(check_surface(cyl).valid());
  const ResampledBoundary r = resample(cyl, 0.15);
  ASSERT_TRUE(r.resampled) << r.why_not;
  EXPECT_EQ(r.seams, 2u);
  Surface out = r.surface;
  const SurfaceReport rep = check_surface(out);
  EXPECT_TRUE(rep.valid()) << rep.refusal;
  EXPECT_EQ(rep.genus, 0);
  const FeatureGraph g = detect_features(r.surface);
  EXPECT_EQ(g.patch_count, 3) << "the caps and the side: seams are not sharp";
  EXPECT_GE(quad_pairing_ratio(r.surface), 0.8);
}

// The seams themselves: the side's two circles joined twice, the side split into two patches, every circle cut at
// the seams' ends (two arcs each), the ends corners.
TEST(PatchCuts, TwoSeamsSplitACylinderSide) {
  const Surface cyl = fixtures::cylinder(32, 4);
  FeatureGraph f = detect_features(cyl);
  ASSERT_EQ(f.patch_count, 3);
  const std::size_t curves_before = f.curves.size();
  ASSERT_EQ(add_seams(cyl, f), 2u);
  EXPECT_EQ(f.patch_count, 4);
  EXPECT_EQ(f.curves.size(), curves_before + 2 + 2) << "each circle in two arcs, plus the two seams";
  for (const auto& c : f.curves) {
    EXPECT_TRUE(f.is_corner[c.front()]) << "every curve ends at a corner";
    EXPECT_TRUE(f.is_corner[c.back()]);
  }
  // A cube's faces are planar: nothing to cut.
  const Surface cube = read_valid_surface(fixtures::data("paper/cube_h0.1.stl"));
  FeatureGraph g = detect_features(cube);
  EXPECT_EQ(add_seams(cube, g), 0u);
}

// Is patch p a disk: Euler characteristic 1, and its border edges one loop through which each border vertex passes
// once.
bool patch_is_disk(const Surface& s, const FeatureGraph& f, int p) {
  std::map<std::array<int, 2>, int> edges;
  std::set<int> vertices;
  long faces = 0;
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    if (f.patch[t] != p) continue;
    ++faces;
    for (int k = 0; k < 3; ++k) {
      const int a = s.triangles[t][k], b = s.triangles[t][(k + 1) % 3];
      ++edges[{std::min(a, b), std::max(a, b)}];
      vertices.insert(a);
    }
  }
  std::map<int, std::vector<int>> border;
  for (const auto& [e, n] : edges)
    if (n == 1) border[e[0]].push_back(e[1]), border[e[1]].push_back(e[0]);
  if (static_cast<long>(vertices.size()) - static_cast<long>(edges.size()) + faces != 1 || border.empty()) return false;
  for (const auto& [v, next] : border)
    if (next.size() != 2) return false;
  // Walk the loop from one border vertex: it must come back having seen them all.
  int prev = border.begin()->first, at = border.begin()->second[0];
  std::size_t steps = 1;
  while (at != border.begin()->first && steps <= border.size()) {
    const int next = border[at][0] == prev ? border[at][1] : border[at][0];
    prev = at, at = next, ++steps;
  }
  return steps == border.size();
}

// Charts: a sphere (one closed patch, no border) and a knot (a handle) are cut into disks of about (8 h)^2; every
// curve runs from corner to corner through none, with one pair of patches along its whole length (the resampling
// reads a curve's sides from its first edge).
TEST(PatchCuts, ChartsCutClosedPatchesIntoDisks) {
  const Surface sphere = fixtures::icosphere(4);
  const Surface knot = read_valid_surface(fixtures::data("real/knot1.off"));
  for (const Surface* s : {&sphere, &knot}) {
    FeatureGraph f = detect_features(*s);
    ASSERT_EQ(f.patch_count, 1);
    EXPECT_FALSE(patch_is_disk(*s, f, 0));
    EXPECT_EQ(add_seams(*s, f), 0u) << "no border loop to join";
    EXPECT_GT(add_charts(*s, f, 0.1), 0u);
    EXPECT_GE(f.patch_count, 4);
    for (int p = 0; p < f.patch_count; ++p) EXPECT_TRUE(patch_is_disk(*s, f, p)) << "chart " << p;
    std::map<std::array<int, 2>, std::vector<int>> sides;
    for (std::size_t t = 0; t < s->triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) {
        const int a = s->triangles[t][k], b = s->triangles[t][(k + 1) % 3];
        sides[{std::min(a, b), std::max(a, b)}].push_back(f.patch[t]);
      }
    for (const auto& c : f.curves) {
      EXPECT_TRUE(f.is_corner[c.front()] && f.is_corner[c.back()]) << "every curve ends at corners";
      for (std::size_t i = 1; i + 1 < c.size(); ++i) EXPECT_FALSE(f.is_corner[c[i]]) << "and passes none";
      std::set<std::pair<int, int>> pairs;
      for (std::size_t i = 1; i < c.size(); ++i) {
        const auto& two = sides[{std::min(c[i - 1], c[i]), std::max(c[i - 1], c[i])}];
        ASSERT_EQ(two.size(), 2u);
        EXPECT_NE(two[0], two[1]) << "a seam separates two charts";
        pairs.insert({std::min(two[0], two[1]), std::max(two[0], two[1])});
      }
      EXPECT_EQ(pairs.size(), 1u);
    }
  }
}

// The sphere cut into charts resamples whole: valid, genus 0, within 0.2 h of the input both ways, the volume within
// 0.5 %, and its hexahedra fill most of the ball (76.8 % measured, 76.9 % with the input's triangles kept: with the
// interior one lattice along the principal axes, the boundary's points matter little there).
TEST(BoundaryResample, ClosedSphereResamplesInCharts) {
  const Surface sphere = fixtures::icosphere(4);
  const double h = 0.1;
  const ResampledBoundary r = resample(sphere, h);
  ASSERT_TRUE(r.resampled) << r.why_not;
  EXPECT_EQ(r.kept_patches, 0u) << r.why_not;
  EXPECT_GT(r.seams, 0u);
  Surface s = r.surface;
  const SurfaceReport rep = check_surface(s);
  EXPECT_TRUE(rep.valid()) << rep.refusal;
  EXPECT_EQ(rep.genus, 0);
  EXPECT_LT(one_sided(s, sphere), 0.2 * h);
  EXPECT_LT(one_sided(sphere, s), 0.2 * h);
  Surface in = sphere;
  const double volume = check_surface(in).volume;
  EXPECT_NEAR(rep.volume, volume, 5e-3 * volume);
  EXPECT_GE(quad_pairing_ratio(r.surface), 0.8);
  // Deterministic: the same charts, points and triangles again.
  const ResampledBoundary again = resample(sphere, h);
  EXPECT_EQ(again.surface.points, r.surface.points);
  EXPECT_EQ(again.surface.triangles, r.surface.triangles);

  MeshOptions o;
  o.size = h;
  const MeshResult resampled = mesh(sphere, o);
  o.boundary = BoundaryMode::keep;
  const MeshResult kept = mesh(sphere, o);
  EXPECT_TRUE(resampled.resample_note.empty()) << resampled.resample_note;
  lattice::expect_solver_ready(resampled.mesh);
  EXPECT_NEAR(resampled.stats.volume, volume, 5e-3 * volume);
  std::printf("sphere, h = %g: resampled in charts %.1f %% / %.1f %%, input kept %.1f %% / %.1f %%\n", h,
              100 * resampled.stats.hex_ratio_number, 100 * resampled.stats.hex_ratio_volume,
              100 * kept.stats.hex_ratio_number, 100 * kept.stats.hex_ratio_volume);
  EXPECT_GE(resampled.stats.hex_ratio_volume, 0.7);
}

// An M3 screw at h = 0.22 (a little under half its 0.5 pitch): a thread flank winds round the screw and unrolls onto
// itself in any map. Cut into charts when its map fails, it resamples with the rest — four fifths of the area
// (without the charts the whole input was kept: 35 % resampled) — valid, the same genus, within 0.2 h of the input.
TEST(BoundaryResample, ThreadFlanksThatUnrollOntoThemselvesAreCharted) {
  const Surface screw = read_valid_surface(fixtures::data("real/M3x10_screw.stl"));
  const double h = 0.2164;
  const ResampledBoundary r = resample(screw, h);
  ASSERT_TRUE(r.resampled) << r.why_not;
  EXPECT_LT(r.kept_area, 0.25) << r.why_not;
  Surface s = r.surface;
  const SurfaceReport rep = check_surface(s);
  EXPECT_TRUE(rep.valid()) << rep.refusal;
  Surface in = screw;
  EXPECT_EQ(rep.genus, check_surface(in).genus);
  EXPECT_LT(one_sided(screw, s), 0.2 * h);
  EXPECT_LT(one_sided(s, screw), 1e-9);
}

// A knot's tube, about 2.4 h across at h = 0.1, cut into charts: chords at spacing h lose 14 % of its volume, so the
// input is kept, saying why.
TEST(BoundaryResample, FallsBackAndSaysWhy) {
  const Surface knot = read_valid_surface(fixtures::data("real/knot1.off"));
  const ResampledBoundary r = resample(knot, 0.1);
  EXPECT_FALSE(r.resampled);
  EXPECT_NE(r.why_not.find("volume"), std::string::npos) << r.why_not;
  EXPECT_EQ(r.surface.triangles.size(), knot.triangles.size());
}

double default_size(const Surface& s) {
  BoundingBox box;
  for (const Point& p : s.points) box.add(p);
  return box.diagonal() / 25;
}

// The curvature the resampling shortens its step by: about 1/R on a cylinder's side (R = 1 here), 0 on its caps.
TEST(BoundaryResample, PatchCurvatureOfACylinder) {
  Surface cyl = fixtures::cylinder(32, 4);
  check_surface(cyl);
  const FeatureGraph f = detect_features(cyl);
  std::vector<std::vector<int>> tris(f.patch_count);
  for (std::size_t t = 0; t < cyl.triangles.size(); ++t) tris[f.patch[t]].push_back(static_cast<int>(t));
  int sides = 0, caps = 0;
  for (int p = 0; p < f.patch_count; ++p) {
    resampling::PatchMap map;
    resampling::map_patch(cyl, tris[p], f.is_corner, map);  // fills the numbering even when it cannot map
    const std::vector<double> kappa = resampling::patch_curvature(cyl, tris[p], map);
    ASSERT_EQ(kappa.size(), map.global.size());
    const bool flat = patch_is_planar(cyl, tris[p]);
    for (std::size_t i = 0; i < kappa.size(); ++i) {
      if (flat) {
        EXPECT_NEAR(kappa[i], 0.0, 1e-6);  // acos near 1: rounding of order 1e-8
      } else {
        EXPECT_GT(kappa[i], 0.8);   // the chord angle over the chord: 2 sin(pi/32) / (2 pi / 32) of 1/R, and more
        EXPECT_LT(kappa[i], 1.25);  // along the axis the normals agree
      }
    }
    (flat ? caps : sides) += 1;
  }
  EXPECT_EQ(caps, 2);
  EXPECT_GE(sides, 1);
}

// A closed feature curve (a hole's rim, 64 vertices on a circle of radius R) is cut into enough segments that its
// chords stay within 0.15 h of the circle, down to segments of h / 2; a rim of radius h or more keeps about h.
TEST(BoundaryResample, BendingCurvesAreCutFiner) {
  const double h = 1.0, pi = 3.14159265358979323846;
  for (double R : {0.2, 0.3, 0.4, 0.6, 1.0, 2.0}) {
    Surface s;
    std::vector<int> chain;
    for (int i = 0; i < 64; ++i) {
      s.points.push_back({R * std::cos(2 * pi * i / 64), R * std::sin(2 * pi * i / 64), 0});
      chain.push_back(i);
    }
    chain.push_back(0);
    const double length = 64 * 2 * R * std::sin(pi / 64);
    const resampling::CurveSegments cut = resampling::curve_segments(s, chain, length, h);
    const double sagitta = R * (1 - std::cos(pi / cut.count));
    if (length / cut.count > 0.5 * h + 1e-9) EXPECT_LE(sagitta, 0.15 * h) << "R = " << R;
    EXPECT_GE(length / cut.count, 0.5 * h * (1 - 1.0 / cut.count)) << "R = " << R;  // the ceiling of length / (h/2)
    const int plain = std::max(3, static_cast<int>(std::lround(length / h)));       // segments of about h
    EXPECT_EQ(cut.bent, cut.count > plain) << "R = " << R;
    if (R >= 1.0) EXPECT_FALSE(cut.bent) << "R = " << R;
    if (R == 0.4 || R == 0.6) EXPECT_TRUE(cut.bent) << "R = " << R;  // about h each would stray 0.2 h, 0.18 h
  }
}

// A kite whose long diagonal is the triangulation's edge: its corners across it are 147 degrees each in space, so it
// is flipped to the short one; not when the edge is a border segment, nor when the quad is not convex in the plane
// (the flipped pair would fold there).
TEST(BoundaryResample, PlaneTriangulationFlipsToDelaunayOnTheSurface) {
  const std::vector<Point> xyz{{-1, 0, 0}, {1, 0, 0}, {0, 0.3, 0.1}, {0, -0.3, 0.1}};
  auto space = [&](int i) { return xyz[i]; };
  auto plane_of = [](const std::vector<resampling::P2>& uv) { return [uv](int i) { return uv[i]; }; };
  const std::vector<resampling::P2> same{{-1, 0}, {1, 0}, {0, 0.3}, {0, -0.3}};
  const std::vector<resampling::P2> bent{{-1, 0}, {1, 0}, {0, 0.3}, {-3, -0.3}};  // p0 inside the quad's hull
  const std::vector<std::array<int, 3>> kite{{0, 1, 2}, {1, 0, 3}};
  std::vector<std::array<int, 3>> faces = kite;
  EXPECT_EQ(resampling::flip_to_surface_delaunay(faces, plane_of(same), space, {}), 1u);
  for (const auto& f : faces) {
    EXPECT_TRUE(std::count(f.begin(), f.end(), 2) && std::count(f.begin(), f.end(), 3));
    EXPECT_EQ(CGAL::orientation(same[f[0]], same[f[1]], same[f[2]]), CGAL::LEFT_TURN);
  }
  faces = kite;
  EXPECT_EQ(resampling::flip_to_surface_delaunay(faces, plane_of(same), space, {{1, 0}}), 0u);
  EXPECT_EQ(faces, kite);
  faces = kite;
  EXPECT_EQ(resampling::flip_to_surface_delaunay(faces, plane_of(bent), space, {}), 0u);
  EXPECT_EQ(faces, kite);
}

// A square patch over a bump: the bump's top (0.3 above the corners' plane) is added, a point 0.086 from the faces
// then over it is not (tolerance 0.1), nor one outside the border.
TEST(BoundaryResample, PatchTriangulationAddsTheInputVerticesThatStray) {
  resampling::PatchPoints square, extras;
  for (const auto& [u, v] : std::vector<std::pair<double, double>>{{0, 0}, {1, 0}, {1, 1}, {0, 1}}) {
    square.uv.emplace_back(u, v);
    square.xyz.push_back({u, v, 0});
  }
  square.constraints = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  extras.uv = {{0.25, 0.5}, {0.5, 0.5}, {1.5, 0.5}};
  extras.xyz = {{0.25, 0.5, 0.05}, {0.5, 0.5, 0.3}, {1.5, 0.5, 1.0}};
  const resampling::PatchTriangulation flat = resampling::triangulate_patch(square, extras, 0.4);
  EXPECT_TRUE(flat.why_not.empty());
  EXPECT_TRUE(flat.added.empty());
  EXPECT_EQ(flat.faces.size(), 2u);
  const resampling::PatchTriangulation t = resampling::triangulate_patch(square, extras, 0.1);
  ASSERT_TRUE(t.why_not.empty()) << t.why_not;
  ASSERT_EQ(t.added, std::vector<int>{1});
  EXPECT_EQ(t.faces.size(), 4u);
  for (const auto& f : t.faces) {
    EXPECT_NE(std::find(f.begin(), f.end(), 4), f.end());  // every face around the added point
    EXPECT_GT(CGAL::orientation(f[0] < 4 ? square.uv[f[0]] : extras.uv[1], f[1] < 4 ? square.uv[f[1]] : extras.uv[1],
                                f[2] < 4 ? square.uv[f[2]] : extras.uv[1]),
              0);
  }
}

// Two points at one place and two border segments crossing in one patch: the vertex count comes out right, but the
// crossing's vertex has no number — refused, not triangulated (TR12J at h = 7.8 and femur at h = 0.011 crashed on
// it). A bow-tie border 0-1-2-3 crosses itself at (0.5, 0.5); points 4 and 5 coincide.
TEST(BoundaryResample, PatchTriangulationRefusesACrossingHiddenByADuplicate) {
  resampling::PatchPoints bow;
  for (const auto& [u, v] :
       std::vector<std::pair<double, double>>{{0, 0}, {1, 1}, {1, 0}, {0, 1}, {0.5, 2}, {0.5, 2}}) {
    bow.uv.emplace_back(u, v);
    bow.xyz.push_back({u, v, 0});
  }
  bow.constraints = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  const resampling::PatchTriangulation t = resampling::triangulate_patch(bow, {}, 0.1);
  EXPECT_TRUE(t.faces.empty());
  EXPECT_NE(t.why_not.find("two sampled points at one place"), std::string::npos) << t.why_not;
  bow.uv.pop_back();
  bow.xyz.pop_back();
  const resampling::PatchTriangulation crossing = resampling::triangulate_patch(bow, {}, 0.1);
  EXPECT_TRUE(crossing.faces.empty());
  EXPECT_NE(crossing.why_not.find("crosses itself"), std::string::npos) << crossing.why_not;
}

// Fandisk and t20 (Gmsh's tutorial part: the sides of its holes are cut by seams into strips, which unroll flat
// in the least-squares conformal map) at their default sizes: resampled whole, within the 0.2 h of the
// input both ways, the same genus, pairing into quads.
void expect_resampled_whole(const char* file, int genus, double pairing) {
  const Surface input = read_valid_surface(fixtures::data(file));
  const double h = default_size(input);
  const ResampledBoundary r = resample(input, h);
  ASSERT_TRUE(r.resampled) << r.why_not;
  EXPECT_EQ(r.kept_patches, 0u) << r.why_not;
  EXPECT_LE(one_sided(input, r.surface), 0.2 * h);
  EXPECT_LE(one_sided(r.surface, input), 1e-9 * h);
  Surface out = r.surface;
  const SurfaceReport after = check_surface(out);
  ASSERT_TRUE(after.valid()) << after.refusal;
  EXPECT_EQ(after.flipped_triangles, 0u);
  EXPECT_EQ(after.genus, genus);
  EXPECT_GE(quad_pairing_ratio(r.surface), pairing);
}

TEST(BoundaryResample, FandiskStaysWithinAFifthOfH) { expect_resampled_whole("real/fandisk.off", 0, 0.9); }
TEST(BoundaryResample, StripsOfACadPartUnrollFlat) { expect_resampled_whole("real/t20_data_gmsh.msh", 1, 0.9); }

// A CAD part (joint.off) with patches the resampling cannot take (a volume change, too coarse an h for their
// curvature): those patches keep their input triangles, and so do the curves around them; the rest is resampled. The
// result is a valid solid of the same genus and volume, and every kept triangle is there as it was.
TEST(BoundaryResample, PatchesThatCannotBeResampledKeepTheirInput) {
  const Surface input = read_valid_surface(fixtures::data("real/joint.off"));
  SurfaceReport before;
  {
    Surface copy = input;
    before = check_surface(copy);
  }
  const ResampledBoundary r = resample(input, default_size(input), false);
  ASSERT_TRUE(r.resampled) << r.why_not;
  EXPECT_GT(r.kept_patches, 0u);
  EXPECT_GT(r.kept_area, 0.0);
  EXPECT_LE(r.kept_area, 0.5);
  EXPECT_NE(r.why_not.find("keep their input"), std::string::npos) << r.why_not;
  Surface out = r.surface;
  const SurfaceReport after = check_surface(out);
  ASSERT_TRUE(after.valid()) << after.refusal;
  EXPECT_EQ(after.flipped_triangles, 0u);
  EXPECT_EQ(after.genus, before.genus);
  EXPECT_NEAR(after.volume, before.volume, 0.005 * before.volume);
  // The input's triangles found unchanged in the output (by their corner coordinates): at least the kept share.
  std::set<std::array<Point, 3>> output;
  for (const Triangle& t : r.surface.triangles) {
    std::array<Point, 3> k{r.surface.points[t[0]], r.surface.points[t[1]], r.surface.points[t[2]]};
    std::sort(k.begin(), k.end());
    output.insert(k);
  }
  double same_area = 0, area = 0;
  for (const Triangle& t : input.triangles) {
    std::array<Point, 3> k{input.points[t[0]], input.points[t[1]], input.points[t[2]]};
    const double a = 0.5 * norm(cross(k[1] - k[0], k[2] - k[0]));
    std::sort(k.begin(), k.end());
    area += a;
    if (output.count(k)) same_area += a;
  }
  EXPECT_GE(same_area / area, r.kept_area - 1e-9);
  EXPECT_LT(same_area / area, 0.9);  // and most of it is new
}

// When most of the area would keep its input, the input is kept whole, saying how much could be resampled.
TEST(BoundaryResample, MostlyKeptBoundaryKeepsTheWholeInput) {
  const Surface input = read_valid_surface(fixtures::data("real/cheese.off"));
  const ResampledBoundary r = resample(input, default_size(input), false);
  EXPECT_FALSE(r.resampled);
  EXPECT_GT(r.kept_area, 0.5);
  EXPECT_NE(r.why_not.find("of the area could be resampled"), std::string::npos) << r.why_not;
  EXPECT_EQ(r.surface.triangles.size(), input.triangles.size());
}

// What the resampling cannot map is remeshed isotropically at h: a valid solid of the input's genus, its volume
// within 70 % of the tolerance, every vertex on the input, no corner under 5 degrees, and no triangle of the input left
// where it was remeshed. `whole`: nothing could be resampled along the field (pinion), else some patches were
// (joint: the rest remeshed).
void expect_remeshed(const char* file, bool whole) {
  const Surface input = read_valid_surface(fixtures::data(file));
  const double h = default_size(input);
  const ResampledBoundary r = resample(input, h, true);
  ASSERT_TRUE(r.remeshed) << r.why_not;
  EXPECT_EQ(r.resampled, !whole) << r.why_not;
  // The remeshing made edges of the size it reports (CGAL keeps them within 4/5 .. 4/3 of the target; the median
  // well inside, the features' short segments aside).
  std::vector<double> edges;
  for (const Triangle& t : r.surface.triangles)
    for (int k = 0; k < 3; ++k) edges.push_back(norm(r.surface.points[t[k]] - r.surface.points[t[(k + 1) % 3]]));
  std::nth_element(edges.begin(), edges.begin() + edges.size() / 2, edges.end());
  EXPECT_GT(edges[edges.size() / 2], 0.6 * r.remesh_size);
  EXPECT_LT(edges[edges.size() / 2], 1.4 * r.remesh_size);
  Surface in = input, out = r.surface;
  const SurfaceReport before = check_surface(in), after = check_surface(out);
  ASSERT_TRUE(after.valid()) << after.refusal;
  EXPECT_EQ(after.flipped_triangles, 0u);
  EXPECT_EQ(after.genus, before.genus);
  EXPECT_NEAR(after.volume, before.volume, 0.0035 * before.volume);
  EXPECT_GE(after.min_angle, 5.0);
  EXPECT_LE(one_sided(r.surface, input), 1e-9 * h);
  std::set<std::array<Point, 3>> kept;
  for (const Triangle& t : input.triangles) {
    std::array<Point, 3> k{input.points[t[0]], input.points[t[1]], input.points[t[2]]};
    std::sort(k.begin(), k.end());
    kept.insert(k);
  }
  std::size_t same = 0;
  for (const Triangle& t : r.surface.triangles) {
    std::array<Point, 3> k{r.surface.points[t[0]], r.surface.points[t[1]], r.surface.points[t[2]]};
    std::sort(k.begin(), k.end());
    same += kept.count(k);
  }
  EXPECT_LT(same, r.surface.triangles.size() / 20) << same << " input triangles left";
}

TEST(BoundaryResample, UnmappablePartIsRemeshedWhole) { expect_remeshed("real/pinion.off", true); }
TEST(BoundaryResample, PatchesThatCannotBeResampledAreRemeshed) { expect_remeshed("real/joint.off", false); }

}  // namespace

namespace {

// A scan whose remeshing at one size crosses itself where the part is thinner than that size: remeshed again there,
// finer, and taken (it was refused whole before: its input kept, 32 % of the cells below 0.1).
TEST(BoundaryResample, CrossingsAreRemeshedFinerWhereTheyAre) {
  const Surface input = read_valid_surface(fixtures::data("real/armadillo.off"));
  const double h = default_size(input);
  const ResampledBoundary r = resample(input, h, true);
  ASSERT_TRUE(r.remeshed) << r.why_not;
  EXPECT_NE(r.why_not.find("down to"), std::string::npos) << r.why_not;
  Surface out = r.surface;
  const SurfaceReport after = check_surface(out);
  ASSERT_TRUE(after.valid()) << after.refusal;  // no crossing left
  EXPECT_LE(one_sided(r.surface, input), 1e-9 * h);
  // Finer only around the crossings: triangles whose longest edge is under half the remeshing's size are there,
  // and few.
  std::size_t finer = 0;
  for (const Triangle& t : r.surface.triangles) {
    double longest = 0;
    for (int k = 0; k < 3; ++k)
      longest = std::max(longest, norm(r.surface.points[t[k]] - r.surface.points[t[(k + 1) % 3]]));
    finer += longest < 0.5 * r.remesh_size;
  }
  EXPECT_GT(finer, 0u);
  EXPECT_LT(finer, r.surface.triangles.size() / 10);  // measured 5.2 %
}

// A thread remeshed at sizes much coarser than its pitch: the local rounds' relaxation meets vertices whose
// triangles have all lost their normal (CGAL 5.5's own relaxation read past its arrays there: a segmentation fault
// at these two sizes). The run ends, with a boundary, remeshed or the input, whose vertices lie on the input and
// which passes within the resampling's 0.2 h of every input vertex.
TEST(BoundaryResample, RemeshingWhereTrianglesLoseTheirNormalsEnds) {
  const Surface input = read_valid_surface(fixtures::data("real/TR12J_OCC.stl"));
  for (double h : {40.0, 80.0}) {
    const ResampledBoundary r = resample(input, h, true);
    EXPECT_LE(one_sided(r.surface, input), 1e-9 * h) << h << ": " << r.why_not;
    EXPECT_LE(one_sided(input, r.surface), 0.2 * h) << h << ": " << r.why_not;
  }
}

// The spacing follows a boundary's own edges where they are much shorter than h, never below h / 16.
TEST(BoundaryResample, SpacingFollowsFineEdges) {
  const Surface cube = read_valid_surface(fixtures::data("paper/cube_h0.1.stl"));
  auto spacing = [&](double h) {
    std::vector<double> s(cube.points.size(), h);
    follow_fine_edges(cube, h, s);
    return s;
  };
  for (double s : spacing(0.12)) EXPECT_EQ(s, 0.12);  // mean edges of 0.079 to 0.12 at a vertex: not under 0.6 h
  for (double s : spacing(1.0)) {
    EXPECT_GT(s, 0.075);
    EXPECT_LT(s, 0.125);
  }
  for (double s : spacing(10.0)) EXPECT_EQ(s, 10.0 / 16);
}

}  // namespace
