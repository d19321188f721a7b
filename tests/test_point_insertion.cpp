// Point insertion and the end-to-end pipeline (`hexdom mesh`).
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
#include "lattice.hpp"
#include "pipeline_runs.hpp"

using namespace hexdom;
namespace fs = std::filesystem;

namespace {

TEST(Pipeline, GridCubeIsAlmostAllHexes) {
  MeshOptions o;
  o.size = 0.1;
  o.boundary = BoundaryMode::keep;  // the grid (n x n squares per face, quad-friendly) is the boundary
  const MeshResult r = mesh(lattice::grid_box_surface(10, 0.1), o);
  EXPECT_EQ(r.inserted_points, 729u);  // the 9^3 interior lattice, exactly
  EXPECT_TRUE(r.stats.valid());
  EXPECT_TRUE(r.stats.conforming());
  EXPECT_NEAR(r.stats.volume, 1.0, 1e-9);
  EXPECT_NEAR(r.stats.boundary_volume, r.stats.volume, 1e-9);
  EXPECT_GE(r.stats.hex_ratio_volume, 0.95);
  std::printf("grid cube, h = 0.1: %zu cells, hex ratio %.1f %% / %.1f %%\n", r.stats.cells,
              100 * r.stats.hex_ratio_number, 100 * r.stats.hex_ratio_volume);
}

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

// The paper's claim on its Fig. 6 case: ordering by smoothness gives more hexahedra than the frontal order, all else
// equal, with the input STL kept as the boundary (`--surface keep`).
TEST(Pipeline, SmoothBeatsFrontalOnTheCubeHemisphere) {
  MeshOptions o;
  o.size = 0.08;
  o.boundary = BoundaryMode::keep;
  const auto [smooth, frontal] = smooth_and_frontal(fixtures::data("paper/cube_hemisphere_h0.05.stl"), o,
                                                    "cube + half-sphere, --surface keep, h = 0.08");
  for (const MeshResult* r : {&smooth, &frontal}) {
    EXPECT_TRUE(r->stats.valid());
    EXPECT_TRUE(r->stats.conforming());
    EXPECT_NEAR(r->stats.boundary_volume, r->stats.volume, 1e-9 * r->stats.volume);
    // The boundary is the input's, but a boundary quad on the curved half-sphere is bilinear where the input had two
    // flat triangles: the volumes differ by that bulge only.
    EXPECT_NEAR(r->stats.volume, r->surface.volume, 2e-4 * r->surface.volume);
  }
  EXPECT_GT(smooth.stats.hex_ratio_volume, frontal.stats.hex_ratio_volume);
  EXPECT_GE(smooth.stats.hex_ratio_volume, 0.25);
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

}  // namespace
