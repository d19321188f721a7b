// A remeshed boundary made to follow its input within a share of the size it is meshed at (fit_remeshing).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "hexdom/boundary_resample.hpp"
#include "hexdom/features.hpp"
#include "hexdom/inside.hpp"
#include "hexdom/validate.hpp"
#include "lattice.hpp"
#include "resample/remesh_patches.hpp"

using namespace hexdom;

namespace {

// A unit cube with a smooth bump on its top face, `height` high and about `width` across (no edge of it sharp
// enough to be a feature): a scan's ear or nose, narrower than the size it is remeshed at.
Surface bumped_cube(double height, double width) {
  Surface s = lattice::grid_box_surface(80, 1.0 / 80);
  for (Point& p : s.points)
    if (p[2] > 1 - 1e-9) {
      const double r = std::hypot(p[0] - 0.5, p[1] - 0.5) / width;
      p[2] += height * std::exp(-r * r);
    }
  return s;
}

double farthest_input_vertex(const Surface& input, const Surface& s) { return InsideTest(s).farthest(input.points); }

TEST(FitRemeshing, ABumpRoundedOffByTheRemeshingIsFollowedAgain) {
  const Surface input = bumped_cube(0.1, 0.08);
  const FeatureGraph features = detect_features(input);
  ASSERT_EQ(features.patch_count, 6);  // the bump is no feature
  const double size = 0.25;
  resampling::RemeshRequest whole;
  whole.selected.assign(input.triangles.size(), 1);
  whole.patch = features.patch;
  whole.input = &input;
  whole.input_patch = features.patch;
  whole.target = size;
  Surface remeshed = resampling::remesh_patches(input, whole);
  const double before = farthest_input_vertex(input, remeshed);
  const std::size_t triangles_before = remeshed.triangles.size();
  auto lower_half = [](const Surface& x) {  // the triangles with every corner under z = 0.5
    std::vector<std::array<Point, 3>> out;
    for (const Triangle& t : x.triangles)
      if (std::all_of(t.begin(), t.end(), [&](int v) { return x.points[v][2] < 0.5; }))
        out.push_back({x.points[t[0]], x.points[t[1]], x.points[t[2]]});
    std::sort(out.begin(), out.end());
    return out;
  };
  const auto far_from_bump = lower_half(remeshed);
  const int rounds = fit_remeshing(remeshed, input, features.patch, size, 0.2, 0.005);
  const double after = farthest_input_vertex(input, remeshed);
  std::printf("bump: input %.3f h from the remeshing at h = %.2f, %.3f h after %d rounds; %zu -> %zu triangles\n",
              before / size, size, after / size, rounds, triangles_before, remeshed.triangles.size());
  ASSERT_GT(before, 0.2 * size);  // the case: rounded off past the deviation
  EXPECT_GE(rounds, 1);
  EXPECT_LE(after, 0.2 * size);
  Surface check = remeshed;
  const SurfaceReport report = check_surface(check);
  EXPECT_TRUE(report.valid()) << report.refusal;
  EXPECT_EQ(report.genus, 0);
  EXPECT_NEAR(enclosed_volume(remeshed), enclosed_volume(input), 0.005 * enclosed_volume(input));
  // Finer only near the bump: away from it the remeshing's triangles stay as they were.
  EXPECT_EQ(lower_half(remeshed), far_from_bump);
}

}  // namespace
