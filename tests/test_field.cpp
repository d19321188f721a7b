// Frames, the boundary cross field, the 3D frame field and its smoothness.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <random>

#include "fixtures.hpp"
#include "hexdom/cross_field.hpp"
#include "hexdom/features.hpp"
#include "hexdom/frame.hpp"
#include "hexdom/frame_field.hpp"
#include "hexdom/io.hpp"
#include "hexdom/validate.hpp"

using namespace hexdom;

namespace {

constexpr double pi = 3.14159265358979323846;

Quaternion random_frame(std::mt19937& rng) {
  std::normal_distribution<double> g;
  return normalized({g(rng), g(rng), g(rng), g(rng)});
}

double brute_force_distance(const Quaternion& a, const Quaternion& b) {
  double best = HUGE_VAL;
  for (const Quaternion& s : cube_symmetries()) best = std::min(best, norm(rotation_vector(conjugate(a) * b * s)));
  return best;
}

TEST(Frame, DistanceIsAMetricOnCrosses) {
  std::mt19937 rng(42);
  double largest = 0;
  for (int i = 0; i < 2000; ++i) {
    const Quaternion a = random_frame(rng), b = random_frame(rng);
    const double d = frame_distance(a, b);
    EXPECT_NEAR(d, brute_force_distance(a, b), 1e-9);
    EXPECT_NEAR(d, frame_distance(b, a), 1e-12);
    EXPECT_NEAR(frame_distance(a, a), 0.0, 1e-7);
    for (const Quaternion& s : cube_symmetries()) EXPECT_NEAR(frame_distance(a, b * s), d, 1e-7);
    largest = std::max(largest, d);
    // The closest representative is at that distance.
    EXPECT_NEAR(norm(rotation_vector(conjugate(a) * closest_representative(a, b))), d, 1e-9);
  }
  // The largest possible distance is about 62.8 degrees.
  EXPECT_LE(largest, 62.81 * pi / 180);
  EXPECT_GT(largest, 50 * pi / 180);
  // The paper's estimator is zero for equal frames and never below the true distance.
  for (int i = 0; i < 200; ++i) {
    const Quaternion a = random_frame(rng), b = random_frame(rng);
    EXPECT_NEAR(paper_frame_distance(a, a), 0.0, 1e-6);
    EXPECT_GE(paper_frame_distance(a, b), frame_distance(a, b) - 1e-9);
  }
}

TEST(Frame, AxesRoundTrip) {
  std::mt19937 rng(7);
  for (int i = 0; i < 100; ++i) {
    const Quaternion q = random_frame(rng);
    const auto a = axes(q);
    EXPECT_NEAR(frame_distance(q, from_axes(a[0], a[1], a[2])), 0.0, 1e-7);
    EXPECT_NEAR(norm(rotation_vector(conjugate(q) * from_rotation_vector(rotation_vector(q)))), 0.0, 1e-9);
  }
}

struct Field {
  Surface surface;
  FeatureGraph features;
  SurfaceCrossField cross;
  FrameField field;
};

Field field_of(Surface s, double h, FrameFieldOptions o = {}) {
  Field f;
  f.surface = std::move(s);
  f.features = detect_features(f.surface);
  f.cross = solve_cross_field(f.surface, f.features);
  o.size = h;
  f.field = build_frame_field(f.surface, f.features, f.cross, o);
  return f;
}

bool axis_aligned(const Quaternion& q, double tol) {
  for (const Vec3& a : axes(q)) {
    const double m = std::max({std::fabs(a[0]), std::fabs(a[1]), std::fabs(a[2])});
    if (m < 1 - tol) return false;
  }
  return true;
}

TEST(FrameField, UnitCubeIsAxisAligned) {
  const Field f = field_of(read_valid_surface(fixtures::data("paper/cube_h0.1.stl")), 0.2);
  EXPECT_EQ(f.features.edges.size(), 12u * 10u);
  EXPECT_EQ(f.features.corners.size(), 8u);
  EXPECT_EQ(f.features.patch_count, 6);
  // The surface cross field is smooth away from the corners (where it is singular) and their neighbours.
  std::vector<char> near_corner(f.surface.points.size(), 0);
  for (const Triangle& t : f.surface.triangles)
    for (int a : t)
      if (f.features.is_corner[a])
        for (int b : t) near_corner[b] = 1;
  for (std::size_t v = 0; v < f.surface.points.size(); ++v) {
    EXPECT_NEAR(norm(f.cross.d1[v]), 1.0, 1e-9);
    EXPECT_NEAR(dot(f.cross.d1[v], f.cross.normal[v]), 0.0, 1e-9);
    if (!near_corner[v]) EXPECT_GT(f.cross.smoothness[v], 1 - 1e-4) << "vertex " << v;
  }
  for (std::size_t v = 0; v < f.field.frame.size(); ++v) {
    EXPECT_TRUE(axis_aligned(f.field.frame[v], 1e-6)) << "node " << v;
    EXPECT_GT(f.field.smoothness[v], 1 - 1e-6);
  }
}

// Away from the caps, every frame has an axis along the cylinder's. Grown from the whole boundary, near the wall
// another one is radial (inside, the field then has singular lines parallel to the axis, as a 4-symmetric field
// that is radial on the wall must); grown from the flat caps by default, the interior takes the caps' frames.
TEST(FrameField, CylinderFollowsAxisAndRadius) {
  Surface s = fixtures::cylinder(64, 16);
  ASSERT_TRUE(check_surface(s).valid());
  for (FrameInit init : {FrameInit::smoothest, FrameInit::flat}) {
    FrameFieldOptions o;
    o.init = init;
    const Field f = field_of(s, 0.15, o);
    EXPECT_EQ(f.features.curves.size(), 2u);  // the two rims
    int near_wall = 0, all = 0;
    for (std::size_t v = 0; v < f.field.frame.size(); ++v) {
      const Point& p = f.field.mesh.points[v];
      const double r = std::hypot(p[0], p[1]);
      if (p[2] < 0.4 || p[2] > 1.6 || r < 1e-9) continue;
      const Vec3 radial{p[0] / r, p[1] / r, 0};
      double best_axis = 0, best_radial = 0;
      for (const Vec3& a : axes(f.field.frame[v])) {
        best_axis = std::max(best_axis, std::fabs(a[2]));
        best_radial = std::max(best_radial, std::fabs(dot(a, radial)));
      }
      EXPECT_GT(best_axis, std::cos(1 * pi / 180)) << "node at r = " << r << ", z = " << p[2];
      ++all;
      if (r < 0.85 || init != FrameInit::smoothest) continue;
      EXPECT_GT(best_radial, std::cos(10 * pi / 180)) << "node at r = " << r << ", z = " << p[2];
      ++near_wall;
    }
    EXPECT_GT(all, 200);
    if (init == FrameInit::smoothest) EXPECT_GT(near_wall, 100);
  }
}

TEST(FrameField, SmoothingLowersTheEnergyAndIsDeterministic) {
  const Surface s = read_valid_surface(fixtures::data("paper/cube_hemisphere_h0.05.stl"));
  FrameFieldOptions o;
  o.size = 0.1;
  Field one, two;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = field_of(s, 0.1, o);
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    two = field_of(s, 0.1, o);
  }
  EXPECT_LT(one.field.stats.energy_after, one.field.stats.energy_before);
  ASSERT_EQ(one.field.frame.size(), two.field.frame.size());
  for (std::size_t v = 0; v < one.field.frame.size(); ++v) {
    ASSERT_EQ(one.field.frame[v].w, two.field.frame[v].w);
    ASSERT_EQ(one.field.frame[v].x, two.field.frame[v].x);
    ASSERT_EQ(one.field.frame[v].y, two.field.frame[v].y);
    ASSERT_EQ(one.field.frame[v].z, two.field.frame[v].z);
  }
  // Sweep by sweep, the weighted energy (weights of the sweep's smoothness) does not go up.
  Field f = field_of(s, 0.1, [] {
    FrameFieldOptions z;
    z.iterations = 0;
    return z;
  }());
  for (int i = 0; i < 10; ++i) {
    f.field.smoothness = frame_smoothness(f.field, o.estimator);  // what the sweep computes first
    const double before = weighted_frame_energy(f.field, o);
    smoothing_sweep(f.field, o);
    const double after = weighted_frame_energy(f.field, o);
    EXPECT_LE(after, before * (1 + 1e-12)) << "sweep " << i;
  }
}

