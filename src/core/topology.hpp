// Mesh topology, one definition for every stage: edges as sorted vertex pairs, the triangles at each edge,
// connected components (union-find), per-vertex lists in one buffer (CSR). Internal to the library.
#pragma once
#include <algorithm>
#include <array>
#include <map>
#include <numeric>
#include <vector>

#include "hexdom/surface.hpp"

namespace hexdom {

// An undirected edge: its two vertices, the smaller first.
using Edge = std::array<int, 2>;
inline Edge edge_of(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

// The triangles at each edge, in triangle order; an edge of a closed manifold surface has two.
inline std::map<Edge, std::vector<int>> triangles_at_edges(const std::vector<Triangle>& triangles) {
  std::map<Edge, std::vector<int>> at;
  for (int t = 0; t < static_cast<int>(triangles.size()); ++t)
    for (int k = 0; k < 3; ++k) at[edge_of(triangles[t][k], triangles[t][(k + 1) % 3])].push_back(t);
  return at;
}

// The entries not marked dead, in their order (cells or boundary faces removed by a mesh operation).
template <class T>
void erase_marked(std::vector<T>& entries, const std::vector<char>& dead) {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < entries.size(); ++i)
    if (!dead[i]) entries[kept++] = entries[i];
  entries.resize(kept);
}

// Disjoint sets of 0 .. n-1.
class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  int find(int x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  // Joins the sets of a and b under the smaller root: every set is named by its smallest member.
  void unite(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }
  // Joins the set of a into that of b, named as b's was: for callers that visit the sets by their names and want
  // a set to keep the name of the first member that reached it.
  void attach(int a, int b) { parent_[find(a)] = find(b); }

 private:
  std::vector<int> parent_;
};

// Entries grouped by vertex in one buffer (CSR): `each(emit)` calls emit(v, x) for every entry, the same ones in the
// same order each time (it runs twice: to count, then to fill); vertex v's entries end up in flat[off[v]] ..
// flat[off[v + 1] - 1], in the order emitted.
template <class Off, class T, class Each>
void group_by_vertex(std::size_t vertices, const Each& each, std::vector<Off>& off, std::vector<T>& flat) {
  off.assign(vertices + 1, 0);
  each([&](int v, const T&) { ++off[v + 1]; });
  for (std::size_t v = 0; v < vertices; ++v) off[v + 1] += off[v];
  flat.resize(static_cast<std::size_t>(off[vertices]));
  std::vector<Off> fill(off.begin(), off.end() - 1);
  each([&](int v, const T& x) { flat[fill[v]++] = x; });
}

// Per-vertex lists in one buffer: vertex v's entries are flat[off[v]] .. flat[off[v + 1] - 1]. Each run is sorted and
// made unique, then moved down; `off` is rewritten to the packed runs. One buffer, not a vector per vertex: at two
// million vertices those were a gigabyte of temporaries.
template <class T>
void pack_sorted_unique_runs(std::vector<T>& flat, std::vector<int>& off) {
  std::size_t w = 0;
  for (std::size_t v = 0; v + 1 < off.size(); ++v) {
    const auto b = flat.begin() + off[v], e = flat.begin() + off[v + 1];
    std::sort(b, e);
    const auto u = std::unique(b, e);
    off[v] = static_cast<int>(w);
    w = static_cast<std::size_t>(std::move(b, u, flat.begin() + static_cast<std::ptrdiff_t>(w)) - flat.begin());
  }
  off.back() = static_cast<int>(w);
  flat.resize(w);
  flat.shrink_to_fit();
}

}  // namespace hexdom
