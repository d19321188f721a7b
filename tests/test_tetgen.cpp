// TetGen stage: valid, conforming tet meshes that fill exactly the volume the surface encloses.
#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <set>
#include <vector>

#include "fixtures.hpp"
#include "hexdom/error.hpp"
#include "hexdom/inside.hpp"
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

// The vertex adjacency from the flat buffers is what a set per vertex gives, on TetGen's mesh of the cube.
// Sizes at the surface points (TetGen's m): TetGen refines inside to them, beyond what the volume bound asks, and
// the mesh still fills the cube exactly.
TEST(Tetrahedralize, PointSizesRefineInside) {
  SurfaceReport r;
  const Surface s = read_valid_surface(fixtures::data("paper/cube_h0.1.stl"), &r);
  TetgenOptions o;
  o.max_volume = 0.5 * 0.5 * 0.5 / (6 * std::sqrt(2.0));
  const TetgenResult coarse = tetrahedralize(s, o);
  o.point_sizes.assign(s.points.size(), 0.1);
  const TetgenResult sized = tetrahedralize(s, o);
  expect_fills(s, sized.mesh, r.volume);
  std::printf("points: %zu with the volume bound alone, %zu with sizes of 0.1 at the surface\n",
              coarse.mesh.points.size(), sized.mesh.points.size());
  EXPECT_GT(sized.mesh.points.size(), coarse.mesh.points.size() + s.points.size() / 4);
}

TEST(TetMesh, VertexNeighboursAreThoseSharingATet) {
  const Surface s = read_valid_surface(fixtures::data("paper/cube_h0.1.stl"));
  TetgenOptions o;
  o.max_volume = 1e-3;
  const TetMesh m = tetrahedralize(s, o).mesh;
  std::vector<std::set<int>> expected(m.points.size());
  for (const Tet& t : m.tets)
    for (int a : t)
      for (int b : t)
        if (a != b) expected[a].insert(b);
  std::vector<int> offset, neighbours;
  vertex_neighbours(m, offset, neighbours);
  ASSERT_EQ(offset.size(), m.points.size() + 1);
  for (std::size_t v = 0; v < m.points.size(); ++v)
    EXPECT_EQ(std::vector<int>(neighbours.begin() + offset[v], neighbours.begin() + offset[v + 1]),
              std::vector<int>(expected[v].begin(), expected[v].end()))
        << v;
  EXPECT_EQ(neighbours.size(), neighbours.capacity());  // packed, no slack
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

// Interior faces whose far vertex lies strictly inside the circumsphere of the tet across: not locally Delaunay.
std::size_t non_delaunay_faces(const TetMesh& m) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  auto p = [&](int v) { return K::Point_3(m.points[v][0], m.points[v][1], m.points[v][2]); };
  std::map<std::array<int, 3>, std::pair<int, int>> across;  // sorted face -> (tet, its vertex opposite)
  std::size_t bad = 0;
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (int k = 0; k < 4; ++k) {
      std::array<int, 3> f{m.tets[t][(k + 1) % 4], m.tets[t][(k + 2) % 4], m.tets[t][(k + 3) % 4]};
      std::sort(f.begin(), f.end());
      const auto [it, fresh] = across.emplace(f, std::make_pair(static_cast<int>(t), m.tets[t][k]));
      if (fresh) continue;
      const Tet& u = m.tets[it->second.first];  // positively oriented (tetrahedralize's convention)
      bad +=
          CGAL::side_of_oriented_sphere(p(u[0]), p(u[1]), p(u[2]), p(u[3]), p(m.tets[t][k])) == CGAL::ON_POSITIVE_SIDE;
    }
  return bad;
}

