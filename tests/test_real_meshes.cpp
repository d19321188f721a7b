// Every real surface in data/real meshes end to end at the default size (bounding-box diagonal / 25): valid,
// conforming, the cells filling exactly what their boundary faces enclose, and that within the resampling's
// discretisation error of the input's volume (0.5 %: measured at most 0.37 %, fandisk, whose blends the resampled
// boundary cuts; the inputs kept as they are move by the bulge of their boundary quads only, below 0.03 %); no hex
// folded inside or with a quad face past the fold limit; above a floor by volume on three CAD parts that resample; the
// boundary closed, of the input's genus and within 0.2 h of the input both ways.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "fixtures.hpp"
#include "hexdom/inside.hpp"
#include "hexdom/io.hpp"
#include "hexdom/pipeline.hpp"
#include "hexdom/validate.hpp"
#include "invariants.hpp"

using namespace hexdom;

namespace {

// The mesh's boundary faces as a triangulated surface (a quad as two triangles), on the points they use.
Surface boundary_surface(const MixedMesh& m) {
  Surface s;
  std::map<int, int> at;
  auto point = [&](int v) {
    const auto [it, fresh] = at.emplace(v, static_cast<int>(s.points.size()));
    if (fresh) s.points.push_back(m.points[v]);
    return it->second;
  };
  for (const BoundaryFace& f : m.boundary) {
    s.triangles.push_back({point(f.v[0]), point(f.v[1]), point(f.v[2])});
    if (f.size == 4) s.triangles.push_back({point(f.v[0]), point(f.v[2]), point(f.v[3])});
  }
  return s;
}

double farthest(const std::vector<Point>& from, const Surface& to) {
  const InsideTest on(to);
  double worst = 0;
  for (const Point& p : from) worst = std::max(worst, on.distance(p));
  return worst;
}

class RealMesh : public ::testing::TestWithParam<const char*> {};

TEST_P(RealMesh, IsValidConformingAndKeepsTheVolume) {
  const std::string file = fixtures::data(std::string("real/") + GetParam());
  const MeshResult r = mesh(read_surface(file), MeshOptions{}, {}, file);
  const MeshStats& s = r.stats;
  // The boundary, resampled or kept: closed, manifold, oriented, the input's genus, within 0.2 h of the input both
  // ways (vertices; the new vertices lie on the input, the input's within the resampling's max_deviation).
  Surface boundary = boundary_surface(r.mesh);
  const SurfaceReport b = check_surface(boundary);
  EXPECT_TRUE(b.valid()) << b.refusal;
  EXPECT_EQ(b.genus, r.surface.genus);
  const Surface input = read_valid_surface(file);
  EXPECT_LT(farthest(boundary.points, input), 1e-6 * r.size);
  EXPECT_LT(farthest(input.points, boundary), 0.2 * r.size);
  EXPECT_EQ(s.inverted_cells, 0u);
  EXPECT_EQ(s.zero_volume_cells, 0u);
  EXPECT_EQ(s.hanging_quads, 0u);
  EXPECT_EQ(s.non_manifold_faces, 0u);
  EXPECT_NEAR(s.boundary_volume, s.volume, 1e-9 * s.volume);
  EXPECT_NEAR(s.volume, r.surface.volume, 5e-3 * r.surface.volume);
  EXPECT_GT(s.by_type[static_cast<int>(CellType::hex)].count, 0u);
  lattice::expect_cells_within_limits(r.mesh);
  // Floors by volume on parts whose boundary resamples, wholly or partly (measured 68.0, 72.5, 43.3 %:
  // docs/benchmarks.md).
  const std::map<std::string, double> floor{{"fandisk.off", 0.60}, {"t20_data_gmsh.msh", 0.65}, {"joint.off", 0.36}};
  if (const auto it = floor.find(GetParam()); it != floor.end()) EXPECT_GE(s.hex_ratio_volume, it->second);
  std::printf("%s: %zu vertices, %zu cells, hex ratio %.1f %% / %.1f %%, volume %+.3f %%%s\n", GetParam(), s.vertices,
              s.cells, 100 * s.hex_ratio_number, 100 * s.hex_ratio_volume,
              100 * (s.volume - r.surface.volume) / r.surface.volume, r.resample_note.empty() ? ", resampled" : "");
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
