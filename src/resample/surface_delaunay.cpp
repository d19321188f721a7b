// Lawson's flips of a parameter-plane triangulation with the Delaunay test made in space: the triangulation of a
// patch laid out in a distorting plane (a cone's or a blend's own (u, v)) is then the surface's, not the plane's.
#include "resample/surface_delaunay.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <set>

namespace hexdom::resampling {

namespace {

using EdgeKey = std::pair<int, int>;
EdgeKey key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

// The corner at c of the triangle a b c, in space.
double corner(const Point& c, const Point& a, const Point& b) {
  const Vec3 u = a - c, w = b - c;
  return std::atan2(norm(cross(u, w)), dot(u, w));
}

}  // namespace

std::size_t flip_to_surface_delaunay(std::vector<std::array<int, 3>>& faces, const std::function<P2(int)>& uv,
                                     const std::function<Point(int)>& xyz,
                                     const std::vector<std::array<int, 2>>& fixed) {
  std::set<EdgeKey> kept;
  for (const auto& g : fixed) kept.insert(key(g[0], g[1]));
  std::map<EdgeKey, std::vector<int>> faces_at;  // the (one or two) faces on each edge
  for (int f = 0; f < static_cast<int>(faces.size()); ++f)
    for (int k = 0; k < 3; ++k) faces_at[key(faces[f][k], faces[f][(k + 1) % 3])].push_back(f);
  std::deque<EdgeKey> todo;
  for (const auto& [e, fs] : faces_at)
    if (fs.size() == 2 && !kept.count(e)) todo.push_back(e);
  std::map<EdgeKey, int> flips_of;
  constexpr int max_flips_per_edge = 3;
  std::size_t flips = 0;
  // The vertex of face f that is not on edge e.
  auto opposite = [&](int f, const EdgeKey& e) {
    for (int v : faces[f])
      if (v != e.first && v != e.second) return v;
    return -1;
  };
  while (!todo.empty()) {
    const EdgeKey e = todo.front();
    todo.pop_front();
    const auto it = faces_at.find(e);
    if (it == faces_at.end() || it->second.size() != 2 || flips_of[e] >= max_flips_per_edge) continue;
    const int f = it->second[0], g = it->second[1];
    const int c = opposite(f, e), d = opposite(g, e);
    if (c < 0 || d < 0 || c == d || faces_at.count(key(c, d))) continue;
    const Point A = xyz(e.first), B = xyz(e.second), C = xyz(c), D = xyz(d);
    if (!(corner(C, A, B) + corner(D, A, B) > pi + 1e-9)) continue;
    // The new pair (c, d, a) and (d, c, b) or their mirror, whichever is counter-clockwise in the plane; both must be.
    int a = e.first, b = e.second;
    if (CGAL::orientation(uv(c), uv(d), uv(a)) != CGAL::LEFT_TURN) std::swap(a, b);
    if (CGAL::orientation(uv(c), uv(d), uv(a)) != CGAL::LEFT_TURN ||
        CGAL::orientation(uv(d), uv(c), uv(b)) != CGAL::LEFT_TURN)
      continue;
    for (int k = 0; k < 3; ++k) {
      for (int h : {f, g}) {
        const EdgeKey side = key(faces[h][k], faces[h][(k + 1) % 3]);
        auto& at = faces_at[side];
        at.erase(std::remove(at.begin(), at.end(), h), at.end());
      }
    }
    faces[f] = {c, d, a};
    faces[g] = {d, c, b};
    for (int h : {f, g})
      for (int k = 0; k < 3; ++k) faces_at[key(faces[h][k], faces[h][(k + 1) % 3])].push_back(h);
    faces_at.erase(e);
    ++flips_of[key(c, d)];
    ++flips;
    for (const EdgeKey& side : {key(a, c), key(c, b), key(b, d), key(d, a)})
      if (!kept.count(side)) todo.push_back(side);
  }
  return flips;
}

}  // namespace hexdom::resampling
