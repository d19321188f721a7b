#include "resample/patch_cuts.hpp"

#include <algorithm>
#include <map>
#include <queue>
#include <set>

namespace hexdom {

namespace {

// Border loops of a patch: connected components of its border edges (edges with one side off the patch).
std::vector<std::vector<int>> border_loops(const std::map<std::array<int, 2>, int>& border_count) {
  std::map<int, std::vector<int>> adj;
  for (const auto& [e, n] : border_count)
    if (n == 1) adj[e[0]].push_back(e[1]), adj[e[1]].push_back(e[0]);
  std::set<int> seen;
  std::vector<std::vector<int>> loops;
  for (const auto& [v, _] : adj) {
    if (seen.count(v)) continue;
    std::vector<int> loop, stack{v};
    seen.insert(v);
    while (!stack.empty()) {
      const int x = stack.back();
      stack.pop_back();
      loop.push_back(x);
      for (int y : adj[x])
        if (seen.insert(y).second) stack.push_back(y);
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

// Dijkstra over the patch's interior edges from `starts` to the first vertex of a loop marked in `targets`, through
// vertices on no border and no earlier seam; ties by vertex index. Returns the vertex chain, start first, or nothing.
std::vector<int> shortest_path(const Surface& s, std::map<int, std::vector<int>>& adj,
                               const std::map<int, int>& loop_of, const std::vector<int>& starts,
                               const std::vector<char>& targets, const std::set<int>& on_seam,
                               const std::vector<char>& on_feature) {
  std::map<int, double> dist;
  std::map<int, int> from;
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (int v : starts)
    if (!on_seam.count(v)) dist[v] = 0, queue.emplace(0.0, v);
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[v]) continue;
    const auto lv = loop_of.find(v);
    if (lv != loop_of.end() && targets[lv->second] && d > 0) {
      std::vector<int> chain{v};
      while (from.count(chain.back())) chain.push_back(from[chain.back()]);
      std::reverse(chain.begin(), chain.end());
      return chain;
    }
    for (int w : adj[v]) {
      if (on_seam.count(w)) continue;
      const auto lw = loop_of.find(w);
      if (lw != loop_of.end() && !targets[lw->second]) continue;
      if (lw == loop_of.end() && on_feature[w]) continue;  // a crease ending inside the patch: not crossed
      const double dw = d + norm(s.points[w] - s.points[v]);
      const auto it = dist.find(w);
      if (it == dist.end() || dw < it->second) {
        dist[w] = dw;
        from[w] = v;
        queue.emplace(dw, w);
      }
    }
  }
  return {};
}

// Renumbers the patches into the pieces the seams cut them into: triangles of one patch joined across edges that are
// neither sharp nor on a seam.
void split_patches(const Surface& s, FeatureGraph& f, const std::vector<std::vector<int>>& seams) {
  std::vector<std::array<int, 2>> cut(f.edges.begin(), f.edges.end());  // sorted, for binary search
  for (const auto& seam : seams)
    for (std::size_t i = 0; i + 1 < seam.size(); ++i)
      cut.push_back({std::min(seam[i], seam[i + 1]), std::max(seam[i], seam[i + 1])});
  std::sort(cut.begin(), cut.end());
  const std::vector<std::array<int, 3>> across = side_neighbours(s);
  const int nt = static_cast<int>(s.triangles.size());
  std::vector<int> piece(nt, -1);
  int pieces = 0;
  for (int t0 = 0; t0 < nt; ++t0) {
    if (piece[t0] >= 0) continue;
    std::vector<int> stack{t0};
    piece[t0] = pieces;
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        const int u = across[t][k];
        if (u < 0 || piece[u] >= 0 || f.patch[u] != f.patch[t]) continue;
        const int a = s.triangles[t][k], b = s.triangles[t][(k + 1) % 3];
        if (std::binary_search(cut.begin(), cut.end(), std::array<int, 2>{std::min(a, b), std::max(a, b)})) continue;
        piece[u] = pieces;
        stack.push_back(u);
      }
    }
    ++pieces;
  }
  f.patch = std::move(piece);
  f.patch_count = pieces;
}

}  // namespace

