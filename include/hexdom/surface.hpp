// A closed triangulated surface: the input of the whole pipeline. Plain data, and its measures.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "hexdom/geometry.hpp"

namespace hexdom {

using Triangle = std::array<int, 3>;

struct Surface {
  std::vector<Point> points;
  std::vector<Triangle> triangles;
  // Per triangle, the patch (CAD face, or physical surface of a .msh) it came from; empty when the file had none.
  std::vector<int> patch;
};

// Twice the area times the unit normal (right-handed in the triangle's vertex order).
inline Vec3 area_normal(const Surface& s, const Triangle& x) {
  return cross(s.points[x[1]] - s.points[x[0]], s.points[x[2]] - s.points[x[0]]);
}

inline double triangle_area(const Surface& s, int t) { return 0.5 * norm(area_normal(s, s.triangles[t])); }

// The volume a closed, outward surface encloses, about the centre of its bounding box: about the origin, a part far
// from it loses its volume to cancellation.
inline double enclosed_volume(const Surface& s) {
  BoundingBox box;
  for (const Point& q : s.points) box.add(q);
  const Point c = 0.5 * (box.min + box.max);
  double volume = 0;
  for (const Triangle& t : s.triangles) volume += det3(s.points[t[0]] - c, s.points[t[1]] - c, s.points[t[2]] - c) / 6;
  return volume;
}

}  // namespace hexdom
