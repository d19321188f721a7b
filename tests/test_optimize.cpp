// The optimization after the recombination (src/optimize.cpp): poor cells raised, and nothing the recombination
// guaranteed lost — the boundary where it was, the same cells, valid, conforming, hexahedra and prisms above the
// floor, quad faces within the fold limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

#include "core/faces.hpp"
#include "fixtures.hpp"
#include "hexdom/optimize.hpp"
#include "hexdom/pipeline.hpp"
#include "hexdom/quality.hpp"
#include "hexdom/recombine.hpp"
#include "hexdom/stats.hpp"
#include "invariants.hpp"
#include "lattice.hpp"
#include "pipeline_runs.hpp"

namespace {

using namespace hexdom;

std::size_t cells_below(const MixedMesh& m, double q) {
  std::size_t n = 0;
  for (const Cell& c : m.cells) n += scaled_jacobian(m, c) < q;
  return n;
}

double worst_of(const MixedMesh& m, CellType type) {
  double w = HUGE_VAL;
  for (const Cell& c : m.cells)
    if (c.type == type) w = std::min(w, scaled_jacobian(m, c));
  return w;
}

TEST(Optimize, RaisesPoorCellsAndKeepsWhatTheRecombinationGuaranteed) {
  // A strongly jittered lattice: hexes where the jitter allows, poor tets and closing cells between them.
  const TetMesh tets = lattice::jittered(7, 0.3, 5);
  MixedMesh m = recombine(tets);
  const MixedMesh before = m;
  const MeshStats s0 = compute_stats(before);
  const OptimizeStats st = optimize_vertices(m);
  const std::size_t poor0 = cells_below(before, 0.2), poor1 = cells_below(m, 0.2);
  std::printf("%zu cells, %zu below 0.2 before, %zu after; %zu of %zu vertices moved; worst %.4f -> %.4f\n",
              m.cells.size(), poor0, poor1, st.moved, st.vertices, st.worst_before, st.worst_after);
  ASSERT_GT(poor0, 0u) << "the case must have poor cells to be a test";
  EXPECT_LT(poor1, poor0 / 2);
  EXPECT_GT(st.moved, 0u);
  EXPECT_GE(st.worst_after, st.worst_before);
  // Same cells, same boundary faces; boundary vertices on the box's faces, those of its edges and corners where they
  // were, and some boundary vertices slid.
  ASSERT_EQ(m.cells.size(), before.cells.size());
  for (std::size_t i = 0; i < m.cells.size(); ++i) EXPECT_EQ(m.cells[i].v, before.cells[i].v);
  std::size_t slid = 0;
  for (const BoundaryFace& f : m.boundary)
    for (int k = 0; k < f.size; ++k) {
      const Point &now = m.points[f.v[k]], &was = before.points[f.v[k]];
      int on_sides = 0, kept = 0;
      for (int c = 0; c < 3; ++c) {
        const bool on_side = was[c] == 0.0 || was[c] == 7.0;
        on_sides += on_side;
        kept += on_side && now[c] == was[c];
      }
      EXPECT_EQ(kept, on_sides) << "a boundary vertex left its face";
      if (on_sides > 1) EXPECT_EQ(now, was) << "a vertex of the box's edges moved";
      slid += now != was;
    }
  EXPECT_GT(slid, 0u);
  const MeshStats s1 = lattice::expect_valid_recombination(m, tets);
  EXPECT_NEAR(s1.volume, s0.volume, 1e-12 * s0.volume);
  EXPECT_EQ(s1.hex_ratio_number, s0.hex_ratio_number);
  EXPECT_GE(worst_of(m, CellType::hex), RecombineOptions{}.min_quality);
  EXPECT_GE(worst_of(m, CellType::prism), RecombineOptions{}.min_quality);
  // Hexahedra and prisms keep their volumes to the tolerance, and some of their corners did move.
  std::size_t solids_changed = 0;
  for (std::size_t i = 0; i < m.cells.size(); ++i) {
    if (m.cells[i].type != CellType::hex && m.cells[i].type != CellType::prism) continue;
    const double v0 = cell_volume(before, before.cells[i]), v1 = cell_volume(m, m.cells[i]);
    EXPECT_LE(std::fabs(v1 - v0), OptimizeOptions{}.volume_tolerance * v0 * (1 + 1e-12));
    solids_changed += v1 != v0;
  }
  EXPECT_GT(solids_changed, 0u);
  // The boundary is found from the cells: without its list (so no patches), no boundary vertex moves.
  MixedMesh unlisted = before;
  unlisted.boundary.clear();
  optimize_vertices(unlisted);
  for (const BoundaryFace& f : m.boundary)
    for (int k = 0; k < f.size; ++k) EXPECT_EQ(unlisted.points[f.v[k]], before.points[f.v[k]]);
}

// A box whose six sides are six patches, the vertices of its edges moved along them before TetGen: the edge
// vertices slide along their edge (two coordinates kept exactly), the corners stay, the box keeps its volume, and
// fewer cells stay poor than with the edges held. Its sides one patch: the edges are folds, and their vertices stay
// where they are. Without an input surface (`hexdom recombine`) the curves stay too.
TEST(Optimize, CurveVerticesSlideAlongTheirCurve) {
  constexpr int n = 5;
  const MixedMesh one_patch = to_mixed_mesh(lattice::jittered(n, 0.35, 3, true));
  MixedMesh sides = one_patch;
  for (BoundaryFace& f : sides.boundary)
    for (int c = 0; c < 3; ++c) {
      const double x = sides.points[f.v[0]][c];
      if ((x == 0 || x == n) && sides.points[f.v[1]][c] == x && sides.points[f.v[2]][c] == x)
        f.patch = 2 * c + (x == n);
    }
  const double volume = compute_stats(one_patch).volume;
  std::size_t poor_with_edges_held = 0;
  double worst_with_edges_held = 0;
  const Surface box = lattice::grid_box_surface(n);  // the input the boundary stays on
  for (const MixedMesh* start : {&one_patch, static_cast<const MixedMesh*>(&sides)}) {
    MixedMesh m = *start;
    optimize_vertices(m, {}, &box);
    std::size_t slid = 0;
    for (std::size_t v = 0; v < m.points.size(); ++v) {
      const Point &now = m.points[v], &was = start->points[v];
      int on_sides = 0, kept = 0;
      for (int c = 0; c < 3; ++c) {
        const bool on_side = was[c] == 0.0 || was[c] == double(n);
        on_sides += on_side;
        kept += on_side && now[c] == was[c];
      }
      EXPECT_EQ(kept, on_sides) << "a boundary vertex left its side";
      if (on_sides == 3) EXPECT_EQ(now, was) << "a corner moved";
      slid += on_sides == 2 && now != was;
    }
    const std::size_t poor0 = cells_below(*start, 0.3), poor1 = cells_below(m, 0.3);
    std::printf("%s: %zu edge vertices slid, below 0.3 %zu -> %zu, worst %.4f -> %.4f\n",
                start == &sides ? "six patches" : "one patch", slid, poor0, poor1, worst_of(*start, CellType::tet),
                worst_of(m, CellType::tet));
    const MeshStats s = compute_stats(m);
    EXPECT_TRUE(s.valid());
    EXPECT_NEAR(s.volume, volume, 1e-9 * volume);
    if (start == &one_patch) {
      EXPECT_EQ(slid, 0u) << "one patch: its edges are folds, not curves, and stay";
      poor_with_edges_held = poor1, worst_with_edges_held = worst_of(m, CellType::tet);
      continue;
    }
    EXPECT_GT(slid, 0u);
    EXPECT_LT(poor1, poor0);
    EXPECT_LT(poor1, poor_with_edges_held);
    EXPECT_GT(worst_of(m, CellType::tet), worst_with_edges_held);
    MixedMesh no_input = *start;
    optimize_vertices(no_input);
    for (std::size_t v = 0; v < m.points.size(); ++v) {
      int on_sides = 0;
      for (int c = 0; c < 3; ++c) on_sides += start->points[v][c] == 0.0 || start->points[v][c] == double(n);
      if (on_sides >= 2) EXPECT_EQ(no_input.points[v], start->points[v]);
    }
  }
}

// The boundary faces of a mesh as sorted vertex keys, sorted.
std::vector<std::array<int, 4>> boundary_keys(const MixedMesh& m) {
  std::vector<std::array<int, 4>> keys;
  for (const Cell& c : m.cells) {
    const CellTopology& t = topology(c.type);
    for (int f = 0; f < t.faces; ++f) {
      std::array<int, 4> key{-1, -1, -1, -1};
      for (int k = 0; k < t.face[f].size; ++k) key[k] = c.v[t.face[f].v[k]];
      std::sort(key.begin(), key.begin() + t.face[f].size);
      keys.push_back(key);
    }
  }
  std::sort(keys.begin(), keys.end());
  std::vector<std::array<int, 4>> once;
  for (std::size_t i = 0; i < keys.size();) {
    std::size_t j = i;
    while (j < keys.size() && keys[j] == keys[i]) ++j;
    if (j - i == 1) once.push_back(keys[i]);
    i = j;
  }
  return once;
}

TEST(Optimize, FlipsRaiseTheWorstTetsAndKeepTheBoundaryAndTheVolume) {
  // TetGen's Delaunay tets of a jittered lattice: slivers among them, and pyramids' and hexes' walls kept out of it.
  const TetMesh tets = lattice::jittered(7, 0.3, 5);
  MixedMesh m = to_mixed_mesh(tets);
  const MixedMesh before = m;
  const std::size_t flips = flip_tets(m, 0.3);
  const std::size_t poor0 = cells_below(before, 0.1), poor1 = cells_below(m, 0.1);
  const double w0 = worst_of(before, CellType::tet), w1 = worst_of(m, CellType::tet);
  std::printf("%zu tets -> %zu, %zu flips; below 0.1 %zu -> %zu, worst %.4f -> %.4f\n", before.cells.size(),
              m.cells.size(), flips, poor0, poor1, w0, w1);
  ASSERT_GT(poor0, 0u) << "the case must have slivers to be a test";
  EXPECT_GT(flips, 0u);
  EXPECT_LT(poor1, poor0 / 2);
  EXPECT_GE(w1, w0);
  EXPECT_EQ(m.points, before.points);
  EXPECT_EQ(boundary_keys(m), boundary_keys(before));
  const MeshStats s0 = compute_stats(before), s1 = compute_stats(m);
  EXPECT_TRUE(s1.valid());
  EXPECT_TRUE(s1.conforming());
  EXPECT_NEAR(s1.volume, s0.volume, 1e-12 * s0.volume);
  // In a recombined mesh only tetrahedra change: the hexahedra, prisms and pyramids stay, node for node.
  MixedMesh mixed = recombine(tets);
  const MixedMesh mixed0 = mixed;
  flip_tets(mixed, 0.3);
  std::vector<Cell> others0, others1;
  for (const Cell& c : mixed0.cells)
    if (c.type != CellType::tet) others0.push_back(c);
  for (const Cell& c : mixed.cells)
    if (c.type != CellType::tet) others1.push_back(c);
  ASSERT_EQ(others1.size(), others0.size());
  for (std::size_t i = 0; i < others0.size(); ++i) EXPECT_EQ(others1[i].v, others0[i].v);
  EXPECT_EQ(boundary_keys(mixed), boundary_keys(mixed0));
  EXPECT_TRUE(compute_stats(mixed).conforming());
}

TEST(Optimize, NoSweepsLeavesTheMeshAsItIs) {
  const TetMesh tets = lattice::jittered(4, 0.3, 5);
  MixedMesh m = recombine(tets);
  const MixedMesh before = m;
  OptimizeOptions o;
  o.sweeps = 0;
  const OptimizeStats st = optimize_vertices(m, o);
  EXPECT_EQ(st.moved, 0u);
  EXPECT_EQ(m.points, before.points);
}

TEST(Optimize, ThePipelineRaisesThePaperCasesPoorCells) {
  MeshOptions o;
  o.size = 0.08;
  const auto [with, without] = mesh_as_given_and_changed(fixtures::data("paper/cube_hemisphere_h0.05.stl"), o,
                                                         [](MeshOptions& x) { x.optimize.sweeps = 0; });
  const std::size_t poor0 = cells_below(without.mesh, 0.1), poor1 = cells_below(with.mesh, 0.1);
  std::printf(
      "cube + half-sphere, h = 0.08: %zu cells below 0.1 without, %zu with; below 0.2 %zu, %zu (%zu vertices moved)\n",
      poor0, poor1, cells_below(without.mesh, 0.2), cells_below(with.mesh, 0.2), with.optimization.moved);
  // The flips change tetrahedra only; the other cells are the recombination's.
  for (CellType t : {CellType::hex, CellType::prism, CellType::pyramid})
    EXPECT_EQ(with.stats.by_type[static_cast<int>(t)].count, without.stats.by_type[static_cast<int>(t)].count);
  EXPECT_GT(with.optimization.flips, 0u);
  EXPECT_NEAR(with.stats.hex_ratio_volume, without.stats.hex_ratio_volume,
              OptimizeOptions{}.volume_tolerance * without.stats.hex_ratio_volume);
  // The closing leaves few cells below 0.1 (6 here): the optimization must not add any, and must halve those below
  // 0.2 (169 -> 28).
  EXPECT_LE(poor1, poor0);
  EXPECT_LT(cells_below(with.mesh, 0.2), cells_below(without.mesh, 0.2) / 2);
  lattice::expect_solver_ready(with.mesh);
  // Boundary vertices slid on the input: the volume no further from the input's than before, or 0.01 % of it, but
  // for the slivers peeled off the boundary (their volume, under 0.01 % of it).
  const double input = with.surface.volume;
  EXPECT_LE(
      std::fabs(with.stats.volume - input),
      std::max(std::fabs(without.stats.volume - input), 1e-4 * input) * (1 + 1e-9) + with.optimization.peeled_volume);
  EXPECT_LT(with.optimization.peeled_volume, 1e-4 * input);
  EXPECT_NEAR(with.stats.boundary_volume, with.stats.volume, 1e-9 * with.stats.volume);
  lattice::expect_cells_within_limits(with.mesh);
  // Each point keeps its insertion order and smoothness (the paper's Fig. 5(d)) though it moved.
  ASSERT_EQ(with.point_order.size(), without.point_order.size());
  std::size_t labelled = 0, same = 0;
  for (std::size_t v = 0; v < with.point_order.size(); ++v) {
    labelled += !std::isnan(without.point_order[v]);
    same += !std::isnan(without.point_order[v]) && with.point_order[v] == without.point_order[v] &&
            with.point_smoothness[v] == without.point_smoothness[v];
  }
  EXPECT_GT(labelled, with.point_order.size() / 2);
  EXPECT_EQ(same, labelled);
}

}  // namespace

