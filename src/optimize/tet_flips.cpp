#include "hexdom/optimize.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>

#include "core/topology.hpp"
#include "hexdom/quality.hpp"
#include "hexdom/tet_mesh.hpp"

namespace hexdom {

namespace {

// Rings longer than this are left: the best triangulation of a ring of n is searched over Catalan(n - 2) of them
// (cubic in n by dynamic programming), and longer rings are rare around a poor tet.
constexpr int max_ring = 7;

// Tetrahedra only, changed in place: the other cells are walls the flips never cross. Cells are never erased during
// the flips (a dead one is marked), so cell indices stay valid in the work list; the mesh is compacted once at the
// end.
class TetFlipper {
 public:
  TetFlipper(MixedMesh& mesh, double below)
      : m_(mesh), below_(below), at_(mesh.points.size()), dead_(mesh.cells.size()) {
    for (int i = 0; i < static_cast<int>(m_.cells.size()); ++i)
      for (int k = 0; k < node_count(m_.cells[i].type); ++k) at_[m_.cells[i].v[k]].push_back(i);
  }

  std::size_t run() {
    std::deque<int> work;
    for (int i = 0; i < static_cast<int>(m_.cells.size()); ++i)
      if (is_poor_tet(i)) work.push_back(i);
    std::size_t flips = 0;
    // Each flip raises the worst of the tets it replaces, so a chain of them ends; the bound only guards a budget.
    const std::size_t budget = 20 * work.size() + 100;
    while (!work.empty() && flips < budget) {
      const int i = work.front();
      work.pop_front();
      if (dead_[i] || !is_poor_tet(i)) continue;
      const std::vector<int> made = improve(i);
      if (made.empty()) continue;
      ++flips;
      for (int c : made)
        if (is_poor_tet(c)) work.push_back(c);
    }
    compact();
    return flips;
  }

 private:
  struct Change {
    double worst = -HUGE_VAL;  // the worst new tet
    std::vector<int> removed;
    std::vector<Tet> added;
  };

  double quality(const Tet& t) const { return scaled_jacobian(m_.points, CellType::tet, t.data()); }
  double quality(int cell) const { return scaled_jacobian(m_, m_.cells[cell]); }
  bool is_poor_tet(int c) const { return !dead_[c] && m_.cells[c].type == CellType::tet && quality(c) < below_; }

  Tet tet_of(int c) const { return {m_.cells[c].v[0], m_.cells[c].v[1], m_.cells[c].v[2], m_.cells[c].v[3]}; }

  // The cells that have every vertex of `vs`.
  template <std::size_t N>
  std::vector<int> cells_with(const std::array<int, N>& vs) const {
    std::vector<int> out;
    for (int c : at_[vs[0]]) {
      const auto first = m_.cells[c].v.begin(), last = first + node_count(m_.cells[c].type);
      bool all = true;
      for (std::size_t k = 1; k < N && all; ++k) all = std::find(first, last, vs[k]) != last;
      if (all) out.push_back(c);
    }
    return out;
  }

  // The tet's vertices reordered to start with a, b (an even permutation of its positive order, so still positive).
  static Tet starting_with(const Tet& t, int a, int b) {
    // The even permutations of (0 1 2 3) that put each pair first.
    Tet r = t;
    const int ia = static_cast<int>(std::find(t.begin(), t.end(), a) - t.begin());
    // Rotate the three others around a's position until a is first (even: a 3-cycle or two swaps).
    static constexpr int to_front[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 3, 0, 1}, {3, 2, 1, 0}};
    for (int k = 0; k < 4; ++k) r[k] = t[to_front[ia][k]];
    const Tet s = r;
    const int ib = static_cast<int>(std::find(s.begin(), s.end(), b) - s.begin());
    static constexpr int to_second[4][4] = {{0, 1, 2, 3}, {0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}};
    for (int k = 0; k < 4; ++k) r[k] = s[to_second[ib][k]];
    return r;
  }

