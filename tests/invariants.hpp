// The invariants every recombination output must pass (docs/algorithms.md), written once for all tests.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "hexdom/quality.hpp"
#include "hexdom/recombine.hpp"
#include "hexdom/stats.hpp"
#include "hexdom/tet_mesh.hpp"

namespace lattice {

using namespace hexdom;

// What the recombination promises of each cell beyond a positive volume: hexes positive everywhere inside (their
// Jacobian's Bernstein bound), and no quad face folded past the limit (RecombineOptions::max_warp_degrees).
inline void expect_cells_within_limits(const MixedMesh& m,
                                       double max_warp_degrees = RecombineOptions{}.max_warp_degrees) {
  std::size_t folded = 0, inside_inverted = 0;
  double worst = 0;
  for (const Cell& c : m.cells) {
    if (c.type == CellType::hex && !(hex_jacobian_lower_bound(m.points, c.v.data()) > 0)) ++inside_inverted;
    if (c.type != CellType::hex && c.type != CellType::prism) continue;
    const CellTopology& t = topology(c.type);
    for (int f = 0; f < t.faces; ++f) {
      if (t.face[f].size != 4) continue;
      const double w = quad_fold_degrees(m.points, c.v[t.face[f].v[0]], c.v[t.face[f].v[1]], c.v[t.face[f].v[2]],
                                         c.v[t.face[f].v[3]]);
      worst = std::max(worst, w);
      folded += w > max_warp_degrees + 1e-9;
    }
  }
  EXPECT_EQ(inside_inverted, 0u) << "hexes with a Jacobian not certainly positive inside";
  EXPECT_EQ(folded, 0u) << "quad faces folded past " << max_warp_degrees << " degrees (worst " << worst << ")";
}

// What `hexdom mesh` promises of its result, counted here from the cells' own faces rather than by the statistics
// that `mesh` already refuses a result by: every cell of positive volume, no face of more than two cells, and every
// face of one cell a boundary face (a hanging quad is a face of one cell that no boundary face covers) unless the
// run was not asked to conform (`--conformity none`).
inline void expect_solver_ready(const MixedMesh& m, bool conforming = true) {
  auto key = [](std::array<int, 4> k, int n) {
    std::sort(k.begin(), k.begin() + n);
    return k;
  };
  std::map<std::array<int, 4>, int> cells_of;
  std::size_t not_positive = 0;
  for (const Cell& c : m.cells) {
    not_positive += !(cell_volume(m, c) > 0);
    const CellTopology& t = topology(c.type);
    for (int f = 0; f < t.faces; ++f) {
      std::array<int, 4> k{-1, -1, -1, -1};
      for (int j = 0; j < t.face[f].size; ++j) k[j] = c.v[t.face[f].v[j]];
      ++cells_of[key(k, t.face[f].size)];
    }
  }
  std::map<std::array<int, 4>, int> boundary;
  for (const BoundaryFace& f : m.boundary) ++boundary[key(f.v, f.size)];
  std::size_t shared_by_more = 0, uncovered = 0;
  for (const auto& [k, n] : cells_of) shared_by_more += n > 2, uncovered += n == 1 && !boundary.count(k);
  EXPECT_EQ(not_positive, 0u) << "cells of no positive volume";
  EXPECT_EQ(shared_by_more, 0u) << "faces of more than two cells";
  if (conforming) EXPECT_EQ(uncovered, 0u) << "faces of one cell that are no boundary face (hanging)";
}

// The invariants of every recombination output (docs/algorithms.md): valid, conforming, volumes summing to what
// the boundary encloses, and the boundary made of the input's boundary triangles (a quad being two of them).
inline MeshStats expect_valid_recombination(const MixedMesh& out, const TetMesh& in) {
  const MeshStats s = compute_stats(out);
  EXPECT_TRUE(s.valid()) << s.inverted_cells << " inverted, " << s.zero_volume_cells << " zero-volume";
  EXPECT_TRUE(s.conforming()) << s.hanging_quads << " hanging quads, " << s.non_manifold_faces << " non-manifold";
  EXPECT_NEAR(s.volume, s.boundary_volume, 1e-9 * std::fabs(s.volume));
  std::map<std::array<int, 3>, int> input;
  for (const Triangle& t : in.boundary) {
    std::array<int, 3> k = t;
    std::sort(k.begin(), k.end());
    ++input[k];
  }
  auto has = [&](int a, int b, int c) {
    std::array<int, 3> k{a, b, c};
    std::sort(k.begin(), k.end());
    return input.count(k) > 0;
  };
  std::size_t covered = 0;
  for (const BoundaryFace& f : out.boundary) {
    if (f.size == 3) {
      EXPECT_TRUE(has(f.v[0], f.v[1], f.v[2]));
      covered += 1;
    } else {
      const auto& v = f.v;
      EXPECT_TRUE((has(v[0], v[1], v[2]) && has(v[0], v[2], v[3])) || (has(v[0], v[1], v[3]) && has(v[1], v[2], v[3])));
      covered += 2;
    }
  }
  EXPECT_EQ(covered, in.boundary.size());
  EXPECT_EQ(s.boundary_triangles + s.boundary_quads, out.boundary.size());
  // Every point the closing added (star centres, remeshed cavities' points) is a vertex of a cell: the closings
  // undone when a cell is given back leave none behind.
  std::vector<char> used(out.points.size(), 0);
  for (const Cell& c : out.cells)
    for (int j = 0; j < node_count(c.type); ++j) used[c.v[j]] = 1;
  EXPECT_EQ(
      std::count(used.begin() + static_cast<std::ptrdiff_t>(std::min(in.points.size(), used.size())), used.end(), 0), 0)
      << "added points no cell uses";
  expect_cells_within_limits(out);
  return s;
}

}  // namespace lattice
