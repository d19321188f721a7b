// Every real surface in data/real meshes end to end at the default size (bounding-box diagonal / 25, finer by the
// cube floor or at the boundary's size where those apply): valid,
// conforming, the cells filling exactly what their boundary faces enclose, and that within the resampling's
// discretisation error of the input's volume (0.5 %: measured at most 0.495 %, hinge, partly remeshed, then 0.37 %,
// fandisk, whose blends the resampled boundary cuts; the inputs kept as they are move by the bulge of their boundary
// quads only, below 0.03 %); no hex folded inside or with a quad face past the fold limit; above a floor by volume on
// three CAD parts that resample; the boundary closed, of the input's genus and within 0.25 h of the input both ways.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "fixtures.hpp"
#include "hexdom/inside.hpp"
#include "hexdom/io.hpp"
#include "hexdom/pipeline.hpp"
#include "hexdom/quality.hpp"
#include "hexdom/validate.hpp"
#include "invariants.hpp"

using namespace hexdom;

namespace {

// The mesh's boundary faces as a triangulated surface on the points they use, then (from `corners` on) a point at
// each quad's centre, the quad as four triangles around it: split along a diagonal instead, two quads sharing two
// edges at a vertex (a corner of both) would give the same triangle twice.
Surface boundary_surface(const MixedMesh& m, std::size_t* corners) {
  Surface s;
  std::map<int, int> at;
  auto point = [&](int v) {
    const auto [it, fresh] = at.emplace(v, static_cast<int>(s.points.size()));
    if (fresh) s.points.push_back(m.points[v]);
    return it->second;
  };
  for (const BoundaryFace& f : m.boundary)
    for (int k = 0; k < f.size; ++k) point(f.v[k]);
  *corners = s.points.size();
  for (const BoundaryFace& f : m.boundary) {
    if (f.size == 3) {
      s.triangles.push_back({point(f.v[0]), point(f.v[1]), point(f.v[2])});
      continue;
    }
    Point centre{0, 0, 0};
    for (int k = 0; k < 4; ++k) centre = centre + 0.25 * m.points[f.v[k]];
    const int c = static_cast<int>(s.points.size());
    s.points.push_back(centre);
    for (int k = 0; k < 4; ++k) s.triangles.push_back({point(f.v[k]), point(f.v[(k + 1) % 4]), c});
  }
  return s;
}

double farthest(const std::vector<Point>& from, const Surface& to) {
  const InsideTest on(to);
  double worst = 0;
  for (const Point& p : from) worst = std::max(worst, on.distance(p));
  return worst;
}

// Valid and conforming, counted from the cells (lattice::expect_solver_ready); the cells within 0.5 % of the volume
// the input encloses.
void expect_valid_and_of_its_volume(const MeshResult& r) {
  lattice::expect_solver_ready(r.mesh);
  EXPECT_NEAR(r.stats.volume, r.surface.volume, 5e-3 * r.surface.volume);
}

class RealMesh : public ::testing::TestWithParam<const char*> {};

TEST_P(RealMesh, IsValidConformingAndKeepsTheVolume) {
  const std::string file = fixtures::data(std::string("real/") + GetParam());
  const MeshResult r = mesh(read_surface(file), MeshOptions{}, {}, file);
  const MeshStats& s = r.stats;
  // The boundary, resampled or kept: closed, manifold, oriented, the input's genus, near the input both ways
  // (vertices; the new vertices lie on the input, the input's within the resampling's max_deviation).
  std::size_t corners = 0;
  Surface boundary = boundary_surface(r.mesh, &corners);
  const std::vector<Point> vertices(boundary.points.begin(), boundary.points.begin() + corners);
  const SurfaceReport b = check_surface(boundary);
  EXPECT_TRUE(b.valid()) << b.refusal;
  EXPECT_EQ(b.genus, r.surface.genus);
  const Surface input = read_valid_surface(file);
  EXPECT_LT(farthest(vertices, input), 1e-6 * r.size);
  // The resampling keeps the input within 0.2 h of its triangles; a boundary quad made of two of them, folded up to
  // the warp limit, departs from them by its own non-planarity (couplingdown's kept patches: 0.21 h with the quads
  // as fans of four triangles about their centres).
  // At the boundary's size (--size-from-boundary) the scans' boundaries are held within 0.2 of the finer h where the
  // remeshing can follow them; armadillo's ear and claw tips fold when remeshed at a quarter of it, and stay 0.38 of
  // it away (0.048 of the default h), refined_elephant's and femur's quads 0.27 and 0.28.
  const std::map<std::string, double> deviation{
      {"armadillo.off", 0.4}, {"refined_elephant.off", 0.3}, {"femur.off", 0.3}};
  const auto allowed = deviation.find(GetParam());
  EXPECT_LT(farthest(input.points, boundary), (allowed == deviation.end() ? 0.25 : allowed->second) * r.size);
  expect_valid_and_of_its_volume(r);
  EXPECT_GT(s.by_type[static_cast<int>(CellType::hex)].count, 0u);
  lattice::expect_cells_within_limits(r.mesh);
  // Floors by volume: parts whose boundary resamples, wholly or partly (measured fandisk 76.3, t20 78.4, joint
  // 71.6 %), parts meshed at the cube floor's size (pinion 64.3, hinge 53.5, lever 51.4, anchor 49.6 %), and parts
  // meshed at the size their boundary was remeshed at (the scans 81.7, 84.6, 87.6 %; knot1 72.8, M3x10 68.7,
  // couplingdown 59.8, linkrods 54.8, turbine 53.5, frame 40.5 %; cheese 63.9 %, meshed there again without the wall
  // sources: docs/benchmarks.md).
  const std::map<std::string, double> floor{{"fandisk.off", 0.70},
                                            {"t20_data_gmsh.msh", 0.65},
                                            {"joint.off", 0.65},
                                            {"armadillo.off", 0.75},
                                            {"refined_elephant.off", 0.75},
                                            {"femur.off", 0.75},
                                            {"knot1.off", 0.65},
                                            {"M3x10_screw.stl", 0.6},
                                            {"couplingdown.off", 0.5},
                                            {"linkrods_gmsh.msh", 0.5},
                                            {"turbine.off", 0.5},
                                            {"pinion.off", 0.6},
                                            {"hinge.stl", 0.5},
                                            {"anchor.off", 0.45},
                                            {"frame_gmsh.msh", 0.35},
                                            {"lever.stl", 0.45},
                                            {"cheese.off", 0.55}};
  if (const auto it = floor.find(GetParam()); it != floor.end()) EXPECT_GE(s.hex_ratio_volume, it->second);
  std::size_t poor = 0;
  for (const Cell& c : r.mesh.cells) poor += scaled_jacobian(r.mesh, c) < 0.1;
  const double poor_share = static_cast<double>(poor) / static_cast<double>(s.cells);
  // The share of cells below a scaled Jacobian of 0.1, at most (measured: docs/benchmarks.md, "Every real part at its
  // default size"). Every part has none or almost none: the cells closing the quad faces stay above 0.1 where the
  // tets they replace were, the walls thinner than h get a cell across (--cells-across 1), and the boundary's caps
  // and needles are opened before the volume is meshed (lever's strip between two near-parallel curves).
  const std::map<std::string, double> ceiling{{"fandisk.off", 0.001},       {"joint.off", 0.001},
                                              {"anchor.off", 0.001},        {"pinion.off", 0.001},
                                              {"t20_data_gmsh.msh", 0.001}, {"linkrods_gmsh.msh", 0.001},
                                              {"armadillo.off", 0.001},     {"refined_elephant.off", 0.002},
                                              {"knot1.off", 0.001},         {"femur.off", 0.001},
                                              {"turbine.off", 0.001},       {"M3x10_screw.stl", 0.001},
                                              {"hinge.stl", 0.005},         {"couplingdown.off", 0.002},
                                              {"TR12J_OCC.stl", 0.001},     {"frame_gmsh.msh", 0.003},
                                              {"cheese.off", 0.001},        {"lever.stl", 0.001}};
  EXPECT_LE(poor_share, ceiling.at(GetParam()));
  // The floor (no cell under 0.02) on the parts that meet it, past it where they do by a margin: none under
  // 0.04 (measured worst 0.070 to 0.150); M3x10 (its remeshed thread), couplingdown (a cell across its thin walls),
  // TR12J (remeshed at h/4), frame (walls 0.02 h thick), femur (its scan remeshed at h/8) and lever (the strip
  // between its near-parallel curves) none under 0.02 (0.058, 0.053, 0.027, 0.040, 0.026, 0.023), and cheese (a hole
  // 0.00004 from an edge of its block: its mesh without the wall sources, 0.029).
  const std::map<std::string, double> worst_floor{
      {"anchor.off", 0.04},        {"armadillo.off", 0.04}, {"fandisk.off", 0.04},       {"joint.off", 0.04},
      {"knot1.off", 0.04},         {"pinion.off", 0.04},    {"linkrods_gmsh.msh", 0.04}, {"refined_elephant.off", 0.04},
      {"t20_data_gmsh.msh", 0.04}, {"turbine.off", 0.04},   {"M3x10_screw.stl", 0.02},   {"couplingdown.off", 0.02},
      {"hinge.stl", 0.04},         {"TR12J_OCC.stl", 0.02}, {"frame_gmsh.msh", 0.02},    {"femur.off", 0.02},
      {"lever.stl", 0.02},         {"cheese.off", 0.02}};
  if (const auto it = worst_floor.find(GetParam()); it != worst_floor.end()) {
    std::size_t under = 0;
    for (const Cell& c : r.mesh.cells) under += scaled_jacobian(r.mesh, c) < it->second;
    EXPECT_EQ(under, 0u);
  }
  // Every boundary resampled or remeshed, at least in part (docs/algorithms.md, section 4, step 7); femur's
  // remeshings cross themselves at every size where its scan has spikes, and it keeps a few input triangles there.
  EXPECT_NE(r.boundary, BoundaryOutcome::kept) << r.resample_note;
  if (std::string(GetParam()) == "femur.off")
    EXPECT_NE(r.resample_note.find("kept where it crossed itself"), std::string::npos) << r.resample_note;
  std::printf("%s: %zu vertices, %zu cells, %.2f %% below 0.1, hex ratio %.1f %% / %.1f %%, volume %+.3f %%%s\n",
              GetParam(), s.vertices, s.cells, 100 * poor_share, 100 * s.hex_ratio_number, 100 * s.hex_ratio_volume,
              100 * (s.volume - r.surface.volume) / r.surface.volume, r.resample_note.empty() ? ", resampled" : "");
}

// anchor at 12 % of its diagonal keeps its input (needles of 0.017 degrees), and TetGen aborts on it with the few
// volume points (signal 6, the run refused): it is tetrahedralized again without the points nearest the surface, and
// the mesh is valid, conforming and of the input's volume.
TEST(RealMeshCoarse, TetgenFailingOnThePointsMeshesWithoutTheNearest) {
  const std::string file = fixtures::data("real/anchor.off");
  MeshOptions o;
  o.size = 0;
  o.sizing.fraction = 0.12;
  expect_valid_and_of_its_volume(mesh(read_surface(file), o, {}, file));
}

INSTANTIATE_TEST_SUITE_P(Real, RealMesh,
                         ::testing::Values("fandisk.off", "joint.off", "anchor.off", "couplingdown.off", "turbine.off",
                                           "cheese.off", "pinion.off", "TR12J_OCC.stl", "hinge.stl", "lever.stl",
                                           "M3x10_screw.stl", "frame_gmsh.msh", "t20_data_gmsh.msh",
                                           "linkrods_gmsh.msh", "armadillo.off", "refined_elephant.off", "knot1.off",
                                           "femur.off"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

}  // namespace