namespace {

// A block of three tetrahedra whose top is a flat sliver: its faces abc and abd are the boundary (the edge ab just
// above the edge cd), its faces acd and bcd lie on two tets down to e. `lift`: how far ab is above cd.
MixedMesh block_with_a_sliver_on_top(double lift, int patch_of_abd) {
  MixedMesh m;
  m.points = {{0, 0, lift}, {1, 1, lift}, {1, 0, 0}, {0, 1, 0}, {0.5, 0.5, -1}};  // a b c d e
  for (const std::array<int, 4>& t : {std::array<int, 4>{0, 1, 2, 3}, {0, 2, 3, 4}, {1, 2, 3, 4}}) {
    Cell c;
    c.type = CellType::tet;
    std::copy(t.begin(), t.end(), c.v.begin());
    if (cell_volume(m, c) < 0) std::swap(c.v[0], c.v[1]);
    m.cells.push_back(c);
  }
  for (const CellFace& f : match_faces(m.cells).boundary) {
    BoundaryFace b;
    b.size = 3;
    std::copy(f.nodes.begin(), f.nodes.begin() + 3, b.v.begin());
    const bool abd = f.key[0] == 0 && f.key[1] == 1 && f.key[2] == 3;
    b.patch = abd ? patch_of_abd : 0;
    m.boundary.push_back(b);
  }
  return m;
}

// The sliver goes, its two inner faces become the boundary (facing up, the edge ab flipped into cd), the cells
// still fill their boundary; not across a group's border, and not where the boundary folds more than the limit.
TEST(Optimize, SliversFlatOnTheBoundaryArePeeledOff) {
  MixedMesh m = block_with_a_sliver_on_top(0.01, 0);
  ASSERT_LT(scaled_jacobian(m, m.cells[0]), 0.1);
  EXPECT_EQ(peel_boundary_slivers(m, 0.1, 20), 1u);
  ASSERT_EQ(m.cells.size(), 2u);
  const MeshStats s = compute_stats(m);
  EXPECT_TRUE(s.valid() && s.conforming());
  // The boundary faces the peeling kept and made are the cells' own boundary, oriented as the cells orient it.
  std::set<std::array<int, 4>> kept, cells_own;
  for (const BoundaryFace& f : m.boundary) {
    auto v = f.v;
    std::rotate(v.begin(), std::min_element(v.begin(), v.begin() + 3), v.begin() + 3);
    kept.insert(v);
  }
  for (const CellFace& f : match_faces(m.cells).boundary) {
    auto v = f.nodes;
    std::rotate(v.begin(), std::min_element(v.begin(), v.begin() + 3), v.begin() + 3);
    cells_own.insert(v);
  }
  EXPECT_EQ(kept, cells_own);
  EXPECT_EQ(m.boundary.size(), 6u);
  int up = 0;
  for (const BoundaryFace& f : m.boundary) {
    const bool top = std::count_if(f.v.begin(), f.v.begin() + 3, [](int v) { return v == 4; }) == 0;
    if (!top) continue;
    EXPECT_GT(cross(m.points[f.v[1]] - m.points[f.v[0]], m.points[f.v[2]] - m.points[f.v[0]])[2], 0);
    EXPECT_TRUE(std::count(f.v.begin(), f.v.begin() + 3, 2) && std::count(f.v.begin(), f.v.begin() + 3, 3));
    ++up;
  }
  EXPECT_EQ(up, 2);

  MixedMesh two_groups = block_with_a_sliver_on_top(0.01, 1);
  EXPECT_EQ(peel_boundary_slivers(two_groups, 0.1, 20), 0u);
  EXPECT_EQ(two_groups.cells.size(), 3u);
  // Lifted 0.3 the top is a ridge, its two faces 46 degrees apart (the tet's quality 0.55): left under 0.1, and
  // under 0.6 too while the fold limit is under 46 degrees.
  MixedMesh ridge = block_with_a_sliver_on_top(0.3, 0);
  EXPECT_EQ(peel_boundary_slivers(ridge, 0.1, 20), 0u);
  EXPECT_EQ(peel_boundary_slivers(ridge, 0.6, 40), 0u);
  EXPECT_EQ(peel_boundary_slivers(ridge, 0.6, 50), 1u);
}

// TetGen's tets of a jittered lattice: its slivers under 0.1 collapsed by an edge each. Inside only,
// the boundary stays point for point and the volume to rounding (38 -> 20 under 0.1); with the boundary too, its
// merges keep the volume within the limit's share, the boundary's points are points it had, and the worst cell, on
// the boundary, rises (38 -> 4 under 0.1, 0.014 -> 0.077). Valid and conforming either way.
TEST(Optimize, SliversAreCollapsed) {
  const MixedMesh tets = to_mixed_mesh(lattice::jittered(7, 0.3, 5));
  const std::size_t poor = cells_below(tets, 0.1);
  ASSERT_GT(poor, 0u) << "the case must have slivers to be a test";
  const double volume = compute_stats(tets).volume;
  std::set<Point> boundary_points;
  for (const BoundaryFace& f : tets.boundary)
    for (int k = 0; k < f.size; ++k) boundary_points.insert(tets.points[f.v[k]]);
  for (bool boundary : {false, true}) {
    MixedMesh m = tets;
    CollapseLimits limits;
    limits.below = 0.1;
    limits.boundary = boundary;
    const std::size_t merged = collapse_slivers(m, limits);
    drop_unused_points(m);
    const MeshStats s = compute_stats(m);
    std::printf("boundary %d: %zu merges, below 0.1 %zu -> %zu, worst %.4f -> %.4f\n", boundary, merged, poor,
                cells_below(m, 0.1), worst_of(tets, CellType::tet), worst_of(m, CellType::tet));
    EXPECT_GT(merged, 0u);
    EXPECT_LT(cells_below(m, 0.1), poor);
    EXPECT_GE(worst_of(m, CellType::tet), worst_of(tets, CellType::tet));
    EXPECT_TRUE(s.valid());
    EXPECT_TRUE(s.conforming());
    EXPECT_EQ(match_faces(m.cells).boundary.size(), m.boundary.size());
    std::set<Point> now;
    for (const BoundaryFace& f : m.boundary)
      for (int k = 0; k < f.size; ++k) now.insert(m.points[f.v[k]]);
    if (!boundary) {
      EXPECT_EQ(now, boundary_points);
      EXPECT_NEAR(s.volume, volume, 1e-12 * volume);
    } else {
      EXPECT_TRUE(std::includes(boundary_points.begin(), boundary_points.end(), now.begin(), now.end()));
      EXPECT_NEAR(s.volume, volume, limits.volume_share * volume);
      EXPECT_GT(worst_of(m, CellType::tet), 0.05);  // the worst sliver has its corners on the boundary
    }
  }
}

}  // namespace

