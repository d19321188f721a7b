#include "core/nearest.hpp"

#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>

#include <boost/iterator/counting_iterator.hpp>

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

}  // namespace hexdom
