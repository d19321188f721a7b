// TetGen stage: valid, conforming tet meshes that fill exactly the volume the surface encloses.
#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.hpp"
#include "hexdom/error.hpp"
#include "hexdom/io.hpp"
#include "hexdom/stats.hpp"
#include "hexdom/tet_mesh.hpp"
#include "hexdom/tetrahedralize.hpp"
#include "hexdom/validate.hpp"

using namespace hexdom;

namespace {

void expect_fills(const Surface& s, const TetMesh& t, double volume) {
  const MeshStats st = compute_stats(to_mixed_mesh(t));
  EXPECT_TRUE(st.valid());
  EXPECT_TRUE(st.conforming());
  EXPECT_NEAR(st.volume, volume, 1e-12 * volume);
  EXPECT_NEAR(st.boundary_volume, st.volume, 1e-12 * volume);
  // Boundary kept: the mesh's boundary faces are exactly the input triangles.
  EXPECT_EQ(st.boundary_triangles, s.triangles.size());
  EXPECT_EQ(t.boundary.size(), s.triangles.size());
}

TEST(Tetrahedralize, CubeKeepsItsBoundaryAndVolume) {
  SurfaceReport r;
  const Surface s = read_valid_surface(fixtures::data("paper/cube_h0.1.stl"), &r);
  TetgenOptions o;
  o.max_volume = 1e-3;
  const TetgenResult t = tetrahedralize(s, o);
  expect_fills(s, t.mesh, r.volume);
  EXPECT_GT(t.steiner_points, 0u);
  for (const Tet& tet : t.mesh.tets) {
    const Point& a = t.mesh.points[tet[0]];
    ASSERT_GT(det3(t.mesh.points[tet[1]] - a, t.mesh.points[tet[2]] - a, t.mesh.points[tet[3]] - a), 0.0);
  }
}

TEST(Tetrahedralize, RealPartsFill) {
  for (const char* f : {"real/joint.off", "real/anchor.off", "real/t20_data_gmsh.msh"}) {
    SCOPED_TRACE(f);
    SurfaceReport r;
    const Surface s = read_valid_surface(fixtures::data(f), &r);
    const TetgenResult t = tetrahedralize(s, {});
    expect_fills(s, t.mesh, r.volume);
  }
}

TEST(Tetrahedralize, CavityIsLeftEmpty) {
  Surface s = fixtures::nested_cubes();
  ASSERT_TRUE(check_surface(s).valid());
  const TetgenResult t = tetrahedralize(s, {});
  expect_fills(s, t.mesh, 26.0);
}

TEST(Tetrahedralize, InteriorPointsAreUsed) {
  const Surface s = read_valid_surface(fixtures::data("paper/cube_h0.1.stl"));
  TetgenOptions o;
  o.refine = false;
  for (int i = 1; i < 4; ++i)
    for (int j = 1; j < 4; ++j)
      for (int k = 1; k < 4; ++k) o.interior_points.push_back({0.25 * i, 0.25 * j, 0.25 * k});
  o.interior_points.push_back({5, 5, 5});  // outside: dropped
  const TetgenResult t = tetrahedralize(s, o);
  EXPECT_EQ(t.mesh.points.size(), s.points.size() + 27);
  EXPECT_EQ(t.steiner_points, 0u);
  EXPECT_EQ(t.dropped_points, 1u);
}

// A surface that was not validated reaches TetGen: it must fail with an error, never take the process down.
TEST(Tetrahedralize, TetgenFailureIsAnError) {
  const Surface s = read_surface(fixtures::data("bad/man.off"));
  try {
    tetrahedralize(s, {});
    FAIL() << "TetGen accepted a self-intersecting surface";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::meshing_failed);
    EXPECT_NE(std::string(e.what()).find("TetGen"), std::string::npos);
  }
}

}  // namespace
