// Nearest-point queries on a fixed point set (CGAL's kd-tree). The header keeps CGAL out of its includers.
#pragma once
#include <memory>
#include <vector>

#include "hexdom/geometry.hpp"

namespace hexdom {

class NearestPoints {
 public:
  explicit NearestPoints(const std::vector<Point>& points);
  ~NearestPoints();
  NearestPoints(const NearestPoints&) = delete;
  NearestPoints& operator=(const NearestPoints&) = delete;

  // Index of the nearest point (ties: the smaller index).
  int nearest(const Point& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hexdom