PatchTopology patch_topology(const Surface& s, const std::vector<int>& tris) {
  PatchTopology topo;
  std::set<int> vertices;
  for (int t : tris)
    for (int k = 0; k < 3; ++k) {
      const int a = s.triangles[t][k], b = s.triangles[t][(k + 1) % 3];
      ++topo.edge_count[{std::min(a, b), std::max(a, b)}];
      vertices.insert(a);
    }
  topo.loops = border_loops(topo.edge_count);
  topo.euler =
      static_cast<long>(vertices.size()) - static_cast<long>(topo.edge_count.size()) + static_cast<long>(tris.size());
  return topo;
}

bool PatchTopology::is_disk() const {
  if (euler != 1 || loops.size() != 1) return false;
  std::map<int, int> border_edges;  // per border vertex
  for (const auto& [e, n] : edge_count)
    if (n == 1) ++border_edges[e[0]], ++border_edges[e[1]];
  return std::all_of(border_edges.begin(), border_edges.end(), [](const auto& b) { return b.second == 2; });
}

std::vector<std::array<int, 3>> side_neighbours(const Surface& s) {
  const int nt = static_cast<int>(s.triangles.size());
  std::vector<std::pair<std::array<int, 2>, int>> sides;  // (edge, 3 * triangle + side), sorted
  sides.reserve(3 * static_cast<std::size_t>(nt));
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = s.triangles[t][k], b = s.triangles[t][(k + 1) % 3];
      sides.push_back({{std::min(a, b), std::max(a, b)}, 3 * t + k});
    }
  std::sort(sides.begin(), sides.end());
  std::vector<std::array<int, 3>> across(nt, {-1, -1, -1});
  for (std::size_t i = 0; i + 1 < sides.size(); ++i) {
    if (sides[i].first != sides[i + 1].first || (i > 0 && sides[i - 1].first == sides[i].first) ||
        (i + 2 < sides.size() && sides[i + 2].first == sides[i].first))
      continue;
    across[sides[i].second / 3][sides[i].second % 3] = sides[i + 1].second / 3;
    across[sides[i + 1].second / 3][sides[i + 1].second % 3] = sides[i].second / 3;
  }
  return across;
}

bool patch_is_planar(const Surface& s, const std::vector<int>& tris) {
  Vec3 mean{0, 0, 0};
  for (int t : tris) {
    const Triangle& x = s.triangles[t];
    mean = mean + area_normal(s, x);
  }
  const Vec3 nbar = unit(mean);
  for (int t : tris) {
    const Triangle& x = s.triangles[t];
    if (dot(unit(area_normal(s, x)), nbar) <= 0.9995) return false;
  }
  return true;
}

