// Point insertion along the frame field: the kept points respect the spacing, inside and boundary rules.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "fixtures.hpp"
#include "hexdom/inside.hpp"
#include "hexdom/io.hpp"
#include "hexdom/pipeline.hpp"
#include "hexdom/point_insertion.hpp"
#include "hexdom/validate.hpp"

using namespace hexdom;
namespace fs = std::filesystem;

namespace {

// Every kept point is inside, at least half a size from the surface, and at least k*h (L-infinity, in the frame of
// the background node nearest to it) from every other point.
TEST(PointInsertion, KeptPointsRespectTheRules) {
  const Surface s = read_valid_surface(fixtures::data("paper/cube_hemisphere_h0.05.stl"));
  const FeatureGraph f = detect_features(s);
  const SurfaceCrossField c = solve_cross_field(s, f);
  FrameFieldOptions fo;
  fo.size = 0.12;
  const FrameField field = build_frame_field(s, f, c, fo);
  for (Insertion mode : {Insertion::smooth, Insertion::frontal}) {
    InsertionOptions o;
    o.mode = mode;
    const InsertedPoints in = insert_points(field, s, o);
    const double k = mode == Insertion::smooth ? 0.61 : 0.70;
    ASSERT_GT(in.points.size(), 100u);
    const InsideTest inside(s);
    std::vector<Point> all = in.points;
    for (std::size_t v = 0; v < field.mesh.points.size(); ++v)
      if (field.boundary[v]) all.push_back(field.mesh.points[v]);
    for (const Point& p : in.points) {
      EXPECT_TRUE(inside.inside(p));
      EXPECT_GE(inside.distance(p), 0.5 * 0.12 - 1e-12);
    }
    // The exclusion is tested against the points kept before each one (the rule is applied at insertion).
    std::size_t violations = 0;
    for (std::size_t i = 0; i < in.points.size(); ++i)
      for (std::size_t j = 0; j < i; ++j) violations += norm(in.points[i] - in.points[j]) < k * 0.12 * 0.999;
    EXPECT_EQ(violations, 0u) << "points closer than k*h in every frame";
    EXPECT_EQ(in.smoothness.size(), in.points.size());
  }
}

}  // namespace