// The smoother skips the nodes whose inputs did not change since their last visit: the same frames bit for bit as
// sweeps that visit every node (each `smoothing_sweep` is a new smoother's first sweep), in fewer visits.
TEST(FrameField, SkippingUnchangedNodesGivesTheSameField) {
  const Surface s = read_valid_surface(fixtures::data("paper/cube_hemisphere_h0.05.stl"));
  FrameFieldOptions o;
  o.iterations = 0;
  Field every = field_of(s, 0.08, o), skipping = every;
  FrameSmoother smoother(skipping.field, o);
  std::size_t visits = 0;
  const std::size_t n = every.field.frame.size();
  for (int i = 0; i < 12; ++i) {
    const double a = smoothing_sweep(every.field, o);
    const double b = smoother.sweep();
    EXPECT_EQ(a, b) << "sweep " << i;
    visits += smoother.visited();
  }
  for (std::size_t v = 0; v < n; ++v) {
    ASSERT_EQ(every.field.frame[v].w, skipping.field.frame[v].w) << v;
    ASSERT_EQ(every.field.frame[v].x, skipping.field.frame[v].x) << v;
    ASSERT_EQ(every.field.frame[v].y, skipping.field.frame[v].y) << v;
    ASSERT_EQ(every.field.frame[v].z, skipping.field.frame[v].z) << v;
  }
  EXPECT_LT(visits, 12 * n * 3 / 4);  // measured: about 45 %
}

}  // namespace