// hexdom's driver of TetGen's steps (its Delaunay recovery in slices, src/tetgen_run.cpp) against TetGen's own call
// on a CAD surface whose slivers make the boundary recovery flip: the same points, the boundary kept, the volume
// filled, and no more non-Delaunay faces than TetGen leaves.
TEST(Tetrahedralize, DriverRecoversDelaunayLikeTetGen) {
  SurfaceReport r;
  const Surface s = read_valid_surface(fixtures::data("real/joint.off"), &r);
  InsideTest inside(s);
  BoundingBox box;
  for (const Point& q : s.points) box.add(q);
  TetgenOptions o;
  o.refine = false;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  while (o.interior_points.size() < 4000) {
    const Point q{box.min[0] + u(rng) * (box.max[0] - box.min[0]), box.min[1] + u(rng) * (box.max[1] - box.min[1]),
                  box.min[2] + u(rng) * (box.max[2] - box.min[2])};
    if (inside.inside(q)) o.interior_points.push_back(q);
  }
  const TetgenResult ours = tetrahedralize(s, o);
  o.stock_tetgen = true;
  const TetgenResult stock = tetrahedralize(s, o);
  expect_fills(s, ours.mesh, r.volume);
  expect_fills(s, stock.mesh, r.volume);
  EXPECT_EQ(ours.mesh.points.size(), stock.mesh.points.size());
  const std::size_t bad_ours = non_delaunay_faces(ours.mesh), bad_stock = non_delaunay_faces(stock.mesh);
  std::printf("non-Delaunay faces: %zu (hexdom's driver), %zu (TetGen's call), of %zu tets\n", bad_ours, bad_stock,
              ours.mesh.tets.size());
  EXPECT_LE(bad_ours, bad_stock);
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

namespace {

// Two tets under an apex over a square whose corner 1 sits `drop` below the others, and the flat tet that closes the
// square from below (what TetGen must make under two input triangles folded the wrong way).
TetMesh flat_tet_under_a_fold(double drop) {
  TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, -drop}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}};
  m.tets = {{0, 1, 2, 4}, {0, 2, 3, 4}, {0, 1, 2, 3}};
  m.boundary = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}, {0, 3, 1}, {1, 3, 2}};
  const Point centre{0.5, 0.5, 0.3};
  for (Tet& t : m.tets) {
    const Point& a = m.points[t[0]];
    if (det3(m.points[t[1]] - a, m.points[t[2]] - a, m.points[t[3]] - a) < 0) std::swap(t[0], t[1]);
  }
  for (Triangle& f : m.boundary) {
    const Vec3 n = cross(m.points[f[1]] - m.points[f[0]], m.points[f[2]] - m.points[f[0]]);
    if (dot(n, m.points[f[0]] - centre) < 0) std::swap(f[1], f[2]);
  }
  m.boundary_patch.assign(m.boundary.size(), 7);
  return m;
}

// A flat tet of zero volume (flat to 1e-12 of its size) is peeled: the boundary is left closed, the square split
// along the other diagonal, the two tets. One flat to 1e-9 only is a valid cell and stays; so does one on a patch
// that must be kept (a face another solid shares).
TEST(PeelFlatTets, FlipsTheBoundaryEdgeUnderAFlatTet) {
  TetMesh thin = flat_tet_under_a_fold(1e-9);
  EXPECT_EQ(peel_flat_boundary_tets(thin), 0u) << "flat to 1e-9 of its size: not of zero volume";
  TetMesh m = flat_tet_under_a_fold(1e-13);
  const MeshStats before = compute_stats(to_mixed_mesh(m));
  ASSERT_TRUE(before.conforming());
  EXPECT_EQ(before.zero_volume_cells, 1u);
  std::vector<char> kept(8, 0);
  kept[7] = 1;
  EXPECT_EQ(peel_flat_boundary_tets(m, kept), 0u) << "its patch is to be kept";
  EXPECT_EQ(peel_flat_boundary_tets(m), 1u);
  ASSERT_EQ(m.tets.size(), 2u);
  ASSERT_EQ(m.boundary.size(), 6u);
  const MeshStats after = compute_stats(to_mixed_mesh(m));
  EXPECT_TRUE(after.conforming());
  EXPECT_EQ(after.interior_faces, 1u);
  EXPECT_NEAR(after.boundary_volume, after.volume, 1e-15);
  EXPECT_EQ(after.zero_volume_cells, 0u);
  // The two tets under the apex stay, and the boundary under them is their own faces: the square split along 0-2.
  std::set<std::array<int, 3>> bottom;
  for (const Triangle& t : m.boundary)
    if (std::find(t.begin(), t.end(), 4) == t.end()) {
      std::array<int, 3> s{t[0], t[1], t[2]};
      std::sort(s.begin(), s.end());
      bottom.insert(s);
    }
  EXPECT_EQ(bottom, (std::set<std::array<int, 3>>{{0, 1, 2}, {0, 2, 3}}));
  for (int p : m.boundary_patch) EXPECT_EQ(p, 7);
}

}  // namespace
