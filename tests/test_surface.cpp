// Every real surface reads and validates; every broken one gets the answer data/bad/SOURCES.md expects.
#include <gtest/gtest.h>

#include <string>

#include "fixtures.hpp"
#include "hexdom/error.hpp"
#include "hexdom/io.hpp"
#include "hexdom/validate.hpp"

using namespace hexdom;

namespace {

struct RealCase {
  const char* file;
  std::size_t triangles;
  int genus;
  double volume;  // from data/real/SOURCES.md (the independent checker)
};

void PrintTo(const RealCase& c, std::ostream* os) { *os << c.file; }

class RealSurface : public ::testing::TestWithParam<RealCase> {};

TEST_P(RealSurface, ReadsAndValidates) {
  const RealCase c = GetParam();
  Surface s = read_surface(fixtures::data(c.file));
  const SurfaceReport r = check_surface(s);
  EXPECT_TRUE(r.valid()) << r.refusal;
  EXPECT_EQ(r.triangles, c.triangles);
  EXPECT_EQ(r.components, 1u);
  EXPECT_EQ(r.genus, c.genus);
  // The paper shapes are facetted: their volume is within 1 % of the exact one.
  EXPECT_NEAR(r.volume, c.volume, (std::string(c.file).rfind("paper/", 0) == 0 ? 1e-2 : 1e-5) * c.volume);
  EXPECT_EQ(r.flipped_triangles, 0u);
  EXPECT_EQ(r.self_intersections, 0u);
}

INSTANTIATE_TEST_SUITE_P(
    Real, RealSurface,
    ::testing::Values(
        RealCase{"real/fandisk.off", 12946, 0, 0.14036}, RealCase{"real/joint.off", 446, 2, 0.359494},
        RealCase{"real/anchor.off", 1050, 4, 0.143428}, RealCase{"real/couplingdown.off", 3714, 9, 0.19066},
        RealCase{"real/turbine.off", 18460, 11, 0.0363093}, RealCase{"real/cheese.off", 17786, 133, 0.000441185},
        RealCase{"real/pinion.off", 1300, 1, 0.821014}, RealCase{"real/TR12J_OCC.stl", 26966, 22, 8.71453e6},
        RealCase{"real/hinge.stl", 1212, 5, 6336.38}, RealCase{"real/lever.stl", 774, 6, 102310},
        RealCase{"real/M3x10_screw.stl", 15532, 0, 125.774}, RealCase{"real/frame_gmsh.msh", 5094, 25, 1.03334e7},
        RealCase{"real/t20_data_gmsh.msh", 854, 1, 18502.6}, RealCase{"real/linkrods_gmsh.msh", 6380, 2, 3.94896},
        RealCase{"real/armadillo.off", 52000, 0, 237850}, RealCase{"real/refined_elephant.off", 88928, 3, 0.0455922},
        RealCase{"real/knot1.off", 6400, 1, 0.0951747}, RealCase{"real/femur.off", 7798, 2, 0.020274},
        RealCase{"paper/cube_h0.1.stl", 1456, 0, 1.0}, RealCase{"paper/cube_hemisphere_h0.05.stl", 6596, 0, 1.2618}),
    [](const auto& info) {
      std::string n = info.param.file;
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

struct BadCase {
  const char* file;
  bool valid_after_repair;
  const char* refusal;  // start of the refusal
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.file; }

class BadSurface : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadSurface, GetsTheExpectedAnswer) {
  const BadCase c = GetParam();
  Surface s = read_surface(fixtures::data(c.file));
  const SurfaceReport r = check_surface(s);
  EXPECT_EQ(r.valid(), c.valid_after_repair) << r.refusal;
  if (!c.valid_after_repair) EXPECT_EQ(r.refusal.rfind(c.refusal, 0), 0u) << r.refusal;
  // A repaired surface must enclose its volume on the inside.
  if (c.valid_after_repair) {
    EXPECT_GT(r.volume, 0.0);
    EXPECT_GT(r.flipped_triangles, 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(Bad, BadSurface,
                         ::testing::Values(BadCase{"bad/man.off", false, "self-intersecting: 848 pairs"},
                                           BadCase{"bad/elk.off", false, "self-intersecting: 7 pairs"},
                                           BadCase{"bad/bad-stl-wing.stl", false, "self-intersecting: 53 pairs"},
                                           BadCase{"bad/bad-stl-tardis.stl", false, "self-intersecting: 6 pairs"},
                                           BadCase{"bad/mech-holes-shark.off", false, "not closed: 304 boundary edges"},
                                           BadCase{"bad/cow.off", false, "not manifold: 1 vertex"},
                                           BadCase{"bad/boeing.off", true, ""},
                                           BadCase{"bad/cube-shuffled.off", true, ""}),
                         [](const auto& info) {
                           std::string n = info.param.file;
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

TEST(Validate, RepairedCubeIsTheCube) {
  Surface s = read_surface(fixtures::data("bad/cube-shuffled.off"));
  const SurfaceReport r = check_surface(s);
  ASSERT_TRUE(r.valid());
  EXPECT_NEAR(r.volume, 8.0, 1e-12);  // the cube [-1, 1]^3
  EXPECT_EQ(r.misoriented_edges, 9u);
  // Once repaired, checking again finds nothing to repair.
  const SurfaceReport again = check_surface(s);
  EXPECT_EQ(again.misoriented_edges, 0u);
  EXPECT_EQ(again.flipped_triangles, 0u);
}

TEST(Validate, CavityStaysInwardAndVolumeSubtracts) {
  // The repair turns the inner cube inward.
  Surface s = fixtures::nested_cubes();
  const SurfaceReport r = check_surface(s);
  ASSERT_TRUE(r.valid()) << r.refusal;
  EXPECT_EQ(r.components, 2u);
  EXPECT_NEAR(r.volume, 27.0 - 1.0, 1e-12);
  EXPECT_EQ(r.flipped_triangles, 12u);
}

// The refusal-only check (the recombination's cavities) refuses what the whole check refuses, for the same reason,
// and repairs the orientation of what it keeps as the whole check does.
TEST(Validate, RefusalOnlyRefusesAndRepairsAsTheWholeCheck) {
  Surface crossing = fixtures::box(2, 2, 2);  // two boxes through each other: consistently oriented, crossing
  fixtures::add_box(crossing, {1, 1, 1}, {3, 3, 3});
  Surface inverted = fixtures::box(1, 2, 3);
  for (Triangle& t : inverted.triangles) std::swap(t[1], t[2]);
  const std::vector<Surface> cases = {read_surface(fixtures::data("bad/cube-shuffled.off")), fixtures::nested_cubes(),
                                      crossing, inverted, read_surface(fixtures::data("bad/man.off"))};
  CheckOptions refusal_only;
  refusal_only.refusal_only = true;
  std::size_t refused = 0;
  for (const Surface& c : cases) {
    Surface whole = c, quick = c;
    const SurfaceReport a = check_surface(whole), b = check_surface(quick, refusal_only);
    EXPECT_EQ(a.refusal, b.refusal);
    EXPECT_EQ(a.flipped_triangles, b.flipped_triangles);
    if (a.valid()) EXPECT_EQ(whole.triangles, quick.triangles);  // the same repairs
    refused += !a.valid();
  }
  EXPECT_EQ(refused, 2u);  // the crossing boxes (tested before any repair) and man.off
}

TEST(Validate, DegenerateTriangleIsRefused) {
  Surface s = read_surface(fixtures::data("paper/cube_h0.1.stl"));
  s.points.push_back(s.points[s.triangles[0][0]]);  // a zero-area sliver glued on: collinear points
  const Point a = s.points[s.triangles[0][0]], b = s.points[s.triangles[0][1]];
  s.points.back() = 0.5 * (a + b);
  s.triangles.push_back({s.triangles[0][0], s.triangles[0][1], static_cast<int>(s.points.size() - 1)});
  const SurfaceReport r = check_surface(s);
  EXPECT_FALSE(r.valid());
  EXPECT_EQ(r.degenerate_triangles, 1u);
  // The sliver, and the two triangles whose edge it shares (now an edge of three).
  EXPECT_EQ(r.defective.size(), 3u);
  EXPECT_EQ(r.defective.back(), static_cast<int>(s.triangles.size()) - 1);
}

// The triangles in a defect are listed (the boundary resampling keeps the input on the patches they belong to).
TEST(Validate, ListsTheTrianglesOfEachDefect) {
  Surface open = read_surface(fixtures::data("paper/cube_h0.1.stl"));
  const std::array<Point, 3> removed{open.points[open.triangles[5][0]], open.points[open.triangles[5][1]],
                                     open.points[open.triangles[5][2]]};
  open.triangles.erase(open.triangles.begin() + 5);
  SurfaceReport r = check_surface(open);  // welds the STL's vertices: compare corners by coordinates
  EXPECT_FALSE(r.valid());
  EXPECT_EQ(r.defective.size(), 3u);  // the three neighbours across the hole's edges
  for (int t : r.defective) {
    int shared = 0;
    for (int v : open.triangles[t]) shared += std::count(removed.begin(), removed.end(), open.points[v]) > 0;
    EXPECT_EQ(shared, 2) << "triangle " << t;
  }
  Surface twice = read_surface(fixtures::data("paper/cube_h0.1.stl"));
  twice.triangles.push_back(twice.triangles[7]);
  r = check_surface(twice);
  EXPECT_EQ(r.duplicate_triangles, 1u);
  // Both copies (and the neighbours whose edges now have three triangles).
  EXPECT_TRUE(std::binary_search(r.defective.begin(), r.defective.end(), 7));
  EXPECT_EQ(r.defective.back(), static_cast<int>(twice.triangles.size()) - 1);
}

TEST(Validate, ReadValidSurfaceThrowsWithTheFileName) {
  const std::string path = fixtures::data("bad/mech-holes-shark.off");
  try {
    read_valid_surface(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::invalid_geometry);
    EXPECT_EQ(std::string(e.what()), path + ": not closed: 304 boundary edges");
  }
}

}  // namespace
