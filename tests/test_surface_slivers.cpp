// A resampled boundary's slivers (src/resample/open_caps.cpp, collapse_needles.cpp): a cap's vertex almost on its
// opposite edge, and a needle's edge far shorter than its others between two feature curves that run a few
// thousandths apart, both on a unit box's top face at the edge it shares with the front face (h = 1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "fixtures.hpp"
#include "hexdom/validate.hpp"
#include "resample/open_caps.hpp"

using namespace hexdom;

namespace {

// The unit box with a patch per face; `top` replaces its top face's two triangles (corners 4, 5, 7, 6 at z = 1, 4-5
// the edge at y = 0 it shares with the front face 0, 1, 5, 4) and `front` its front face's, with the points added;
// the first `strip` triangles of `top` make a patch of their own (6).
Surface box_with(const std::vector<Point>& added, const std::vector<Triangle>& top, const std::vector<Triangle>& front,
                 std::size_t strip = 0) {
  Surface s = fixtures::box(1, 1, 1);
  for (std::size_t t = 0; t < s.triangles.size(); ++t) s.patch.push_back(static_cast<int>(t / 2));
  const int top_patch = 1, front_patch = 2;
  std::vector<Triangle> triangles;
  std::vector<int> patch;
  for (std::size_t t = 0; t < s.triangles.size(); ++t)
    if (s.patch[t] != top_patch && (s.patch[t] != front_patch || front.empty()))
      triangles.push_back(s.triangles[t]), patch.push_back(s.patch[t]);
  for (std::size_t k = 0; k < top.size(); ++k) triangles.push_back(top[k]), patch.push_back(k < strip ? 6 : top_patch);
  for (const Triangle& t : front) triangles.push_back(t), patch.push_back(front_patch);
  s.points.insert(s.points.end(), added.begin(), added.end());
  s.triangles = triangles;
  s.patch = patch;
  return s;
}

// The largest share of a triangle's longest edge that its height over that edge, and its shortest edge, fall under.
void expect_no_sliver(const Surface& s) {
  for (const Triangle& x : s.triangles) {
    double shortest = HUGE_VAL, longest = 0;
    for (int k = 0; k < 3; ++k) {
      const double l = norm(s.points[x[(k + 1) % 3]] - s.points[x[k]]);
      shortest = std::min(shortest, l), longest = std::max(longest, l);
    }
    EXPECT_GE(norm(area_normal(s, x)), resampling::SliverLimits{}.cap_height_share * longest * longest);
    EXPECT_GE(shortest, resampling::SliverLimits{}.needle_length_share * longest);
  }
}

}  // namespace

TEST(SurfaceSlivers, ACapAcrossAFeatureEdgeIsFlippedOntoTheOtherFace) {
  // b = 8, 2e-4 inside the top face from its edge 4-5: the triangle 4, 5, b is a cap.
  Surface s = box_with({{0.5, 2e-4, 1}}, {{4, 5, 8}, {5, 7, 8}, {7, 4, 8}, {4, 7, 6}}, {});
  SurfaceReport before_report;
  Surface before = s;
  ASSERT_TRUE((before_report = check_surface(before)).valid()) << before_report.refusal;
  double volume_left = 1e-4;
  EXPECT_EQ(resampling::open_caps(s, 1.0, {}, &volume_left), 1u);
  EXPECT_NEAR(volume_left, 1e-4 - 0.5 * 2e-4 / 3, 1e-12);  // the tetrahedron b, 4, 5, 0
  Surface after = s;
  const SurfaceReport report = check_surface(after);
  ASSERT_TRUE(report.valid()) << report.refusal;
  EXPECT_EQ(report.flipped_triangles, 0u);
  EXPECT_NEAR(report.volume, 1.0 - 0.5 * 2e-4 / 3, 1e-12);  // the corner along 4-5 cut under b
  expect_no_sliver(s);
  // The cap's edge is gone, replaced by b-0 (0 the front triangle's far corner), and the two triangles on it are the
  // front face's patch (2): the curve between the faces runs through b.
  int through_b_on_front = 0, on_b0 = 0;
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const Triangle& x = s.triangles[t];
    const bool has4 = std::count(x.begin(), x.end(), 4), has5 = std::count(x.begin(), x.end(), 5);
    EXPECT_FALSE(has4 && has5);
    through_b_on_front += std::count(x.begin(), x.end(), 8) && s.patch[t] == 2;
    on_b0 += std::count(x.begin(), x.end(), 8) && std::count(x.begin(), x.end(), 0);
  }
  EXPECT_EQ(through_b_on_front, 2);
  EXPECT_EQ(on_b0, 2);
}

