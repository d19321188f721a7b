#include "hexdom/features.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include "core/topology.hpp"

namespace hexdom {

FeatureGraph detect_features(const Surface& s, double angle, double corner_angle) {
  FeatureGraph g;
  const std::size_t nv = s.points.size(), nt = s.triangles.size();
  const std::map<Edge, std::vector<int>> edge_tris = triangles_at_edges(s.triangles);
  auto normal = [&](int t) { return area_normal(s, s.triangles[t]); };
  const double cos_limit = std::cos(angle * pi / 180.0);
  UnionFind patches(nt);
  for (const auto& [e, tris] : edge_tris) {
    // A border between two of the input's patches (CAD faces, physical surfaces) is a curve whatever its angle:
    // the boundary mesh keeps it, so that each patch's faces stay one group.
    bool sharp = tris.size() != 2 || (!s.patch.empty() && s.patch[tris[0]] != s.patch[tris[1]]);
    if (!sharp) {
      const Vec3 n1 = normal(tris[0]), n2 = normal(tris[1]);
      const double l = norm(n1) * norm(n2);
      sharp = l > 0 && dot(n1, n2) / l < cos_limit;
    }
    if (sharp)
      g.edges.push_back(e);
    else
      patches.unite(tris[0], tris[1]);
  }
  // Patches numbered in order of their first triangle.
  g.patch.assign(nt, -1);
  std::vector<int> id(nt, -1);
  for (std::size_t t = 0; t < nt; ++t) {
    const int r = patches.find(static_cast<int>(t));
    if (id[r] < 0) id[r] = g.patch_count++;
    g.patch[t] = id[r];
  }

  std::vector<std::vector<int>> around(nv);
  for (const auto& e : g.edges) around[e[0]].push_back(e[1]), around[e[1]].push_back(e[0]);
  g.on_feature.assign(nv, 0);
  g.is_corner.assign(nv, 0);
  for (std::size_t v = 0; v < nv; ++v) {
    if (around[v].empty()) continue;
    g.on_feature[v] = 1;
    bool corner = around[v].size() != 2;
    if (!corner) {
      const Vec3 a = s.points[v] - s.points[around[v][0]], b = s.points[around[v][1]] - s.points[v];
      const double l = norm(a) * norm(b);
      corner = l > 0 && dot(a, b) / l < std::cos(corner_angle * pi / 180.0);
    }
    if (corner) {
      g.is_corner[v] = 1;
      g.corners.push_back(static_cast<int>(v));
    }
  }
  // Chains: walk from each corner along each of its edges to the next corner; then the closed loops left over.
  std::map<std::array<int, 2>, char> used;
  auto walk = [&](int start, int next) {
    std::vector<int> chain{start};
    int prev = start, cur = next;
    while (true) {
      used[{std::min(prev, cur), std::max(prev, cur)}] = 1;
      chain.push_back(cur);
      if (g.is_corner[cur] || cur == start) break;
      const int nxt = around[cur][0] == prev ? around[cur][1] : around[cur][0];
      if (used.count({std::min(cur, nxt), std::max(cur, nxt)})) break;
      prev = cur, cur = nxt;
    }
    g.curves.push_back(chain);
  };
  for (int c : g.corners)
    for (int n : around[c])
      if (!used.count({std::min(c, n), std::max(c, n)})) walk(c, n);
  for (const auto& e : g.edges)
    if (!used.count(e)) walk(e[0], e[1]);
  return g;
}

std::vector<int> patch_groups(const Surface& s, const FeatureGraph& features) {
  std::vector<int> group(static_cast<std::size_t>(features.patch_count));
  for (std::size_t p = 0; p < group.size(); ++p) group[p] = static_cast<int>(p);
  if (!s.patch.empty())
    for (std::size_t t = 0; t < s.triangles.size(); ++t) group[features.patch[t]] = s.patch[t];
  return group;
}

}  // namespace hexdom
