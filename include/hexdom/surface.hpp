// A closed triangulated surface: the input of the whole pipeline. Plain data, no algorithms.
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

}  // namespace hexdom
