#include "hexdom/point_insertion.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <queue>
#include <unordered_map>

#include "hexdom/inside.hpp"
#include "hexdom/nearest.hpp"

namespace hexdom {

namespace {

// Kept points hashed on a uniform grid whose cell is the exclusion radius: the L-infinity ball in any frame fits in
// the 5^3 cells around (its Euclidean radius is at most sqrt(3) times the exclusion).
class Grid {
 public:
  explicit Grid(double cell) : cell_(cell) {}
  void add(const Point& p, int id) { cells_[key(cell_of(p))].push_back(id); }
  // Is any kept point within L-infinity distance `r` of p in the frame with axes `a`?
  bool any_within(const Point& p, const std::array<Vec3, 3>& a, double r, const std::vector<Point>& pts) const {
    const std::array<long, 3> c = cell_of(p);
    const int reach = static_cast<int>(std::ceil(std::sqrt(3.0) * r / cell_));
    for (long i = c[0] - reach; i <= c[0] + reach; ++i)
      for (long j = c[1] - reach; j <= c[1] + reach; ++j)
        for (long k = c[2] - reach; k <= c[2] + reach; ++k) {
          const auto it = cells_.find(key({i, j, k}));
          if (it == cells_.end()) continue;
          for (int id : it->second) {
            const Vec3 d = pts[id] - p;
            if (std::fabs(dot(d, a[0])) < r && std::fabs(dot(d, a[1])) < r && std::fabs(dot(d, a[2])) < r) return true;
          }
        }
    return false;
  }

 private:
  std::array<long, 3> cell_of(const Point& p) const {
    return {static_cast<long>(std::floor(p[0] / cell_)), static_cast<long>(std::floor(p[1] / cell_)),
            static_cast<long>(std::floor(p[2] / cell_))};
  }
  static std::uint64_t key(const std::array<long, 3>& c) {
    const auto u = [](long x) { return static_cast<std::uint64_t>(x + (1 << 20)) & 0x1FFFFF; };
    return (u(c[0]) << 42) | (u(c[1]) << 21) | u(c[2]);
  }
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

}  // namespace

InsertedPoints insert_points(const FrameField& field, const Surface& surface, const InsertionOptions& o) {
  InsertedPoints out;
  const double k = o.exclusion > 0 ? o.exclusion : (o.mode == Insertion::smooth ? 0.61 : 0.70);
  const InsideTest inside(surface);
  const NearestPoints nearest(field.mesh.points);
  double h_min = HUGE_VAL;
  for (double h : field.size) h_min = std::min(h_min, h);

  // All points so far: the boundary nodes of the background mesh first (they are the surface's points), then the
  // kept interior points. Their frame, size and smoothness are those of the nearest background node.
  std::vector<Point> pts;
  std::vector<int> node;  // background node of each point
  Grid grid(k * h_min);
  for (std::size_t v = 0; v < field.mesh.points.size(); ++v)
    if (field.boundary[v]) {
      grid.add(field.mesh.points[v], static_cast<int>(pts.size()));
      pts.push_back(field.mesh.points[v]);
      node.push_back(static_cast<int>(v));
    }

  // The queue: highest smoothness first, ties by point index (deterministic) or, with a seed, by a hash of it — a
  // different but equally deterministic order, for users who try a few; or first in, first out.
  struct Entry {
    double smoothness;
    std::uint64_t tie;
    int id;
  };
  auto later = [](const Entry& a, const Entry& b) {
    return a.smoothness < b.smoothness || (a.smoothness == b.smoothness && (a.tie > b.tie || (a.tie == b.tie && a.id > b.id)));
  };
  std::priority_queue<Entry, std::vector<Entry>, decltype(later)> heap(later);
  std::deque<int> fifo;
  auto tie = [&](int id) {
    if (o.seed == 0) return static_cast<std::uint64_t>(id);
    std::uint64_t z = o.seed + 0x9E3779B97F4A7C15ull * (static_cast<std::uint64_t>(id) + 1);  // splitmix64
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  };
  auto push = [&](int id) {
    if (o.mode == Insertion::smooth) heap.push({field.smoothness[node[id]], tie(id), id});
    else fifo.push_back(id);
  };
  for (int id = 0; id < static_cast<int>(pts.size()); ++id) push(id);

  while (!heap.empty() || !fifo.empty()) {
    int id;
    if (o.mode == Insertion::smooth) id = heap.top().id, heap.pop();
    else id = fifo.front(), fifo.pop_front();
    if (++out.popped % 4096 == 0)
      report(o.progress, static_cast<double>(out.popped) / static_cast<double>(out.popped + heap.size() + fifo.size()));
    const Point p = pts[id];
    const int n = node[id];
    const std::array<Vec3, 3> a = axes(field.frame[n]);
    const double h = field.size[n];
    for (int axis = 0; axis < 3; ++axis)
      for (double sign : {-1.0, 1.0}) {
        const Point c = p + (sign * h) * a[axis];
        if (!inside.inside(c)) {
          ++out.outside;
          continue;
        }
        const int cn = nearest.nearest(c);
        const double ch = field.size[cn];
        if (inside.distance(c) < o.boundary_gap * ch) {
          ++out.near_boundary;
          continue;
        }
        if (grid.any_within(c, axes(field.frame[cn]), k * ch, pts)) {
          ++out.too_close;
          continue;
        }
        const int cid = static_cast<int>(pts.size());
        pts.push_back(c);
        node.push_back(cn);
        grid.add(c, cid);
        out.points.push_back(c);
        out.smoothness.push_back(field.smoothness[cn]);
        push(cid);
      }
  }
  return out;
}

}  // namespace hexdom