TEST(SurfaceSlivers, ANeedleIsCollapsedOntoTheCurvePoint) {
  // m = 8 splits the edge 4-5, b = 9 two thousandths from it inside the top face, on the border of a strip patch
  // (4, m, b and m, 5, b): both are on curves, and the strip's two triangles are needles.
  Surface s = box_with({{0.5, 0, 1}, {0.5, 0.002, 1}}, {{4, 8, 9}, {8, 5, 9}, {5, 7, 9}, {7, 6, 9}, {6, 4, 9}},
                       {{0, 1, 5}, {0, 5, 8}, {0, 8, 4}}, 2);
  Surface before = s;
  const SurfaceReport before_report = check_surface(before);
  ASSERT_TRUE(before_report.valid()) << before_report.refusal;
  std::vector<int> map;
  double volume_left = 1e-4;
  EXPECT_EQ(resampling::collapse_needles(s, 1.0, {}, &volume_left, &map), 1u);
  ASSERT_EQ(map.size(), 10u);
  EXPECT_EQ(map[9], -1);  // b merged into m (both on two patches: the first end kept)
  EXPECT_EQ(map[8], 8);
  EXPECT_EQ(s.points.size(), 9u);
  EXPECT_EQ(s.patch.size(), s.triangles.size());
  Surface after = s;
  const SurfaceReport report = check_surface(after);
  ASSERT_TRUE(report.valid()) << report.refusal;
  EXPECT_EQ(std::count(s.patch.begin(), s.patch.end(), 6), 0);  // both of the strip's triangles were on m-b
  // b's fan on the top face now at m: the same triangles, turned the same way.
  for (const Triangle& fan : std::vector<Triangle>{{5, 7, 8}, {7, 6, 8}, {6, 4, 8}}) {
    const bool found = std::any_of(s.triangles.begin(), s.triangles.end(), [&](const Triangle& x) {
      for (int k = 0; k < 3; ++k)
        if (x[0] == fan[k] && x[1] == fan[(k + 1) % 3] && x[2] == fan[(k + 2) % 3]) return true;
      return false;
    });
    EXPECT_TRUE(found) << fan[0] << " " << fan[1] << " " << fan[2];
  }
  expect_no_sliver(s);
}

// The unit box with its corner (1, 1, 1) cut by a chamfer e wide: the three faces there are pentagons fanned from a
// far corner, so each has a needle on the chamfer's edge, and the chamfer (patch 6) is a triangle with every corner
// on three patches.
Surface chamfered_box(double e) {
  Surface s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0},     {1, 1, 0},     {0, 0, 1},
              {1, 0, 1}, {0, 1, 1}, {1 - e, 1, 1}, {1, 1 - e, 1}, {1, 1, 1 - e}};  // 7 = a, 8 = b, 9 = c
  const std::vector<std::pair<std::vector<int>, Vec3>> faces = {
      {{0, 2, 3, 1}, {0, 0, -1}},   {{4, 5, 8, 7, 6}, {0, 0, 1}}, {{0, 1, 5, 4}, {0, -1, 0}},
      {{2, 6, 7, 9, 3}, {0, 1, 0}}, {{0, 4, 6, 2}, {-1, 0, 0}},   {{1, 3, 9, 8, 5}, {1, 0, 0}},
      {{7, 8, 9}, {1, 1, 1}}};
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const std::vector<int>& v = faces[f].first;
    for (std::size_t k = 1; k + 1 < v.size(); ++k) {
      Triangle t{v[0], v[k], v[k + 1]};
      if (dot(area_normal(s, t), faces[f].second) < 0) std::swap(t[1], t[2]);
      s.triangles.push_back(t);
      s.patch.push_back(static_cast<int>(f));
    }
  }
  return s;
}

TEST(SurfaceSlivers, AChamferUnderTheSpacingIsCollapsedToACorner) {
  // e = 0.001 at h = 1: the chamfer's edges (0.0014) are under 5 % of h. A merge turns the needle beside it past
  // 20 degrees (a needle's normal follows its short edge) and makes a needle of the chamfer's next edge, taken by the
  // next pass: the chamfer's three corners become one.
  const double e = 0.001;
  Surface s = chamfered_box(e);
  Surface before = s;
  const SurfaceReport before_report = check_surface(before);
  ASSERT_TRUE(before_report.valid()) << before_report.refusal;
  ASSERT_EQ(before_report.flipped_triangles, 0u);
  std::vector<int> map;
  double volume_left = 1e-2;
  EXPECT_EQ(resampling::collapse_needles(s, 1.0, {}, &volume_left, &map), 2u);
  ASSERT_EQ(map.size(), 10u);
  EXPECT_EQ(std::count(map.begin() + 7, map.end(), -1), 2);  // two of a, b, c merged into the third
  EXPECT_EQ(s.points.size(), 8u);
  EXPECT_EQ(std::count(s.patch.begin(), s.patch.end(), 6), 0);  // the chamfer is gone
  Surface after = s;
  const SurfaceReport report = check_surface(after);
  ASSERT_TRUE(report.valid()) << report.refusal;
  EXPECT_EQ(report.flipped_triangles, 0u);
  // The point left of the three is a corner of the three faces the chamfer cut: top (1), back (3) and right (5).
  const auto kept = static_cast<std::size_t>(std::max_element(map.begin() + 7, map.end()) - map.begin());
  std::set<int> patches_at_kept;
  for (std::size_t t = 0; t < s.triangles.size(); ++t)
    if (std::count(s.triangles[t].begin(), s.triangles[t].end(), map[kept])) patches_at_kept.insert(s.patch[t]);
  EXPECT_EQ(patches_at_kept, (std::set<int>{1, 3, 5}));
  EXPECT_NEAR(report.volume, 1.0, e);  // the corner moved by e at most
  EXPECT_NEAR(1e-2 - volume_left, std::fabs(report.volume - before_report.volume), 1e-12);
  expect_no_sliver(s);
}

TEST(SurfaceSlivers, AWellShapedSurfaceIsLeftAsItIs) {
  Surface s = box_with({}, {{4, 5, 7}, {4, 7, 6}}, {});
  const Surface before = s;
  std::vector<int> map;
  double volume_left = 1e-4;
  EXPECT_EQ(resampling::open_caps(s, 1.0, {}, &volume_left), 0u);
  EXPECT_EQ(resampling::collapse_needles(s, 1.0, {}, &volume_left, &map), 0u);
  EXPECT_TRUE(map.empty());
  EXPECT_EQ(s.triangles, before.triangles);
}
