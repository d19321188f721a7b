// Maximum-weight independent set on the conflict graph: greedy (the paper), local search, and exact for tests.
#include <algorithm>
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

std::vector<char> greedy_select(const Conflicts& g, const std::vector<double>& weight,
                                const std::vector<char>& forbidden, std::size_t* rejected) {
  const std::size_t n = weight.size();
  std::vector<char> chosen(n, 0);
  ChosenAt at(g);
  Conflicts::Scratch scratch;
  std::vector<int> hits;
  std::size_t left_out = 0;
  for (int i : by_weight(weight)) {
    if (forbidden[i]) continue;
    at.conflicts_of(i, scratch, hits, true);
    if (!hits.empty()) {
      ++left_out;
      continue;
    }
    chosen[i] = 1;
    at.add(i);
  }
  if (rejected) *rejected = left_out;
  return chosen;
}

std::size_t improve_by_swaps(const Conflicts& g, const std::vector<double>& weight, std::vector<char>& chosen,
                             const std::vector<char>& forbidden, int passes, std::vector<int>* tight_out) {
  if (passes <= 0) return 0;
  const int n = static_cast<int>(weight.size());
  ChosenAt at(g);
  for (int v = 0; v < n; ++v)
    if (chosen[v]) at.add(v);
  Conflicts::Scratch scratch;
  std::vector<int> nb;
  // tight[v]: how many chosen candidates v conflicts with.
  std::vector<int> tight = chosen_conflict_counts(g, at);
  auto set = [&](int v, bool on) {
    chosen[v] = on;
    on ? at.add(v) : at.remove(v);
    g.neighbours(v, scratch, nb);
    for (int u : nb) tight[u] += on ? 1 : -1;
  };
  std::size_t gained = 0;
  bool improved = true;
  std::vector<int> free1;
  // A fixed number of passes, not a time: the same input gives the same mesh on any machine.
  for (int pass = 0; pass < passes && improved; ++pass) {
    improved = false;
    for (int v = 0; v < n; ++v)  // a free candidate: take it
      if (!chosen[v] && !forbidden[v] && tight[v] == 0) set(v, true), ++gained, improved = true;
    for (int x = 0; x < n; ++x) {
      if (!chosen[x]) continue;
      // Candidates whose only chosen conflict is x: two of them that do not conflict replace x.
      g.neighbours_where(x, scratch, free1, [&](int y) { return !chosen[y] && !forbidden[y] && tight[y] == 1; });
      bool swapped = false;
      for (std::size_t a = 0; a < free1.size() && !swapped; ++a)
        for (std::size_t b = a + 1; b < free1.size() && !swapped; ++b) {
          const int y = free1[a], z = free1[b];
          if (weight[y] + weight[z] <= weight[x] || g.conflict(y, z)) continue;
          set(x, false);
          set(y, true);
          set(z, true);
          ++gained;
          swapped = improved = true;
        }
    }
  }
  if (tight_out) *tight_out = std::move(tight);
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
