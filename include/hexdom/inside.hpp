// Point-in-solid and distance-to-boundary queries on a closed surface (CGAL's AABB tree, exact side tests).
// The header keeps CGAL out of its includers.
#pragma once
#include <cmath>
#include <memory>
#include <vector>

#include "hexdom/surface.hpp"

namespace hexdom {

class InsideTest {
 public:
  explicit InsideTest(const Surface& closed_surface);
  ~InsideTest();
  InsideTest(const InsideTest&) = delete;
  InsideTest& operator=(const InsideTest&) = delete;

  bool inside(const Point& p) const;      // strictly inside the solid (on the boundary counts as outside)
  double distance(const Point& p) const;  // to the nearest point of the surface
  // The largest distance from `points` to the surface (a lower bound of the Hausdorff distance that sees a vertex
  // straying); 0 for none.
  double farthest(const std::vector<Point>& points) const;

  // The thinnest wall: from every vertex, the distance along the inward vertex normal to the first face hit (the
  // faces around it and around its neighbours skipped: a sliver's far corner is no wall); the smallest, and the
  // vertex it starts from. HUGE_VAL when no ray hits.
  struct Wall {
    double thickness = HUGE_VAL;
    Point at{0, 0, 0};
  };
  Wall thinnest_wall() const;
  // The same per vertex of the surface: the wall's thickness along its inward normal, HUGE_VAL where no ray hits.
  std::vector<double> wall_thickness() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hexdom
