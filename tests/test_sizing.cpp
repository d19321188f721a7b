// The size field: the global size, clipping, a user field's coverage, the gradation.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "hexdom/error.hpp"
#include "hexdom/size_field.hpp"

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
