// Needles of a resampled boundary collapsed: a triangle with an edge far shorter than its others (two points of two
// feature curves that run a few thousandths apart) makes every tetrahedron on it a sliver. The edge's ends are
// merged; the surface moves by the edge's length.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>

#include "core/topology.hpp"
#include "resample/open_caps.hpp"

namespace hexdom::resampling {

namespace {

// A triangle's shortest and longest edges, and the shortest's ends.
struct EdgeSpan {
  double shortest = HUGE_VAL, longest = 0;
  Edge at{};
};

EdgeSpan edge_span(const Surface& s, const Triangle& x) {
  EdgeSpan r;
  for (int k = 0; k < 3; ++k) {
    const double l = norm(s.points[x[(k + 1) % 3]] - s.points[x[k]]);
    r.longest = std::max(r.longest, l);
    if (l < r.shortest) r.shortest = l, r.at = edge_of(x[k], x[(k + 1) % 3]);
  }
  return r;
}

class NeedleCollapser {
 public:
  NeedleCollapser(Surface& s, const SliverLimits& limits, double h, double* volume_left)
      : s_(s),
        cos_turn_(std::cos(limits.turn_degrees * pi / 180)),
        needle_share_(limits.needle_length_share),
        tiny_(limits.size_share * h),
        volume_left_(volume_left),
        at_(s.points.size()) {
    for (int t = 0; t < static_cast<int>(s_.triangles.size()); ++t)
      for (int v : s_.triangles[t]) at_[v].push_back(t);
    dead_.assign(s_.triangles.size(), 0);
    BoundingBox box;
    for (const Point& p : s_.points) box.add(p);
    centre_ = 0.5 * (box.min + box.max);
  }

  // b merged into a, when the link condition holds, no triangle at b turns past the limit or flattens, and the volume
  // it moves is left in the budget.
  bool merge(int a, int b) {
    if (a == b || at_[a].empty() || at_[b].empty()) return false;
    std::set<int> around_a, around_b;
    for (int t : at_[a])
      for (int v : s_.triangles[t]) around_a.insert(v);
    std::vector<int> on_edge, moved;
    for (int t : at_[b]) {
      const Triangle& x = s_.triangles[t];
      (std::find(x.begin(), x.end(), a) != x.end() ? on_edge : moved).push_back(t);
      for (int v : x) around_b.insert(v);
    }
    if (on_edge.size() != 2) return false;
    std::size_t common = 0;  // the link condition: a and b share the two corners of the triangles on the edge only
    for (int v : around_a)
      if (v != a && v != b && around_b.count(v)) ++common;
    if (common != 2) return false;
    for (int t : moved) {
      if (!s_.patch.empty() && shared_patch(s_, s_.patch[t])) return false;
      Triangle x = s_.triangles[t];
      std::replace(x.begin(), x.end(), b, a);
      const Vec3 before = unit_normal(s_, s_.triangles[t]), after = unit_normal(s_, x);
      // A needle's normal says little: it may turn as far as it likes short of folding over.
      const double least = thin(s_.triangles[t]) ? 0.0 : cos_turn_;
      if (!(norm(after) > 0) || dot(before, after) < least) return false;
    }
    for (int t : on_edge)
      if (!s_.patch.empty() && shared_patch(s_, s_.patch[t])) return false;
    std::vector<Triangle> before, after;
    for (int t : at_[b]) before.push_back(s_.triangles[t]);
    for (int t : moved) {
      after.push_back(s_.triangles[t]);
      std::replace(after.back().begin(), after.back().end(), b, a);
    }
    const double volume = std::fabs(volume_moved(s_, before, after, centre_));
    if (volume > *volume_left_) return false;
    *volume_left_ -= volume;
    for (int t : on_edge) {
      dead_[t] = 1;
      for (int v : s_.triangles[t]) at_[v].erase(std::remove(at_[v].begin(), at_[v].end(), t), at_[v].end());
    }
    for (int t : moved) {
      std::replace(s_.triangles[t].begin(), s_.triangles[t].end(), b, a);
      at_[a].push_back(t);
    }
    at_[b].clear();
    return true;
  }

  // How many patches meet at v: a corner of three stays where it is.
  std::size_t patches_at(int v) const {
    std::set<int> p;
    for (int t : at_[v]) p.insert(s_.patch.empty() ? 0 : s_.patch[t]);
    return p.size();
  }

  // A needle, or a triangle of a feature under the spacing (a chamfer's corner).
  bool thin(const Triangle& x) const {
    const EdgeSpan e = edge_span(s_, x);
    return e.shortest < needle_share_ * e.longest || e.shortest < tiny_;
  }

  // The dead triangles and the points no triangle uses dropped; the old-to-new point map (-1: dropped).
  std::vector<int> compact() {
    erase_marked(s_.triangles, dead_);
    if (!s_.patch.empty()) erase_marked(s_.patch, dead_);
    std::vector<int> map(s_.points.size(), -1);
    for (const Triangle& x : s_.triangles)
      for (int v : x) map[v] = 0;
    int next = 0;
    for (std::size_t v = 0; v < s_.points.size(); ++v)
      if (map[v] == 0) s_.points[next] = s_.points[v], map[v] = next++;
    s_.points.resize(static_cast<std::size_t>(next));
    for (Triangle& x : s_.triangles)
      for (int& v : x) v = map[v];
    return map;
  }

 private:
  Surface& s_;
  double cos_turn_, needle_share_, tiny_;
  double* volume_left_;
  Point centre_{0, 0, 0};
  std::vector<std::vector<int>> at_;  // triangles at each point
  std::vector<char> dead_;
};

// The needles of s (`limits`), shortest first, ties by the edge's ends: the same order every run.
std::vector<std::pair<double, Edge>> needles_of(const Surface& s, double h, const SliverLimits& limits) {
  std::vector<std::pair<double, Edge>> needles;
  for (const Triangle& x : s.triangles)
    if (const EdgeSpan e = edge_span(s, x);
        e.shortest < limits.needle_length_share * e.longest && e.shortest < limits.size_share * h)
      needles.push_back({e.shortest, e.at});
  std::sort(needles.begin(), needles.end());
  needles.erase(std::unique(needles.begin(), needles.end()), needles.end());
  return needles;
}

}  // namespace

std::size_t collapse_needles(Surface& s, double h, const SliverLimits& limits, double* volume_left,
                             std::vector<int>* point_map) {
  point_map->clear();
  std::size_t merged = 0;
  // A merge can make a needle of a triangle beside it (a chamfer's corner: its second short edge), taken next pass.
  for (int pass = 0; pass < max_passes; ++pass) {
    const std::vector<std::pair<double, Edge>> needles = needles_of(s, h, limits);
    NeedleCollapser c(s, limits, h, volume_left);
    std::size_t now = 0;
    for (const auto& [length, e] : needles) {
      // Both ends on feature curves; the end where more patches meet stays, else the first.
      if (c.patches_at(e[0]) < 2 || c.patches_at(e[1]) < 2) continue;
      const bool keep_second = c.patches_at(e[1]) > c.patches_at(e[0]);
      if (c.merge(keep_second ? e[1] : e[0], keep_second ? e[0] : e[1])) ++now;
    }
    if (now == 0) break;
    merged += now;
    const std::vector<int> map = c.compact();
    if (point_map->empty()) {
      *point_map = map;
    } else {
      for (int& v : *point_map)
        if (v >= 0) v = map[v];
    }
  }
  return merged;
}

}  // namespace hexdom::resampling
