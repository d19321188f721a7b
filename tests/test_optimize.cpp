// The optimization after the recombination (src/optimize.cpp): poor cells raised, and nothing the recombination
// guaranteed lost — the boundary where it was, the same cells, valid, conforming, hexahedra and prisms above the
// floor, quad faces within the fold limit.
#include <gtest/gtest.h>

#include <cstdio>

#include "fixtures.hpp"
#include "hexdom/optimize.hpp"
#include "hexdom/pipeline.hpp"
#include "hexdom/quality.hpp"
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
  // Same cells, same boundary faces; boundary vertices where they were.
  ASSERT_EQ(m.cells.size(), before.cells.size());
  for (std::size_t i = 0; i < m.cells.size(); ++i) EXPECT_EQ(m.cells[i].v, before.cells[i].v);
  for (const BoundaryFace& f : m.boundary)
    for (int k = 0; k < f.size; ++k) EXPECT_EQ(m.points[f.v[k]], before.points[f.v[k]]);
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
  // The boundary is found from the cells: without its list, the same vertices move, the same way.
  MixedMesh unlisted = before;
  unlisted.boundary.clear();
  optimize_vertices(unlisted);
  EXPECT_EQ(unlisted.points, m.points);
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
  EXPECT_EQ(with.stats.cells, without.stats.cells);
  EXPECT_EQ(with.stats.hex_ratio_number, without.stats.hex_ratio_number);
  EXPECT_NEAR(with.stats.hex_ratio_volume, without.stats.hex_ratio_volume,
              OptimizeOptions{}.volume_tolerance * without.stats.hex_ratio_volume);
  EXPECT_LT(poor1, poor0 / 2);
  EXPECT_TRUE(with.stats.valid());
  EXPECT_TRUE(with.stats.conforming());
  EXPECT_NEAR(with.stats.volume, without.stats.volume, 1e-9 * without.stats.volume);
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
