// Caps of a resampled boundary flipped open: a triangle with a vertex almost on its opposite edge (a corner near 180
// degrees, or a needle's long edge) makes every tetrahedron on it a sliver, which no move of the volume's points opens.
// Where two feature curves run closer than the points' spacing (lever's step of a few thousandths between two cylinders
// of nearly one radius) the strip between them is made of such caps whatever the insertion does.
#include "resample/open_caps.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>

#include "core/topology.hpp"

namespace hexdom::resampling {

namespace {

struct Cap {
  int triangle;
  int apex;                 // the vertex almost on the opposite edge
  std::array<int, 2> edge;  // the edge opposite it
};

// The triangle's largest corner when its height over the opposite edge (the longest) is under `height_share` of that
// edge and under `max_height`, and the edge.
bool cap_of(const Surface& s, int t, double height_share, double max_height, Cap* cap) {
  const Triangle& x = s.triangles[t];
  int k = 0;
  double longest = -1;
  for (int i = 0; i < 3; ++i)
    if (const double l = norm(s.points[x[(i + 2) % 3]] - s.points[x[(i + 1) % 3]]); l > longest) longest = l, k = i;
  const double twice_area = norm(area_normal(s, x));
  if (!(longest > 0) || twice_area >= height_share * longest * longest || twice_area >= max_height * longest)
    return false;
  *cap = {t, x[k], {x[(k + 1) % 3], x[(k + 2) % 3]}};
  return true;
}

double least_angle(const Surface& s, const Triangle& x) {
  return smallest_angle(s.points[x[0]], s.points[x[1]], s.points[x[2]]);
}

// The cap's edge p-q flipped to apex-x, x the far corner of the other triangle on it (`other`): the two new triangles
// on the other triangle's patch, each within `cos_turn` of its direction and with a smallest corner above the pair's.
bool flip(Surface& s, const Cap& c, int other, const std::map<Edge, std::vector<int>>& at, std::set<Edge>& made,
          double cos_turn, const Point& centre, double* volume_left) {
  const Triangle& o = s.triangles[other];
  int x = -1;
  for (int v : o)
    if (v != c.edge[0] && v != c.edge[1]) x = v;
  if (x < 0 || x == c.apex || at.count(edge_of(c.apex, x)) || made.count(edge_of(c.apex, x))) return false;
  if (!s.patch.empty() && (shared_patch(s, s.patch[c.triangle]) || shared_patch(s, s.patch[other]))) return false;
  // The cap runs apex, p, q; the other triangle q, p, x. The quad p, x, q, apex split along apex-x.
  const int p = c.edge[0], q = c.edge[1];
  const Triangle first{p, x, c.apex}, second{x, q, c.apex};
  const Vec3 facing = unit_normal(s, o);
  if (dot(unit_normal(s, first), facing) < cos_turn || dot(unit_normal(s, second), facing) < cos_turn) return false;
  const double before = std::min(least_angle(s, s.triangles[c.triangle]), least_angle(s, o));
  if (!(std::min(least_angle(s, first), least_angle(s, second)) > before)) return false;
  const double moved = std::fabs(volume_moved(s, {s.triangles[c.triangle], o}, {first, second}, centre));
  if (moved > *volume_left) return false;
  *volume_left -= moved;
  made.insert(edge_of(c.apex, x));
  s.triangles[c.triangle] = first;
  s.triangles[other] = second;
  if (!s.patch.empty()) s.patch[c.triangle] = s.patch[other];
  return true;
}

}  // namespace

double volume_moved(const Surface& s, const std::vector<Triangle>& before, const std::vector<Triangle>& after,
                    const Point& centre) {
  auto volume = [&](const Triangle& x) {
    return dot(s.points[x[0]] - centre, cross(s.points[x[1]] - centre, s.points[x[2]] - centre)) / 6;
  };
  double v = 0;
  for (const Triangle& x : after) v += volume(x);
  for (const Triangle& x : before) v -= volume(x);
  return v;
}

std::size_t open_caps(Surface& s, double h, const SliverLimits& limits, double* volume_left) {
  const double cos_turn = std::cos(limits.turn_degrees * pi / 180);
  BoundingBox box;
  for (const Point& p : s.points) box.add(p);
  const Point centre = 0.5 * (box.min + box.max);
  std::size_t flipped = 0;
  for (int pass = 0; pass < max_passes; ++pass) {
    std::vector<std::pair<double, Cap>> caps;  // flattest first, ties by triangle: the same order every run
    for (int t = 0; t < static_cast<int>(s.triangles.size()); ++t) {
      Cap c{};
      if (cap_of(s, t, limits.cap_height_share, limits.size_share * h, &c))
        caps.push_back({least_angle(s, s.triangles[t]), c});
    }
    if (caps.empty()) break;
    std::sort(caps.begin(), caps.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first < b.first : a.second.triangle < b.second.triangle;
    });
    const std::map<Edge, std::vector<int>> at = triangles_at_edges(s.triangles);
    std::vector<char> touched(s.triangles.size(), 0);
    std::set<Edge> made;  // the flips' new edges this pass, which `at` does not have
    std::size_t now = 0;
    for (const auto& [angle, c] : caps) {
      if (touched[c.triangle]) continue;
      const auto it = at.find(edge_of(c.edge[0], c.edge[1]));
      if (it == at.end() || it->second.size() != 2) continue;
      const int other = it->second[0] == c.triangle ? it->second[1] : it->second[0];
      if (touched[other] || !flip(s, c, other, at, made, cos_turn, centre, volume_left)) continue;
      touched[c.triangle] = touched[other] = 1;
      ++now;
    }
    flipped += now;
    if (now == 0) break;
  }
  return flipped;
}

}  // namespace hexdom::resampling
