// The core: cell quality and volumes, mesh statistics, the inside test and the thinnest wall.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "fixtures.hpp"
#include "hexdom/inside.hpp"
#include "hexdom/pipeline.hpp"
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
        const double xi[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                 {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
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

// det J of the trilinear map at (u, v, w), by its derivatives: the reference the Bernstein bound must stay under.
double trilinear_det(const std::vector<Point>& p, double u, double v, double w) {
  const Vec3 xu = ((1 - v) * (1 - w)) * (p[1] - p[0]) + (v * (1 - w)) * (p[2] - p[3]) + ((1 - v) * w) * (p[5] - p[4]) +
                  (v * w) * (p[6] - p[7]);
  const Vec3 xv = ((1 - u) * (1 - w)) * (p[3] - p[0]) + (u * (1 - w)) * (p[2] - p[1]) + ((1 - u) * w) * (p[7] - p[4]) +
                  (u * w) * (p[6] - p[5]);
  const Vec3 xw = ((1 - u) * (1 - v)) * (p[4] - p[0]) + (u * (1 - v)) * (p[5] - p[1]) + ((1 - u) * v) * (p[7] - p[3]) +
                  (u * v) * (p[6] - p[2]);
  return det3(xu, xv, xw);
}

double sampled_min_det(const std::vector<Point>& p, int n) {
  double least = HUGE_VAL;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k)
        least = std::min(least, trilinear_det(p, double(i) / n, double(j) / n, double(k) / n));
  return least;
}

// The Bernstein bound: exact for the unit cube (det J = 1 everywhere), below det J everywhere on distorted hexes,
// and negative on a hex that is positive at its eight corners but folds inside (found by a random search).
TEST(Quality, HexJacobianBoundCatchesWhatTheCornersMiss) {
  const int v[] = {0, 1, 2, 3, 4, 5, 6, 7};
  EXPECT_NEAR(hex_jacobian_lower_bound(cube_points(), v), 1.0, 1e-14);
  std::vector<Point> folded{{0.061, -0.008, -0.446}, {0.825, 0.576, 0.022}, {0.44, 1.301, 0.578},
                            {-0.165, 0.981, 0.543},  {-0.85, 0.432, 0.77},  {1.146, 0.435, 1.291},
                            {1.191, 1.458, 0.775},   {0.07, 0.74, 1.125}};
  EXPECT_GT(scaled_jacobian(folded, CellType::hex, v), 0.0);  // every corner positive
  EXPECT_LT(sampled_min_det(folded, 16), 0.0);                // yet inverted inside
  EXPECT_LT(hex_jacobian_lower_bound(folded, v), 0.0);
  std::uint32_t state = 12345;
  auto jitter = [&] {
    state = state * 1664525u + 1013904223u;
    return (static_cast<double>(state >> 8) / (1 << 24) - 0.5) * 0.5;
  };
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Point> p = cube_points();
    for (Point& q : p) q = q + Vec3{jitter(), jitter(), jitter()};
    EXPECT_LE(hex_jacobian_lower_bound(p, v), sampled_min_det(p, 8) + 1e-12) << trial;
  }
}

// The fold test without arc cosines answers as the fold angle does, on quads folded across the whole range and on
// quads folded to within a few ulps of the limit, degenerate ones included.
TEST(Quality, FoldTestAgreesWithTheFoldAngle) {
  // Vertex 2 lifted by z folds the quad; z for a fold of 45 degrees found by bisection.
  std::vector<Point> p{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 0}};
  auto fold_at = [&](double z) {
    p[2][2] = z;
    return quad_fold_degrees(p, 0, 1, 2, 3);
  };
  double lo = 0, hi = 10;
  for (int i = 0; i < 200; ++i) (fold_at(0.5 * (lo + hi)) > 45.0 ? hi : lo) = 0.5 * (lo + hi);
  std::size_t folded = 0, near_limit = 0;
  for (int i = -2000; i <= 2000; ++i) {
    // Across the whole range, then within a few hundred ulps of the limit.
    for (const double z : {0.003 * (i + 2000), lo * (1 + i * 1e-16)}) {
      for (const double limit : {45.0, 10.0, 179.0}) {
        const bool expected = fold_at(z) > limit;
        EXPECT_EQ(quad_folds_more_than(p, 0, 1, 2, 3, limit), expected) << "z " << z << ", limit " << limit;
        folded += expected;
      }
      near_limit += std::fabs(fold_at(z) - 45.0) < 1e-9;
    }
  }
  EXPECT_GT(folded, 1000u);
  EXPECT_GT(near_limit, 1000u);
  // A quad with two vertices at one point: its fold is 180 degrees.
  EXPECT_TRUE(quad_folds_more_than(p, 0, 1, 4, 3, 45.0));
  EXPECT_EQ(quad_folds_more_than(p, 0, 1, 4, 3, 45.0), quad_fold_degrees(p, 0, 1, 4, 3) > 45.0);
}

