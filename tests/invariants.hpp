// The invariants every recombination output must pass (docs/algorithms.md), written once for all tests.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "hexdom/stats.hpp"
#include "hexdom/tet_mesh.hpp"

namespace lattice {

using namespace hexdom;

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
  return s;
}

}  // namespace lattice