namespace {

// One pass: seams for every patch that needs them, applied to `f`. Returns how many.
std::size_t seam_pass(const Surface& s, FeatureGraph& f) {
  std::vector<std::vector<int>> patch_tris(f.patch_count);
  for (std::size_t t = 0; t < s.triangles.size(); ++t) patch_tris[f.patch[t]].push_back(static_cast<int>(t));
  std::vector<std::vector<int>> seams;
  std::set<int> on_seam;
  for (int p = 0; p < f.patch_count; ++p) {
    const auto& tris = patch_tris[p];
    const PatchTopology topo = patch_topology(s, tris);
    const std::map<std::array<int, 2>, int>& edge_count = topo.edge_count;
    const std::vector<std::vector<int>>& loops = topo.loops;
    if (loops.size() < 2 || topo.euler != 2 - static_cast<long>(loops.size()) || patch_is_planar(s, tris)) continue;

    // Which loop each border vertex is on; the patch's interior edges as a graph.
    std::map<int, int> loop_of;
    for (std::size_t l = 0; l < loops.size(); ++l)
      for (int v : loops[l]) loop_of[v] = static_cast<int>(l);
    std::map<int, std::vector<int>> adj;
    for (const auto& [e, n] : edge_count)
      if (n == 2) adj[e[0]].push_back(e[1]), adj[e[1]].push_back(e[0]);
    // A cycle of seams through every loop cuts the patch into two disks: from loop 0 to the nearest other loop,
    // from that one to the nearest loop not reached yet, and so on; then from the last loop back to loop 0, starting
    // from its vertex farthest from the seam that came in.
    std::vector<char> reached(loops.size(), 0);
    reached[0] = 1;
    int current = 0;
    std::vector<int> last_ends;  // ends of the seams on the current loop
    for (std::size_t round = 0; round < loops.size(); ++round) {
      const bool closing = round + 1 == loops.size();
      std::vector<char> targets(loops.size(), 0);
      for (std::size_t l = 0; l < loops.size(); ++l) targets[l] = closing ? l == 0 : !reached[l];
      // Start from the current loop's vertex farthest from the seams already ending on it (all of it at first).
      std::vector<int> starts;
      int far = -1;
      double best = -1;
      for (int v : loops[current]) {
        if (on_seam.count(v)) continue;
        if (last_ends.empty()) {
          starts.push_back(v);
          continue;
        }
        double d = HUGE_VAL;
        for (int e : last_ends) d = std::min(d, norm(s.points[v] - s.points[e]));
        if (d > best || (d == best && v < far)) best = d, far = v;
      }
      if (far >= 0) starts = {far};
      std::vector<int> chain = shortest_path(s, adj, loop_of, starts, targets, on_seam, f.on_feature);
      if (chain.empty() && far >= 0) {  // nothing from the far side: from anywhere on the loop
        starts.clear();
        for (int v : loops[current])
          if (!on_seam.count(v)) starts.push_back(v);
        chain = shortest_path(s, adj, loop_of, starts, targets, on_seam, f.on_feature);
      }
      if (chain.empty()) break;  // the loops are not connected through the patch's interior: it will fail later
      for (int v : chain) on_seam.insert(v);
      current = loop_of[chain.back()];
      reached[current] = 1;
      last_ends = {chain.back()};
      seams.push_back(std::move(chain));
    }
  }
  apply_seams(s, f, seams);
  return seams.size();
}

}  // namespace

void apply_seams(const Surface& s, FeatureGraph& f, const std::vector<std::vector<int>>& seams) {
  if (seams.empty()) return;
  // Split every curve at the seams' ends (a closed loop is turned to start there), then add the seams.
  std::set<int> ends;
  for (const auto& seam : seams) ends.insert(seam.front()), ends.insert(seam.back());
  std::vector<std::vector<int>> curves;
  for (std::vector<int> c : f.curves) {
    const bool closed = c.size() > 2 && c.front() == c.back();
    if (closed) {
      for (std::size_t i = 1; i + 1 < c.size(); ++i)
        if (ends.count(c[i])) {
          std::vector<int> turned(c.begin() + static_cast<long>(i), c.end() - 1);
          turned.insert(turned.end(), c.begin(), c.begin() + static_cast<long>(i) + 1);
          c = std::move(turned);
          break;
        }
    }
    std::vector<int> piece{c.front()};
    for (std::size_t i = 1; i < c.size(); ++i) {
      piece.push_back(c[i]);
      // At the seams' ends, and at a closed loop's old start when it was a corner (an earlier seam's end).
      if (i + 1 < c.size() && (ends.count(c[i]) || f.is_corner[c[i]])) {
        curves.push_back(piece);
        piece = {c[i]};
      }
    }
    curves.push_back(std::move(piece));
  }
  for (const auto& seam : seams) curves.push_back(seam);
  f.curves = std::move(curves);
  for (const auto& seam : seams)
    for (int v : seam) f.on_feature[v] = 1;
  for (int v : ends)
    if (!f.is_corner[v]) f.is_corner[v] = 1, f.corners.push_back(v);
  std::sort(f.corners.begin(), f.corners.end());
  split_patches(s, f, seams);
}

std::size_t add_seams(const Surface& s, FeatureGraph& f) {
  // A cycle of seams can leave a piece that is still not a disk (a loop it could not reach, a crease in the way):
  // the next pass cuts that piece again.
  std::size_t total = 0;
  for (int pass = 0; pass < 4; ++pass) {
    const std::size_t added = seam_pass(s, f);
    if (added == 0) break;
    total += added;
  }
  return total;
}

}  // namespace hexdom