// A tet flat to its own precision (four points of one square) between two tets below the square, split along one
// diagonal, and two above, split along the other: the flips take it away, the five tets become four good ones.
TEST(Optimize, AFlatTetBetweenTwoDiagonalsIsFlippedAway) {
  MixedMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, -0.7}, {0.5, 0.5, 0.7}};
  const std::vector<std::array<int, 4>> tets = {{0, 1, 2, 4}, {0, 2, 3, 4}, {0, 1, 3, 5}, {1, 2, 3, 5}, {0, 1, 2, 3}};
  for (const auto& t : tets) {
    Cell c;
    std::copy(t.begin(), t.end(), c.v.begin());
    const Point& a = m.points[c.v[0]];
    if (det3(m.points[c.v[1]] - a, m.points[c.v[2]] - a, m.points[c.v[3]] - a) < 0) std::swap(c.v[1], c.v[2]);
    m.cells.push_back(c);
  }
  const MeshStats before = compute_stats(m);
  EXPECT_EQ(before.zero_volume_cells, 1u);
  flip_tets(m, 0.3);
  const MeshStats after = compute_stats(m);
  EXPECT_TRUE(after.valid()) << after.zero_volume_cells << " zero-volume, " << after.inverted_cells << " inverted";
  EXPECT_TRUE(after.conforming());
  // Four tets, two on each side of the square, now split along one diagonal on both sides.
  ASSERT_EQ(m.cells.size(), 4u);
  for (const Cell& c : m.cells) EXPECT_GT(scaled_jacobian(m, c), 0.3);
}

