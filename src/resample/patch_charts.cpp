// Charts for curved patches that are not disks: geodesic Voronoi regions of farthest-point seeds over the patch's
// triangles. A closed patch (no border loop: an organic shape without sharp edges), a handle (a knot's tube) or a
// patch riddled with small creases has no map to the plane; cut into charts a few h across, each piece is a disk that
// the resampling maps and fills like any patch, the charts' borders sampled as curves.
#include <algorithm>
#include <cmath>
#include <queue>

#include "core/topology.hpp"
#include "resample/patch_cuts.hpp"

namespace hexdom {

namespace {

// Per triangle side, the triangle across it on the same patch (-1 for none), from the surface's side neighbours. A
// sharp edge with the same patch on both sides is a crease ending inside the patch: crossed, as the patch's own map
// does.
struct PatchAdjacency {
  std::vector<std::array<int, 3>> across;
  PatchAdjacency(const std::vector<std::array<int, 3>>& neighbours, const FeatureGraph& f) : across(neighbours) {
    for (std::size_t t = 0; t < across.size(); ++t)
      for (int& u : across[t])
        if (u >= 0 && f.patch[u] != f.patch[t]) u = -1;
  }
};

Point centre(const Surface& s, int t) {
  const Triangle& x = s.triangles[t];
  return (1.0 / 3.0) * (s.points[x[0]] + s.points[x[1]] + s.points[x[2]]);
}

// Farthest-point seeds and their geodesic Voronoi regions over one patch's triangles (local numbering). Each new
// seed is the triangle farthest from those already placed; its Dijkstra only runs where it comes nearer than the
// seeds before it — about its own region, which shrinks as seeds are added — not over the whole patch.
std::vector<int> voronoi_charts(const Surface& s, const std::vector<int>& tris, const PatchAdjacency& adj, int k) {
  const int n = static_cast<int>(tris.size());
  std::vector<Point> c(n);
  for (int i = 0; i < n; ++i) c[i] = centre(s, tris[i]);
  // Local neighbours (tris is sorted).
  auto local_of = [&](int t) { return static_cast<int>(std::lower_bound(tris.begin(), tris.end(), t) - tris.begin()); };
  std::vector<std::array<int, 3>> nb(n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 3; ++j) nb[i][j] = adj.across[tris[i]][j] < 0 ? -1 : local_of(adj.across[tris[i]][j]);
  std::vector<double> dist(n, HUGE_VAL);
  std::vector<int> label(n, -1);
  using Item = std::pair<double, int>;
  auto grow = [&](int seed, int id, std::vector<double>& d) {
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    d[seed] = 0;
    if (id >= 0) label[seed] = id;
    queue.emplace(0.0, seed);
    while (!queue.empty()) {
      const auto [dv, v] = queue.top();
      queue.pop();
      if (dv > d[v]) continue;
      for (int w : nb[v]) {
        if (w < 0) continue;
        const double dw = dv + norm(c[w] - c[v]);
        if (dw < d[w]) {
          d[w] = dw;
          if (id >= 0) label[w] = id;
          queue.emplace(dw, w);
        }
      }
    }
  };
  auto farthest = [&](const std::vector<double>& d) {
    int best = 0;
    for (int i = 1; i < n; ++i)
      if (d[i] > d[best]) best = i;
    return best;
  };
  {
    std::vector<double> d0(n, HUGE_VAL);
    grow(0, -1, d0);
    grow(farthest(d0), 0, dist);
  }
  for (int id = 1; id < k; ++id) {
    const int seed = farthest(dist);
    if (dist[seed] == 0) break;
    grow(seed, id, dist);
  }
  // Borders smoothed: a triangle with two sides on one other chart joins it (no teeth, no chart touching itself
  // at a vertex through a one-triangle notch).
  for (int sweep = 0; sweep < 3; ++sweep) {
    bool changed = false;
    for (int i = 0; i < n; ++i) {
      for (int a = 0; a < 3; ++a) {
        const int la = nb[i][a] < 0 ? -1 : label[nb[i][a]];
        if (la < 0 || la == label[i]) continue;
        int same = 0;
        for (int b = 0; b < 3; ++b) same += nb[i][b] >= 0 && label[nb[i][b]] == la;
        if (same >= 2) {
          label[i] = la;
          changed = true;
          break;
        }
      }
    }
    if (!changed) break;
  }
  return label;
}

// Chains the seam edges between nodes: vertices on fewer or more than two seam edges, or on a curve already. Loops
// with no node start at their smallest vertex.
std::vector<std::vector<int>> chain_seams(std::vector<Edge> seam_edges, const FeatureGraph& f) {
  std::sort(seam_edges.begin(), seam_edges.end());
  seam_edges.erase(std::unique(seam_edges.begin(), seam_edges.end()), seam_edges.end());
  std::vector<std::pair<int, int>> out;  // (vertex, neighbour) both ways, sorted
  for (const Edge& e : seam_edges) out.push_back({e[0], e[1]}), out.push_back({e[1], e[0]});
  std::sort(out.begin(), out.end());
  auto range = [&](int v) {
    return std::make_pair(std::lower_bound(out.begin(), out.end(), std::make_pair(v, -1)),
                          std::lower_bound(out.begin(), out.end(), std::make_pair(v + 1, -1)));
  };
  auto is_node = [&](int v) {
    const auto [b, e] = range(v);
    return e - b != 2 || f.on_feature[v] || f.is_corner[v];
  };
  std::vector<char> used(seam_edges.size(), 0);
  auto use = [&](int a, int b) {
    const auto it = std::lower_bound(seam_edges.begin(), seam_edges.end(), edge_of(a, b));
    const bool fresh = !used[it - seam_edges.begin()];
    used[it - seam_edges.begin()] = 1;
    return fresh;
  };
  std::vector<std::vector<int>> chains;
  auto walk = [&](int from, int next) {
    std::vector<int> chain{from, next};
    while (!is_node(chain.back()) && chain.back() != from) {
      const auto [b, e] = range(chain.back());
      const int w = b->second == chain[chain.size() - 2] ? (b + 1)->second : b->second;
      use(chain.back(), w);
      chain.push_back(w);
    }
    chains.push_back(std::move(chain));
  };
  std::vector<int> vertices;
  for (const auto& [v, _] : out) vertices.push_back(v);
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  for (int v : vertices) {
    if (!is_node(v)) continue;
    const auto [b, e] = range(v);
    for (auto it = b; it != e; ++it)
      if (use(v, it->second)) walk(v, it->second);
  }
  for (int v : vertices) {  // loops through no node
    const auto [b, e] = range(v);
    if (use(v, b->second)) walk(v, b->second);
  }
  return chains;
}

}  // namespace

std::size_t add_charts(const Surface& s, FeatureGraph& f, double h, const std::vector<char>& split, double chart_size) {
  std::size_t total = 0;
  const double chart_area = (chart_size * h) * (chart_size * h);
  const std::vector<std::array<int, 3>> neighbours = side_neighbours(s);  // the triangles do not change, the patches do
  for (int pass = 0; pass < 6; ++pass) {
    // A chart left with holes (a small crease's loop inside it) is genus 0 with several loops: the seams of
    // add_seams() join its loops, where more Voronoi cuts would rarely pass through the hole. (Not before the first
    // pass: `split` is numbered as the patches are now.)
    if (pass > 0) total += add_seams(s, f);
    const PatchAdjacency adj(neighbours, f);
    std::vector<std::vector<int>> patch_tris(f.patch_count);
    for (std::size_t t = 0; t < s.triangles.size(); ++t) patch_tris[f.patch[t]].push_back(static_cast<int>(t));
    std::vector<Edge> seam_edges;
    for (int p = 0; p < f.patch_count; ++p) {
      const auto& tris = patch_tris[p];
      const bool asked = pass == 0 && p < static_cast<int>(split.size()) && split[p];
      if (tris.size() < 2 || (!asked && (patch_is_planar(s, tris) || patch_topology(s, tris).is_disk()))) continue;
      double area = 0;
      for (int t : tris) area += triangle_area(s, t);
      const int k = std::max(2, static_cast<int>(std::lround(area / chart_area)));
      const std::vector<int> label = voronoi_charts(s, tris, adj, std::min<int>(k, static_cast<int>(tris.size())));
      for (std::size_t i = 0; i < tris.size(); ++i)
        for (int j = 0; j < 3; ++j) {
          const int u = adj.across[tris[i]][j];
          if (u < 0 || u < tris[i]) continue;
          const auto lu = std::lower_bound(tris.begin(), tris.end(), u) - tris.begin();
          if (label[lu] != label[i])
            seam_edges.push_back(edge_of(s.triangles[tris[i]][j], s.triangles[tris[i]][(j + 1) % 3]));
        }
    }
    if (seam_edges.empty()) break;
    const std::vector<std::vector<int>> seams = chain_seams(std::move(seam_edges), f);
    apply_seams(s, f, seams);
    total += seams.size();
  }
  return total;
}

}  // namespace hexdom