  // Edge removal: the n tets around the inside edge ab replaced by 2(n - 2), the ring's polygon triangulated to
  // maximise the worst of them (Klincsek's dynamic programme, as in Shewchuk's edge removal).
  Change remove_edge(int a, int b) const {
    Change change;
    const std::vector<int> ring_cells = cells_with(std::array<int, 2>{a, b});
    const int n = static_cast<int>(ring_cells.size());
    if (n < 3 || n > max_ring) return change;
    // Written (a, b, c, d) positive, each tet steps the ring from d to c: one direction for all of them.
    std::array<int, max_ring> from{}, to{};
    for (int k = 0; k < n; ++k) {
      const int c = ring_cells[k];
      if (m_.cells[c].type != CellType::tet || m_.cells[c].region != m_.cells[ring_cells[0]].region) return change;
      const Tet t = starting_with(tet_of(c), a, b);
      from[k] = t[3], to[k] = t[2];
    }
    // Follow the ring; an open one (ab on the boundary or at another cell) or a pinched one is left.
    std::array<int, max_ring> ring{};
    ring[0] = from[0];
    for (int k = 1; k < n; ++k) {
      const int at = static_cast<int>(std::find(from.begin(), from.begin() + n, ring[k - 1]) - from.begin());
      if (at == n) return change;
      ring[k] = to[at];
    }
    {
      const int at = static_cast<int>(std::find(from.begin(), from.begin() + n, ring[n - 1]) - from.begin());
      if (at == n || to[at] != ring[0]) return change;
      for (int k = 0; k < n; ++k)
        for (int j = k + 1; j < n; ++j)
          if (ring[k] == ring[j]) return change;
    }
    // tri(i, k, j), i < k < j along the ring: the tets (ring i, k, j, a) and (ring j, k, i, b) — positive when the
    // triangle separates a from b the way the ring's tets do.
    auto tets_of = [&](int i, int k, int j) {
      return std::array<Tet, 2>{Tet{ring[i], ring[k], ring[j], a}, Tet{ring[j], ring[k], ring[i], b}};
    };
    double best[max_ring][max_ring] = {};
    int split[max_ring][max_ring] = {};
    for (int i = 0; i + 1 < n; ++i) best[i][i + 1] = HUGE_VAL;
    for (int len = 2; len < n; ++len)
      for (int i = 0; i + len < n; ++i) {
        const int j = i + len;
        best[i][j] = -HUGE_VAL, split[i][j] = -1;
        for (int k = i + 1; k < j; ++k) {
          const auto pair = tets_of(i, k, j);
          const double q = std::min({best[i][k], best[k][j], quality(pair[0]), quality(pair[1])});
          if (q > best[i][j]) best[i][j] = q, split[i][j] = k;
        }
      }
    change.worst = best[0][n - 1];
    change.removed = ring_cells;
    std::vector<std::array<int, 2>> stack{{0, n - 1}};
    while (!stack.empty()) {
      const auto [i, j] = stack.back();
      stack.pop_back();
      if (j - i < 2) continue;
      const int k = split[i][j];
      for (const Tet& t : tets_of(i, k, j)) change.added.push_back(t);
      stack.push_back({i, k}), stack.push_back({k, j});
    }
    return change;
  }

  // The 2-3 flip: the two tets on the face opposite d in `cell` replaced by three around the edge joining their far
  // vertices.
  Change remove_face(int cell, int d_local) const {
    Change change;
    const Tet t = tet_of(cell);
    const int d = t[d_local];
    // (a, b, c, d) positive: d is first moved to the end by an even permutation.
    static constexpr int face_of[4][3] = {{1, 3, 2}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}};
    const int a = t[face_of[d_local][0]], b = t[face_of[d_local][1]], c = t[face_of[d_local][2]];
    const std::vector<int> sides = cells_with(std::array<int, 3>{a, b, c});
    if (sides.size() != 2) return change;
    const int other = sides[0] == cell ? sides[1] : sides[0];
    if (m_.cells[other].type != CellType::tet || m_.cells[other].region != m_.cells[cell].region) return change;
    const Tet u = tet_of(other);
    const int e = u[0] + u[1] + u[2] + u[3] - a - b - c;
    change.added = {Tet{a, b, e, d}, Tet{b, c, e, d}, Tet{c, a, e, d}};
    change.worst = HUGE_VAL;
    for (const Tet& x : change.added) change.worst = std::min(change.worst, quality(x));
    change.removed = {cell, other};
    return change;
  }

  // The best flip of the poor tet `cell` that raises the worst of the tets it replaces; the new cells, or none.
  std::vector<int> improve(int cell) {
    Change best;
    const Tet t = tet_of(cell);
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        Change c = remove_edge(t[i], t[j]);
        if (c.worst > best.worst) best = std::move(c);
      }
    for (int d = 0; d < 4; ++d) {
      Change c = remove_face(cell, d);
      if (c.worst > best.worst) best = std::move(c);
    }
    if (best.removed.empty()) return {};
    double before = HUGE_VAL;
    for (int c : best.removed) before = std::min(before, quality(c));
    // A real gain, not a rounding one: what makes the chains of flips end.
    if (!(best.worst > before + 1e-6)) return {};
    const int region = m_.cells[cell].region;
    for (int c : best.removed) {
      dead_[c] = 1;
      for (int k = 0; k < 4; ++k) {
        auto& list = at_[m_.cells[c].v[k]];
        list.erase(std::find(list.begin(), list.end(), c));
      }
    }
    std::vector<int> made;
    for (const Tet& x : best.added) {
      Cell c;
      c.type = CellType::tet;
      c.region = region;
      std::copy(x.begin(), x.end(), c.v.begin());
      const int id = static_cast<int>(m_.cells.size());
      m_.cells.push_back(c);
      dead_.push_back(0);
      for (int v : x) at_[v].push_back(id);
      made.push_back(id);
    }
    return made;
  }

  void compact() { erase_marked(m_.cells, dead_); }

  MixedMesh& m_;
  double below_;
  std::vector<std::vector<int>> at_;  // the cells at each vertex
  std::vector<char> dead_;
};

}  // namespace

std::size_t flip_tets(MixedMesh& mesh, double below) { return TetFlipper(mesh, below).run(); }

}  // namespace hexdom
