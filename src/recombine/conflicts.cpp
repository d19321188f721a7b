// The conflict graph: candidates that share a tet, or whose faces could not meet in a conforming mesh.
#include <algorithm>

#include "internal.hpp"

namespace hexdom::recombination {

namespace {

// Bit j set when x's j-th vertex is also one of y's.
unsigned shared_mask(const Candidate& x, const Candidate& y) {
  unsigned m = 0;
  const int nx = node_count(x.type), ny = node_count(y.type);
  for (int j = 0; j < nx; ++j)
    for (int i = 0; i < ny; ++i)
      if (x.v[j] == y.v[i]) m |= 1u << j;
  return m;
}

unsigned face_mask(const LocalFace& f) {
  unsigned m = 0;
  for (int j = 0; j < f.size; ++j) m |= 1u << f.v[j];
  return m;
}

std::array<int, 4> sorted_face(const Candidate& c, const LocalFace& f) {
  std::array<int, 4> a{-1, -1, -1, -1};
  for (int j = 0; j < f.size; ++j) a[j] = c.v[f.v[j]];
  std::sort(a.begin(), a.end());  // -1 padding sorts first on both sides
  return a;
}

// Does every face of x meet y's vertices in nothing, a vertex, an edge, or the whole face (that y has too)?
// mx, my: the shared-vertex masks of x and of y.
bool faces_meet_cleanly(const Candidate& x, unsigned mx, const Candidate& y, unsigned my) {
  const CellTopology& tx = topology(x.type);
  const CellTopology& ty = topology(y.type);
  for (int f = 0; f < tx.faces; ++f) {
    const LocalFace& lf = tx.face[f];
    const unsigned s = mx & face_mask(lf);
    const int k = __builtin_popcount(s);
    if (k <= 1) continue;
    if (k == lf.size) {
      // The whole face: y must have the same face (same vertices, same kind).
      const std::array<int, 4> a = sorted_face(x, lf);
      bool found = false;
      for (int g = 0; g < ty.faces && !found; ++g)
        found = ty.face[g].size == lf.size && (my & face_mask(ty.face[g])) == face_mask(ty.face[g]) &&
                sorted_face(y, ty.face[g]) == a;
      if (!found) return false;
    } else if (lf.size == 4) {
      if (k == 3) return false;  // a quad half-shared
      const unsigned d0 = (1u << lf.v[0]) | (1u << lf.v[2]), d1 = (1u << lf.v[1]) | (1u << lf.v[3]);
      if (s == d0 || s == d1) return false;  // its diagonal, an edge of y
    }
  }
  return true;
}

}  // namespace

bool compatible(const Candidate& a, const Candidate& b) {
  const unsigned ma = shared_mask(a, b), mb = shared_mask(b, a);
  return faces_meet_cleanly(a, ma, b, mb) && faces_meet_cleanly(b, mb, a, ma);
}

ConflictGraph conflict_graph(const std::vector<Candidate>& c, std::size_t tet_count) {
  const int n = static_cast<int>(c.size());
  std::vector<std::pair<int, int>> pairs;
  // Sharing a tet (flat tets on quad faces excepted: neighbours may both touch one).
  std::vector<std::vector<int>> by_tet(tet_count);
  for (int i = 0; i < n; ++i)
    for (int t : c[i].tets) by_tet[t].push_back(i);
  for (const auto& list : by_tet)
    for (std::size_t a = 0; a < list.size(); ++a)
      for (std::size_t b = a + 1; b < list.size(); ++b) pairs.emplace_back(list[a], list[b]);
  // Touching (two or more common vertices) in a way no conforming mesh allows.
  std::size_t vertex_count = 0;
  for (const Candidate& x : c)
    for (int k = 0; k < node_count(x.type); ++k) vertex_count = std::max<std::size_t>(vertex_count, x.v[k] + 1);
  std::vector<std::vector<int>> by_vertex(vertex_count);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < node_count(c[i].type); ++k) by_vertex[c[i].v[k]].push_back(i);
  std::vector<int> seen(n, -1), count(n, 0);
  std::vector<int> touched;
  for (int i = 0; i < n; ++i) {
    touched.clear();
    for (int k = 0; k < node_count(c[i].type); ++k)
      for (int j : by_vertex[c[i].v[k]]) {
        if (j <= i) continue;
        if (seen[j] != i) {
          seen[j] = i;
          count[j] = 0;
          touched.push_back(j);
        }
        ++count[j];
      }
    for (int j : touched)
      if (count[j] >= 2 && !compatible(c[i], c[j])) pairs.emplace_back(i, j);
  }
  for (auto& p : pairs)
    if (p.first > p.second) std::swap(p.first, p.second);
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());

  ConflictGraph g;
  g.off.assign(n + 1, 0);
  for (const auto& [a, b] : pairs) ++g.off[a + 1], ++g.off[b + 1];
  for (int i = 0; i < n; ++i) g.off[i + 1] += g.off[i];
  g.adj.resize(g.off[n]);
  std::vector<std::size_t> fill(g.off.begin(), g.off.end() - 1);
  for (const auto& [a, b] : pairs) g.adj[fill[a]++] = b, g.adj[fill[b]++] = a;
  for (int i = 0; i < n; ++i) std::sort(g.adj.begin() + g.off[i], g.adj.begin() + g.off[i + 1]);
  return g;
}

}  // namespace hexdom::recombination
