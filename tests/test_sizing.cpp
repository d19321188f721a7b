// The size field: the global size, clipping, a user field's coverage, the gradation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "hexdom/error.hpp"
#include "hexdom/features.hpp"
#include "hexdom/pipeline.hpp"
#include "hexdom/size_field.hpp"
#include "invariants.hpp"
#include "lattice.hpp"

using namespace hexdom;

namespace {

// Without a user field, clipping and a fraction of the diagonal give the sizes they say; bad options are refused.
TEST(SizeField, GlobalSizeFractionAndClipping) {
  BoundingBox box;
  box.add({0, 0, 0});
  box.add({3, 4, 0});  // diagonal 5
  SizeOptions o;
  EXPECT_DOUBLE_EQ(SizeField(0, o, box).global(), 5 / defaults::size_divisor);
  o.fraction = 0.02;
  EXPECT_DOUBLE_EQ(SizeField(0, o, box).global(), 0.1);
  o.size_max = 0.05;
  EXPECT_DOUBLE_EQ(SizeField(0, o, box).global(), 0.05);
  EXPECT_TRUE(SizeField(0, o, box).uniform());
  o.size_min = 0.5;  // above size_max
  EXPECT_THROW(SizeField(0, o, box), Error);
  o = SizeOptions{};
  o.gradation = 0.5;
  EXPECT_THROW(SizeField(0, o, box), Error);
  o = SizeOptions{};
  o.user.points = {{0, 0, 0}, {1, 1, 1}};  // does not cover the box
  o.user.size = {0.1, 0.1};
  try {
    SizeField f(1.0, o, box, "part.stl");
    FAIL() << "a size field that does not cover the part was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::invalid_geometry);
    EXPECT_NE(std::string(e.what()).find("part.stl: the size field does not cover the part"), std::string::npos);
  }
}

// The size a boundary remeshed whole at h/4 asks for (--size-from-boundary on): taken while the part at it stays
// within the budget of cubes, not when off, not when it is h or coarser.
TEST(SizeField, TheBoundarysFinerSizeIsTakenWithinTheBudget) {
  SizeOptions o;
  o.from_boundary = true;
  const double h = 1.0, cubes = defaults::size_from_boundary_max_cubes / 64;  // 64 = 4^3
  EXPECT_DOUBLE_EQ(size_from_boundary(o, h, cubes, 0.25), 0.25);
  EXPECT_EQ(size_from_boundary(o, h, cubes * 1.01, 0.25), 0.0);  // past the budget
  EXPECT_EQ(size_from_boundary(o, h, cubes, 1.0), 0.0);          // remeshed at h: nothing finer asked
  EXPECT_EQ(size_from_boundary(o, h, cubes, 0.0), 0.0);          // not remeshed
  o.from_boundary = false;
  EXPECT_EQ(size_from_boundary(o, h, cubes, 0.25), 0.0);
}

// The size a part with too few cubes of h is meshed at too (--min-cubes): the one that makes that many cubes, only
// when finer than h, not when off.
TEST(SizeField, TheCubeFloorsSizeMakesThatManyCubes) {
  SizeOptions o;
  o.min_cubes = 2000;
  const double h = 2.0;
  EXPECT_NEAR(size_for_min_cubes(o, h, 250), 1.0, 1e-12);  // 250 cubes of 2: 2000 of 1
  EXPECT_EQ(size_for_min_cubes(o, h, 2000), 0.0);          // as many already
  EXPECT_EQ(size_for_min_cubes(o, h, 5000), 0.0);
  EXPECT_EQ(size_for_min_cubes(o, h, 0), 0.0);  // no volume measured
  o.min_cubes = 0;
  EXPECT_EQ(size_for_min_cubes(o, h, 250), 0.0);
}

// Gradation: sizes rise by at most (g - 1) per unit length along the edges, and no size grows.
TEST(SizeField, GradationBoundsTheGrowth) {
  std::vector<Point> points;
  for (int i = 0; i < 11; ++i) points.push_back({0.1 * i, 0, 0});
  std::vector<int> offset{0}, neighbours;
  for (int i = 0; i < 11; ++i) {
    if (i > 0) neighbours.push_back(i - 1);
    if (i < 10) neighbours.push_back(i + 1);
    offset.push_back(static_cast<int>(neighbours.size()));
  }
  std::vector<double> size(11, 1.0);
  size[0] = 0.01;
  grade_sizes(points, offset, neighbours, 1.5, size);
  for (int i = 0; i < 11; ++i) EXPECT_NEAR(size[i], std::min(1.0, 0.01 + 0.5 * 0.1 * i), 1e-12) << i;
}

}  // namespace

namespace {

// A unit block with a step 0.05 high across its top (the top's vertices past x = 0.5 raised): the step is a strip
// 0.07 wide between two feature curves, on a part a unit thick. The thickness source leaves it alone; the narrow
// faces find it: its curves' vertices are 0.07 apart, and that spreads over the surface with the gradation.
Surface stepped_block() {
  Surface s = lattice::grid_box_surface(20, 0.05);
  for (Point& p : s.points)
    if (p[2] > 1 - 1e-9 && p[0] > 0.5 + 1e-9) p[2] += 0.05;
  return s;
}

TEST(SizeField, NarrowFacesAreFoundBetweenTheirCurves) {
  const Surface s = stepped_block();
  const FeatureGraph f = detect_features(s);
  const std::vector<double> w = narrow_face_widths(s, f, 1.3);
  double narrowest = HUGE_VAL, on_step = 0;
  for (std::size_t v = 0; v < s.points.size(); ++v) {
    narrowest = std::min(narrowest, w[v]);
    const Point& p = s.points[v];
    if (p[2] > 1 - 1e-9 && std::fabs(p[0] - 0.525) < 0.03 && p[1] > 0.1 && p[1] < 0.9)
      on_step = std::max(on_step, w[v]);
  }
  EXPECT_NEAR(narrowest, 0.05 * std::sqrt(2.0), 1e-9);
  EXPECT_LT(on_step, 0.08);  // every vertex of the step's two edges, away from the ends
}

TEST(SizeField, NarrowFacesRefineTheBoundaryThere) {
  MeshOptions o;
  o.size = 0.25;
  o.sizing.cells_across = 3;
  const MeshResult r = mesh(stepped_block(), o);
  lattice::expect_solver_ready(r.mesh);
  EXPECT_GT(r.size_share[static_cast<int>(SizeSource::narrow_face)], 0.0);
  EXPECT_LT(r.size_min, 0.08);
  EXPECT_NEAR(r.stats.volume, 1.0 + 0.45 * 0.05 + 0.5 * 0.05 * 0.05,
              1e-9);  // the raised part and the strip under the step
  std::printf("stepped block: %zu cells, h %.3g / %.3g, narrow share %.3f, boundary %s\n", r.stats.cells, r.size_min,
              r.size_mean, r.size_share[static_cast<int>(SizeSource::narrow_face)], boundary_outcome_name(r.boundary));
}

}  // namespace
