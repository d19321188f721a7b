#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.hpp"
#include "hexdom/quality.hpp"
#include "hexdom/stats.hpp"

using namespace hexdom;
using namespace fixtures;

TEST(Quality, UnitCubeHex) {
  const MixedMesh m = cube_hex();
  EXPECT_NEAR(cell_volume(m, m.cells[0]), 1.0, 1e-14);
  EXPECT_NEAR(scaled_jacobian(m, m.cells[0]), 1.0, 1e-14);
}

TEST(Quality, IdealElementsScoreOne) {
  const double h = std::sqrt(2.0 / 3.0), r = 1.0 / std::sqrt(3.0);
  std::vector<Point> tet = {{0, 0, 0}, {1, 0, 0}, {0.5, std::sqrt(3.0) / 2, 0}, {0.5, r / 2, h}};
  const int tv[] = {0, 1, 2, 3};
  EXPECT_NEAR(scaled_jacobian(tet, CellType::tet, tv), 1.0, 1e-12);
  EXPECT_NEAR(cell_volume(tet, CellType::tet, tv), 1.0 / (6 * std::sqrt(2.0)), 1e-12);

  std::vector<Point> prism = {{0, 0, 0}, {1, 0, 0}, {0.5, std::sqrt(3.0) / 2, 0},
                              {0, 0, 1}, {1, 0, 1}, {0.5, std::sqrt(3.0) / 2, 1}};
  const int pv[] = {0, 1, 2, 3, 4, 5};
  EXPECT_NEAR(scaled_jacobian(prism, CellType::prism, pv), 1.0, 1e-12);
  EXPECT_NEAR(cell_volume(prism, CellType::prism, pv), std::sqrt(3.0) / 4, 1e-12);

  std::vector<Point> pyr = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1 / std::sqrt(2.0)}};
  const int yv[] = {0, 1, 2, 3, 4};
  EXPECT_NEAR(scaled_jacobian(pyr, CellType::pyramid, yv), 1.0, 1e-12);
  EXPECT_NEAR(cell_volume(pyr, CellType::pyramid, yv), 1.0 / (3 * std::sqrt(2.0)), 1e-12);
}

