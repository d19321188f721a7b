#include "core/nearest.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>

#include <boost/iterator/counting_iterator.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace hexdom {

namespace {
using Kernel = CGAL::Simple_cartesian<double>;
using KPoint = Kernel::Point_3;
using PointMap = CGAL::Pointer_property_map<KPoint>::type;
using Traits = CGAL::Search_traits_adapter<std::size_t, PointMap, CGAL::Search_traits_3<Kernel>>;
using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;
using Tree = Search::Tree;
}  // namespace

struct NearestPoints::Impl {
  std::vector<KPoint> points;
  std::unique_ptr<Tree> tree;
};

NearestPoints::NearestPoints(const std::vector<Point>& pts) : impl_(std::make_unique<Impl>()) {
  impl_->points.reserve(pts.size());
  for (const Point& p : pts) impl_->points.emplace_back(p[0], p[1], p[2]);
  PointMap map = CGAL::make_property_map(impl_->points);
  impl_->tree = std::make_unique<Tree>(boost::counting_iterator<std::size_t>(0),
                                       boost::counting_iterator<std::size_t>(impl_->points.size()), Tree::Splitter(),
                                       Traits(map));
  impl_->tree->build();
}

NearestPoints::~NearestPoints() = default;

int NearestPoints::nearest(const Point& p) const {
  PointMap map = CGAL::make_property_map(impl_->points);
  // Two neighbours, so that an exact tie is broken by index, not by the tree's layout.
  Search search(*impl_->tree, KPoint(p[0], p[1], p[2]), 2, 0, true, Search::Distance(map));
  std::size_t best = 0;
  double best_d = HUGE_VAL;
  for (const auto& [index, d] : search)
    if (d < best_d || (d == best_d && index < best)) best = index, best_d = d;
  return static_cast<int>(best);
}

std::vector<int> NearestPoints::within(const Point& p, double radius) const {
  PointMap map = CGAL::make_property_map(impl_->points);
  std::vector<std::size_t> found;
  impl_->tree->search(std::back_inserter(found),
                      CGAL::Fuzzy_sphere<Traits>(KPoint(p[0], p[1], p[2]), radius, 0.0, Traits(map)));
  std::vector<int> out(found.begin(), found.end());
  std::sort(out.begin(), out.end());
  return out;
}

double distance_to_triangle(const Point& p, const Point& a, const Point& b, const Point& c) {
  const Kernel::Triangle_3 t(KPoint(a[0], a[1], a[2]), KPoint(b[0], b[1], b[2]), KPoint(c[0], c[1], c[2]));
  const KPoint q(p[0], p[1], p[2]);
  if (!t.is_degenerate()) return std::sqrt(CGAL::squared_distance(q, t));
  // Flat to a segment or a point: the nearest of its edges.
  double d = HUGE_VAL;
  for (const auto& [x, y] : {std::pair{t[0], t[1]}, std::pair{t[1], t[2]}, std::pair{t[2], t[0]}})
    d = std::min(d, x == y ? std::sqrt(CGAL::squared_distance(q, x))
                           : std::sqrt(CGAL::squared_distance(q, Kernel::Segment_3(x, y))));
  return d;
}

namespace {
using KTriangle = Kernel::Triangle_3;
using TriangleTree = CGAL::AABB_tree<
    CGAL::AABB_traits<Kernel, CGAL::AABB_triangle_primitive<Kernel, std::vector<KTriangle>::const_iterator>>>;
}  // namespace

struct NearestOnTriangles::Impl {
  std::vector<KTriangle> triangles;
  TriangleTree tree;
};

NearestOnTriangles::NearestOnTriangles(const std::vector<Point>& points, const std::vector<Triangle>& triangles)
    : impl_(std::make_unique<Impl>()) {
  auto at = [&](int v) { return KPoint(points[v][0], points[v][1], points[v][2]); };
  impl_->triangles.reserve(triangles.size());
  for (const Triangle& t : triangles) {
    // A degenerate triangle has no closest point of its own (its edges' neighbours serve).
    KTriangle k(at(t[0]), at(t[1]), at(t[2]));
    if (!k.is_degenerate()) impl_->triangles.push_back(k);
  }
  impl_->tree.insert(impl_->triangles.cbegin(), impl_->triangles.cend());
  impl_->tree.build();
  impl_->tree.accelerate_distance_queries();
}

NearestOnTriangles::~NearestOnTriangles() = default;

Point NearestOnTriangles::closest(const Point& p) const {
  if (impl_->triangles.empty()) return p;
  const KPoint c = impl_->tree.closest_point(KPoint(p[0], p[1], p[2]));
  return {c.x(), c.y(), c.z()};
}

}  // namespace hexdom
