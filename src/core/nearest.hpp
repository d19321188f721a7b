// Nearest-point queries on a fixed point set (CGAL's kd-tree) and on a fixed triangle set (CGAL's AABB tree). The
// header keeps CGAL out of its includers.
#pragma once
#include <memory>
#include <vector>

#include "hexdom/geometry.hpp"
#include "hexdom/surface.hpp"

namespace hexdom {

class NearestPoints {
 public:
  explicit NearestPoints(const std::vector<Point>& points);
  ~NearestPoints();
  NearestPoints(const NearestPoints&) = delete;
  NearestPoints& operator=(const NearestPoints&) = delete;

  // Index of the nearest point (ties: the smaller index).
  int nearest(const Point& p) const;
  // Indices of the points within `radius` of p, in increasing order.
  std::vector<int> within(const Point& p, double radius) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The distance from p to the triangle abc (to its nearest point, inside or on its edges).
double distance_to_triangle(const Point& p, const Point& a, const Point& b, const Point& c);

// The closest point of a set of triangles (any: open, non-manifold, a soup).
class NearestOnTriangles {
 public:
  NearestOnTriangles(const std::vector<Point>& points, const std::vector<Triangle>& triangles);
  ~NearestOnTriangles();
  NearestOnTriangles(const NearestOnTriangles&) = delete;
  NearestOnTriangles& operator=(const NearestOnTriangles&) = delete;

  Point closest(const Point& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hexdom
