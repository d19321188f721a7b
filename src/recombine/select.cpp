// Maximum-weight independent set on the conflict graph: greedy (the paper), local search, and exact for tests.
#include <algorithm>
#include <chrono>
#include <numeric>

#include "internal.hpp"

namespace hexdom::recombination {

namespace {

std::vector<int> by_weight(const std::vector<double>& w) {
  std::vector<int> order(w.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return w[a] > w[b]; });
  return order;
}

}  // namespace

std::vector<char> greedy_select(const ConflictGraph& g, const std::vector<double>& weight,
                                const std::vector<char>& forbidden) {
  const std::size_t n = weight.size();
  std::vector<char> chosen(n, 0), blocked(n, 0);
  for (int i : by_weight(weight)) {
    if (blocked[i] || forbidden[i]) continue;
    chosen[i] = 1;
    for (std::size_t k = g.off[i]; k < g.off[i + 1]; ++k) blocked[g.adj[k]] = 1;
  }
  return chosen;
}

std::size_t improve_by_swaps(const ConflictGraph& g, const std::vector<double>& weight, std::vector<char>& chosen,
                             const std::vector<char>& forbidden, double seconds) {
  if (seconds <= 0) return 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  const int n = static_cast<int>(weight.size());
  // tight[v]: how many chosen neighbours v has.
  std::vector<int> tight(n, 0);
  for (int v = 0; v < n; ++v)
    if (chosen[v])
      for (std::size_t k = g.off[v]; k < g.off[v + 1]; ++k) ++tight[g.adj[k]];
  auto adjacent = [&](int a, int b) { return std::binary_search(g.adj.begin() + g.off[a], g.adj.begin() + g.off[a + 1], b); };
  auto set = [&](int v, bool on) {
    chosen[v] = on;
    for (std::size_t k = g.off[v]; k < g.off[v + 1]; ++k) tight[g.adj[k]] += on ? 1 : -1;
  };
  std::size_t gained = 0;
  bool improved = true;
  std::vector<int> free1;
  while (improved && std::chrono::steady_clock::now() < deadline) {
    improved = false;
    for (int v = 0; v < n; ++v)  // a free vertex: take it
      if (!chosen[v] && !forbidden[v] && tight[v] == 0) set(v, true), ++gained, improved = true;
    for (int x = 0; x < n; ++x) {
      if (!chosen[x]) continue;
      // Non-chosen neighbours whose only chosen neighbour is x: two of them that do not conflict replace x.
      free1.clear();
      for (std::size_t k = g.off[x]; k < g.off[x + 1]; ++k) {
        const int y = g.adj[k];
        if (!chosen[y] && !forbidden[y] && tight[y] == 1) free1.push_back(y);
      }
      bool swapped = false;
      for (std::size_t a = 0; a < free1.size() && !swapped; ++a)
        for (std::size_t b = a + 1; b < free1.size() && !swapped; ++b) {
          const int y = free1[a], z = free1[b];
          if (weight[y] + weight[z] <= weight[x] || adjacent(y, z)) continue;
          set(x, false);
          set(y, true);
          set(z, true);
          ++gained;
          swapped = improved = true;
        }
      if ((x & 1023) == 0 && std::chrono::steady_clock::now() >= deadline) break;
    }
  }
  return gained;
}

std::vector<char> exact_select(const ConflictGraph& g, const std::vector<double>& weight) {
  const int n = static_cast<int>(weight.size());
  std::vector<char> best(n, 0);
  // Connected components are independent problems: solve each alone.
  std::vector<int> component(n, -1);
  std::vector<int> members;
  for (int root = 0; root < n; ++root) {
    if (component[root] >= 0) continue;
    members.assign(1, root);
    component[root] = root;
    for (std::size_t i = 0; i < members.size(); ++i)
      for (std::size_t k = g.off[members[i]]; k < g.off[members[i] + 1]; ++k)
        if (component[g.adj[k]] < 0) component[g.adj[k]] = root, members.push_back(g.adj[k]);
    std::stable_sort(members.begin(), members.end(), [&](int a, int b) { return weight[a] > weight[b]; });
    const int m = static_cast<int>(members.size());
    std::vector<int> blocked(n, 0);
    std::vector<char> current(n, 0), best_here(n, 0);
    double best_w = -1;
    // Depth-first: take the next vertex (if free) or leave it. Bound: the weight of the free vertices still to
    // decide, which blocking makes tight quickly.
    auto search = [&](auto&& self, int depth, double w) -> void {
      double bound = w;
      for (int d = depth; d < m; ++d)
        if (!blocked[members[d]]) bound += weight[members[d]];
      if (bound <= best_w + 1e-12) return;
      if (depth == m) {
        best_w = w;
        for (int v : members) best_here[v] = current[v];
        return;
      }
      const int v = members[depth];
      if (!blocked[v]) {
        current[v] = 1;
        for (std::size_t k = g.off[v]; k < g.off[v + 1]; ++k) ++blocked[g.adj[k]];
        self(self, depth + 1, w + weight[v]);
        for (std::size_t k = g.off[v]; k < g.off[v + 1]; ++k) --blocked[g.adj[k]];
        current[v] = 0;
      }
      self(self, depth + 1, w);
    };
    search(search, 0, 0.0);
    for (int v : members) best[v] = best_here[v];
  }
  return best;
}

}  // namespace hexdom::recombination
