#include "hexdom/point_insertion.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/nearest.hpp"
#include "hexdom/inside.hpp"
#include "insertion/point_grid.hpp"
#include "insertion/queue.hpp"

namespace hexdom {

InsertedPoints insert_points(const FrameField& field, const Surface& surface, const InsertionOptions& o) {
  InsertedPoints out;
  const double k = exclusion_of(o);
  const InsideTest inside(surface);
  const NearestPoints nearest(field.mesh.points);
  // The grid's cells at the median size: at the smallest one, a field graded down to h / 16 near a fine boundary had
  // a candidate at h visit 57^3 cells. The cells only speed the search up; its answer does not depend on them.
  std::vector<double> sizes = field.size;
  const auto median = sizes.begin() + static_cast<std::ptrdiff_t>(sizes.size() / 2);
  std::nth_element(sizes.begin(), median, sizes.end());
  const double h_cell = sizes.empty() ? 1.0 : *median;

  // All points so far: the boundary nodes of the background mesh first (they are the surface's points), then the
  // kept interior points. Their frame, size and smoothness are those of the nearest background node.
  std::vector<Point> pts;
  std::vector<int> node;  // background node of each point
  // A cell as wide as the spacing test reaches (sqrt(3) k h): 27 cells visited per candidate at the median size,
  // not the 125 of cells k h wide, for about as many points.
  PointGrid grid(std::sqrt(3.0) * k * h_cell);
  for (std::size_t v = 0; v < field.mesh.points.size(); ++v)
    if (field.boundary[v]) {
      grid.add(field.mesh.points[v], static_cast<int>(pts.size()));
      pts.push_back(field.mesh.points[v]);
      node.push_back(static_cast<int>(v));
    }

  InsertionQueue queue(o.mode, o.seed);
  auto push = [&](int id) { queue.push(id, field.smoothness[node[id]]); };
  for (int id = 0; id < static_cast<int>(pts.size()); ++id) push(id);

  while (!queue.empty()) {
    const int id = queue.pop();
    if (++out.popped % 4096 == 0)
      report(o.progress, static_cast<double>(out.popped) / static_cast<double>(out.popped + queue.size()));
    const Point p = pts[id];
    const int n = node[id];
    const std::array<Vec3, 3> a = axes(field.frame[n]);
    const double h = field.size[n];
    for (int axis = 0; axis < 3; ++axis)
      for (double sign : {-1.0, 1.0}) {
        // A candidate must pass all three tests; the cheap one that rejects most of them (the spacing) comes first,
        // the surface's inside test and distance (AABB tree queries) only for the few left.
        const Point c = p + (sign * h) * a[axis];
        const int cn = nearest.nearest(c);
        const double ch = field.size[cn];
        // The L-infinity ball of radius k*ch in the candidate's frame lies within sqrt(3) k ch of it.
        const std::array<Vec3, 3> ca = axes(field.frame[cn]);
        const double r = k * ch;
        if (grid.any(c, std::sqrt(3.0) * r, [&](int id) {
              const Vec3 d = pts[id] - c;
              return std::fabs(dot(d, ca[0])) < r && std::fabs(dot(d, ca[1])) < r && std::fabs(dot(d, ca[2])) < r;
            })) {
          ++out.too_close;
          continue;
        }
        if (!inside.inside(c)) {
          ++out.outside;
          continue;
        }
        if (inside.distance(c) < o.boundary_gap * ch) {
          ++out.near_boundary;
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