namespace {

// The paper's Fig. 7: on the cube + half-sphere the rough nodes are under the half-sphere's rim, the cube's lower
// part is smooth. Measured: mean smoothness of interior nodes by distance to the rim circle.
TEST(FrameField, CubeHemisphereIsRoughUnderTheRim) {
  const Field f = field_of(read_valid_surface(fixtures::data("paper/cube_hemisphere_h0.05.stl")), 0.08);
  double near_sum = 0, far_sum = 0;
  int near = 0, far = 0;
  for (std::size_t v = 0; v < f.field.frame.size(); ++v) {
    if (f.field.boundary[v]) continue;
    const Point& p = f.field.mesh.points[v];
    const double d = std::hypot(std::hypot(p[0] - 0.5, p[1] - 0.5) - 0.5, p[2] - 1.0);
    if (d < 0.15) near_sum += f.field.smoothness[v], ++near;
    if (d > 0.6) far_sum += f.field.smoothness[v], ++far;
  }
  ASSERT_GT(near, 50);
  ASSERT_GT(far, 50);
  std::printf("mean smoothness: %.3f within 0.15 of the rim (%d nodes), %.3f beyond 0.6 (%d nodes)\n", near_sum / near,
              near, far_sum / far, far);
  EXPECT_LT(near_sum / near, far_sum / far - 0.08);
  EXPECT_GT(far_sum / far, 0.98);
}

// Of the interior nodes where `chosen` holds (counted in `n`), the share whose frame is within 10 degrees of the axes.
template <class Chosen>
double share_along_the_axes(const Field& f, int& n, const Chosen& chosen) {
  int good = 0;
  n = 0;
  for (std::size_t v = 0; v < f.field.frame.size(); ++v) {
    if (f.field.boundary[v] || !chosen(f.field.mesh.points[v])) continue;
    ++n;
    good += axis_aligned(f.field.frame[v], 1 - std::cos(10 * pi / 180));
  }
  return n ? static_cast<double>(good) / n : 0.0;
}

// The paper's Fig. 7 text: "the cross field in the center of the half-sphere and in the cube is clearly not affected
// by the surrounding boundaries". Growing the interior from the smoothest boundary first gives that; starting from
// the nearest boundary node leaves the half-sphere's radial frames inside it. Measured: interior nodes of the
// half-sphere (z > 1.05, 0.15 to 0.4 from its centre) whose frame is within 10 degrees of the cube's axes.
TEST(FrameField, HalfSphereCentreFollowsTheCube) {
  const Surface s = read_valid_surface(fixtures::data("paper/cube_hemisphere_h0.05.stl"));
  double aligned[3] = {0, 0, 0};
  int count = 0;
  for (FrameInit init : {FrameInit::smoothest, FrameInit::nearest, FrameInit::flat}) {
    FrameFieldOptions o;
    o.init = init;
    aligned[static_cast<int>(init)] = share_along_the_axes(field_of(s, 0.05, o), count, [](const Point& p) {
      const double r = std::hypot(p[0] - 0.5, p[1] - 0.5, p[2] - 1.0);
      return p[2] >= 1.05 && r >= 0.15 && r <= 0.4;
    });
    ASSERT_GT(count, 30);
  }
  const double smoothest = aligned[static_cast<int>(FrameInit::smoothest)],
               nearest = aligned[static_cast<int>(FrameInit::nearest)],
               flat = aligned[static_cast<int>(FrameInit::flat)];
  std::printf(
      "half-sphere inside (%d nodes) cube-aligned: %.0f %% grown from the smoothest, %.0f %% from the flat faces, "
      "%.0f %% from the nearest\n",
      count, 100 * smoothest, 100 * flat, 100 * nearest);
  EXPECT_GE(smoothest, 0.8);
  EXPECT_GE(flat, 0.8);
  EXPECT_LT(nearest, smoothest - 0.3);
  // Finer, the half-sphere turns by less per cell, but it is no flat face to grow the inside from; and the cube's
  // top, whose cross field turns round the half-sphere's rim, is a flat face below the uniform ones: the same frames
  // inside the half-sphere and in the cube's top layer under it.
  const auto fine = field_of(s, 0.02, {});
  int in_sphere = 0, under = 0;
  const double sphere_share = share_along_the_axes(fine, in_sphere, [](const Point& p) {
    const double r = std::hypot(p[0] - 0.5, p[1] - 0.5, p[2] - 1.0);
    return p[2] >= 1.05 && r >= 0.15 && r <= 0.4;
  });
  const double under_share = share_along_the_axes(fine, under, [](const Point& p) {
    return p[2] >= 0.8 && p[2] <= 0.96 && std::hypot(p[0] - 0.5, p[1] - 0.5) <= 0.45;
  });
  std::printf(
      "at h = 0.02, cube-aligned from the flat faces: %.0f %% of %d nodes inside the half-sphere, %.0f %% of %d "
      "under it\n",
      100 * sphere_share, in_sphere, 100 * under_share, under);
  EXPECT_GT(in_sphere, 300);
  EXPECT_GT(under, 300);
  EXPECT_GE(sphere_share, 0.8);
  EXPECT_GE(under_share, 0.8);
}

// A solid with no flat face (an ellipsoid, semi-axes 2, 1 and 0.7): grown from its curved boundary the interior
// is a patchwork of the boundary's frames, whose seams no hexahedron crosses; with no flat region to grow from, the
// default takes the solid's principal axes inside, one frame along its length. Measured on the nodes well inside:
// the share within 10 degrees of the ellipsoid's axes.
TEST(FrameField, ASolidWithNoFlatFaceTakesItsPrincipalAxesInside) {
  Surface ellipsoid = fixtures::icosphere(4);
  for (Point& p : ellipsoid.points) p = Point{2 * p[0], p[1], 0.7 * p[2]};
  const double h = 0.2;
  double aligned[3] = {0, 0, 0};
  int count = 0;
  for (FrameInit init : {FrameInit::smoothest, FrameInit::flat}) {
    FrameFieldOptions o;
    o.init = init;
    aligned[static_cast<int>(init)] = share_along_the_axes(field_of(ellipsoid, h, o), count, [](const Point& p) {
      // Inside the ellipsoid shrunk to 0.63 of its size: 1.3 h deep across its thinnest axis, more elsewhere.
      return 1 - std::pow(p[0] / 2, 2) - std::pow(p[1], 2) - std::pow(p[2] / 0.7, 2) >= 0.6;
    });
    ASSERT_GT(count, 20);
  }
  const double smoothest = aligned[static_cast<int>(FrameInit::smoothest)],
               flat = aligned[static_cast<int>(FrameInit::flat)];
  std::printf("ellipsoid inside (%d nodes) along its axes: %.0f %% grown from the boundary, %.0f %% by default\n",
              count, 100 * smoothest, 100 * flat);
  EXPECT_GE(flat, 0.9);
  EXPECT_LT(smoothest, 0.5);
}

}  // namespace