// The volume of a trilinear hex by 2x2x2 Gauss quadrature of det J (exact: det J is of degree 2 per variable),
// an independent check of the face-flux volume.
static double trilinear_volume(const std::vector<Point>& p) {
  const double g[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
  double v = 0;
  for (double u : g)
    for (double w : g)
      for (double s : g) {
        const double xi[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
        Vec3 du{0, 0, 0}, dw{0, 0, 0}, ds{0, 0, 0};
        for (int i = 0; i < 8; ++i) {
          auto f = [](double x, double a) { return a > 0.5 ? x : 1 - x; };
          auto df = [](double a) { return a > 0.5 ? 1.0 : -1.0; };
          du = du + (df(xi[i][0]) * f(w, xi[i][1]) * f(s, xi[i][2])) * p[i];
          dw = dw + (f(u, xi[i][0]) * df(xi[i][1]) * f(s, xi[i][2])) * p[i];
          ds = ds + (f(u, xi[i][0]) * f(w, xi[i][1]) * df(xi[i][2])) * p[i];
        }
        v += det3(du, dw, ds) / 8.0;
      }
  return v;
}

TEST(Quality, WarpedHexVolumeIsTrilinear) {
  std::vector<Point> p = cube_points();
  p[6] = {1.3, 1.2, 1.4};  // a non-planar top and side faces
  p[1] = {1.1, -0.1, 0.2};
  const int v[] = {0, 1, 2, 3, 4, 5, 6, 7};
  EXPECT_NEAR(cell_volume(p, CellType::hex, v), trilinear_volume(p), 1e-13);
  // Far from the origin the result must not lose accuracy.
  for (Point& q : p) q = q + Vec3{1e6, -2e6, 3e6};
  EXPECT_NEAR(cell_volume(p, CellType::hex, v), trilinear_volume(p), 1e-6);
}

TEST(Quality, InvertedHexIsNegative) {
  MixedMesh m = cube_hex();
  m.cells[0] = cell(CellType::hex, {4, 5, 6, 7, 0, 1, 2, 3});
  EXPECT_NEAR(cell_volume(m, m.cells[0]), -1.0, 1e-14);
  EXPECT_LT(scaled_jacobian(m, m.cells[0]), 0.0);
  const MeshStats s = compute_stats(m);
  EXPECT_EQ(s.inverted_cells, 1u);
  EXPECT_FALSE(s.valid());
}

TEST(Stats, CubeOneHex) {
  const MeshStats s = compute_stats(cube_hex());
  EXPECT_EQ(s.cells, 1u);
  EXPECT_DOUBLE_EQ(s.hex_ratio_number, 1.0);
  EXPECT_NEAR(s.hex_ratio_volume, 1.0, 1e-14);
  EXPECT_EQ(s.boundary_quads, 6u);
  EXPECT_EQ(s.boundary_triangles, 0u);
  EXPECT_NEAR(s.boundary_volume, 1.0, 1e-14);
  EXPECT_TRUE(s.conforming());
  EXPECT_TRUE(s.valid());
}

TEST(Stats, CubeFiveAndSixTets) {
  for (const MixedMesh& m : {cube_5_tets(), cube_6_tets()}) {
    const MeshStats s = compute_stats(m);
    EXPECT_EQ(s.by_type[0].count, m.cells.size());
    EXPECT_DOUBLE_EQ(s.hex_ratio_number, 0.0);
    EXPECT_NEAR(s.volume, 1.0, 1e-14);
    EXPECT_NEAR(s.boundary_volume, 1.0, 1e-14);
    EXPECT_EQ(s.boundary_triangles, 12u);
    EXPECT_EQ(s.interior_faces, (4 * m.cells.size() - 12) / 2);
    EXPECT_TRUE(s.conforming());
    EXPECT_TRUE(s.valid());
  }
}

TEST(Stats, HangingQuadIsFound) {
  const MeshStats s = compute_stats(hanging_quad());
  EXPECT_EQ(s.hanging_quads, 1u);
  EXPECT_FALSE(s.conforming());
  EXPECT_DOUBLE_EQ(s.hex_ratio_number, 1.0 / 3.0);
  EXPECT_NEAR(s.hex_ratio_volume, 1.0 / (1.0 + 1.0 / 3.0), 1e-12);
  // The hanging pair is not boundary: what is left encloses the whole volume.
  EXPECT_EQ(s.boundary_quads, 5u);
  EXPECT_EQ(s.boundary_triangles, 4u);
  EXPECT_NEAR(s.boundary_volume, s.volume, 1e-12);
}

TEST(Stats, PrismAndPyramidFillACube) {
  // A unit cube as two prisms (split along a vertical diagonal plane).
  MixedMesh m;
  m.points = cube_points();
  m.cells.push_back(cell(CellType::prism, {0, 1, 2, 4, 5, 6}));
  m.cells.push_back(cell(CellType::prism, {0, 2, 3, 4, 6, 7}));
  MeshStats s = compute_stats(m);
  EXPECT_NEAR(s.volume, 1.0, 1e-14);
  EXPECT_NEAR(s.boundary_volume, 1.0, 1e-14);
  EXPECT_EQ(s.boundary_quads, 4u);
  EXPECT_EQ(s.boundary_triangles, 4u);
  EXPECT_TRUE(s.valid());
  // A cube as three pyramids around corner 6... here: one pyramid on the bottom face with apex 6, plus two more.
  MixedMesh p;
  p.points = cube_points();
  p.cells.push_back(cell(CellType::pyramid, {0, 1, 2, 3, 6}));
  p.cells.push_back(cell(CellType::pyramid, {0, 3, 7, 4, 6}));
  p.cells.push_back(cell(CellType::pyramid, {0, 4, 5, 1, 6}));
  s = compute_stats(p);
  EXPECT_NEAR(s.volume, 1.0, 1e-14);
  EXPECT_EQ(s.by_type[1].count, 3u);
  EXPECT_TRUE(s.conforming());
  EXPECT_TRUE(s.valid());
}