// The measure of a cell as one vertex moves equals scaled_jacobian with the vertex there, to the bit: for every
// cell type and every moving node, on jittered cells, inverted and degenerate places of the vertex included.
TEST(Quality, MovingVertexQualityIsScaledJacobianToTheBit) {
  const std::vector<Point> hex = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                  {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const std::vector<Point> prism = {{0, 0, 0}, {1, 0, 0}, {0.5, 0.87, 0}, {0, 0, 1}, {1, 0, 1}, {0.5, 0.87, 1}};
  const std::vector<Point> pyramid = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 0.7}};
  const std::vector<Point> tet = {{0, 0, 0}, {1, 0, 0}, {0.5, 0.87, 0}, {0.5, 0.29, 0.82}};
  const std::pair<CellType, const std::vector<Point>*> cells[] = {
      {CellType::hex, &hex}, {CellType::prism, &prism}, {CellType::pyramid, &pyramid}, {CellType::tet, &tet}};
  unsigned seed = 12345;
  auto jitter = [&](double size) {  // a small linear congruential generator: the same numbers everywhere
    seed = seed * 1103515245u + 12345u;
    return size * (static_cast<double>((seed >> 8) % 20001) / 10000.0 - 1.0);
  };
  std::size_t positive = 0, inverted = 0;
  for (const auto& [type, reference] : cells) {
    const int n = node_count(type);
    const int v[8] = {0, 1, 2, 3, 4, 5, 6, 7};
    for (int trial = 0; trial < 40; ++trial) {
      std::vector<Point> p = *reference;
      for (Point& x : p)
        for (double& c : x) c += jitter(0.15);
      for (int slot = 0; slot < n; ++slot) {
        const MovingVertexQuality moving(p, type, v, slot);
        const Point start = p[slot];
        for (int place = 0; place < 30; ++place) {
          // Near where it was, far through the cell (inverting it), and onto another node (degenerate).
          Point x = start;
          for (double& c : x) c += jitter(place < 20 ? 0.3 : 1.5);
          if (place == 29) x = p[(slot + 1) % n];
          std::vector<Point> q = p;
          q[slot] = x;
          const double expected = scaled_jacobian(q, type, v);
          EXPECT_EQ(moving.at(x), expected) << cell_type_name(type) << " slot " << slot << " place " << place;
          positive += expected > 0, inverted += expected <= 0;
        }
      }
    }
  }
  // Both kinds of place were reached: cells kept valid and cells turned inside out.
  EXPECT_GT(positive, 5000u);
  EXPECT_GT(inverted, 500u);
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

// Zero volume is flatness to the cell's own size: a sliver a thousandth of the part across (the lever's boundary
// is that fine in places) is a valid cell of small volume; a tet flat to 1e-13 of its edges is not.
TEST(Stats, ZeroVolumeIsMeasuredAgainstTheCellsOwnSize) {
  MixedMesh m;
  m.points = {{0, 0, 0}, {1000, 0, 0}, {0, 1000, 0}, {0, 0, 1000},         // a large tet, for the part's extent
              {0, 0, 0}, {0.1, 0, 0},  {0, 0.1, 0},  {0.03, 0.03, 0.002},  // small, flat-ish: volume 3e-6
              {0, 0, 0}, {1, 0, 0},    {0, 1, 0},    {0.3, 0.3, 1e-13}};   // flat to its own precision
  for (int first : {0, 4, 8}) {
    Cell c;
    for (int k = 0; k < 4; ++k) c.v[k] = first + k;
    m.cells.push_back(c);
  }
  const MeshStats s = compute_stats(m);
  EXPECT_EQ(s.inverted_cells, 0u);
  EXPECT_EQ(s.zero_volume_cells, 1u);  // the last one; the small one was counted as zero beside the large one
  m.cells.pop_back();
  EXPECT_TRUE(compute_stats(m).valid());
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

// The thinnest wall: a cylinder of radius 1 and height 2 is 2 across (1.995 between the flats of its 32 sides);
// squashed to 0.2, 0.2 thick (top centre to bottom centre). The pipeline says so when h is above it.
TEST(InsideTest, ThinnestWallOfACylinderAndASlab) {
  const Surface tall = fixtures::cylinder(32, 4);
  EXPECT_NEAR(InsideTest(tall).thinnest_wall().thickness, 2.0, 0.01);
  Surface slab = fixtures::cylinder(32, 1);
  for (Point& p : slab.points) p[2] *= 0.1;
  const InsideTest::Wall wall = InsideTest(slab).thinnest_wall();
  EXPECT_NEAR(wall.thickness, 0.2, 1e-9);
  EXPECT_NEAR(wall.at[0], 0.0, 1e-12);  // from a cap's centre
  EXPECT_NEAR(wall.at[1], 0.0, 1e-12);
  std::vector<std::string> said;
  MeshOptions o;
  o.size = 0.5;
  const MeshResult r = mesh(slab, o, [&](const std::string& s, double f) {
    if (f < 0) said.push_back(s);
  });
  EXPECT_NEAR(r.thinnest_wall, 0.4, 1e-9);
  EXPECT_TRUE(std::any_of(said.begin(), said.end(), [](const std::string& s) {
    return s.find("the part is 0.40 h thick near (") != std::string::npos;
  }));
}