namespace {

// A pyramid on a boundary quad (the square z = 0, apex below) and a sliver on one of its side faces, a fourth point
// just off that face: the pyramid is split for the collapses, into two positive tetrahedra over the quad's two
// triangles, and put back as it was when nothing used them; a pyramid none of whose corners is a poor cell's stays.
TEST(Optimize, APyramidOnABoundaryQuadIsSplitAndPutBack) {
  MixedMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, -0.6}, {0.5, 0.23, -0.3}};
  Cell pyramid;
  pyramid.type = CellType::pyramid;
  pyramid.v = {0, 3, 2, 1, 4, -1, -1, -1};  // the base clockwise seen from above: the apex below is on its left
  Cell sliver;
  sliver.v = {0, 1, 4, 5, -1, -1, -1, -1};
  const Point& a = m.points[0];
  if (det3(m.points[1] - a, m.points[4] - a, m.points[5] - a) < 0) std::swap(sliver.v[1], sliver.v[2]);
  m.cells = {pyramid, sliver};
  ASSERT_GT(scaled_jacobian(m, m.cells[0]), 0.3);
  ASSERT_GT(scaled_jacobian(m, m.cells[1]), 0.0);
  ASSERT_LT(scaled_jacobian(m, m.cells[1]), 0.1);
  for (const CellFace& f : match_faces(m.cells).boundary) {
    BoundaryFace b;
    b.size = f.size;
    std::copy(f.nodes.begin(), f.nodes.begin() + f.size, b.v.begin());
    m.boundary.push_back(b);
  }
  const MixedMesh before = m;
  EXPECT_TRUE(split_boundary_pyramids(m, 0.02).empty()) << "no cell under 0.02: nothing split";
  const std::vector<PyramidSplit> splits = split_boundary_pyramids(m, 0.1);
  ASSERT_EQ(splits.size(), 1u);
  ASSERT_EQ(m.cells.size(), 3u);
  for (const Cell& c : m.cells) {
    EXPECT_EQ(c.type, CellType::tet);
    EXPECT_GT(scaled_jacobian(m, c), 0.0);
  }
  EXPECT_EQ(std::count_if(m.boundary.begin(), m.boundary.end(), [](const BoundaryFace& f) { return f.size == 4; }), 0);
  // The boundary list is the cells' own boundary, each face as its cell orients it (outward): the quad's two
  // triangles among them, turned as the quad was.
  const FaceMatching faces = match_faces(m.cells);
  EXPECT_TRUE(faces.hanging_quads.empty());
  ASSERT_EQ(faces.boundary.size(), m.boundary.size());
  std::map<std::array<int, 4>, std::array<int, 4>> outward;
  for (const CellFace& f : faces.boundary) outward[f.key] = f.nodes;
  for (const BoundaryFace& b : m.boundary) {
    std::array<int, 4> key{b.v[0], b.v[1], b.v[2], -1};
    std::sort(key.begin(), key.begin() + 3);
    const auto it = outward.find(key);
    ASSERT_NE(it, outward.end()) << "a listed face no cell has alone";
    const auto& n = it->second;
    const int k = static_cast<int>(std::find(n.begin(), n.begin() + 3, b.v[0]) - n.begin());
    EXPECT_TRUE(n[(k + 1) % 3] == b.v[1] && n[(k + 2) % 3] == b.v[2]) << "a boundary face turned inward";
  }
  EXPECT_EQ(merge_split_pyramids(m, splits), 1u);
  ASSERT_EQ(m.cells.size(), before.cells.size());
  for (std::size_t i = 0; i < m.cells.size(); ++i) EXPECT_EQ(m.cells[i].v, before.cells[i].v);
  ASSERT_EQ(m.boundary.size(), before.boundary.size());
  for (std::size_t i = 0; i < m.boundary.size(); ++i) EXPECT_EQ(m.boundary[i].v, before.boundary[i].v);
}

}  // namespace
