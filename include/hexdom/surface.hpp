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

inline double triangle_area(const Surface& s, int t) {
  const Triangle& x = s.triangles[t];
  return 0.5 * norm(cross(s.points[x[1]] - s.points[x[0]], s.points[x[2]] - s.points[x[0]]));
}

}  // namespace hexdom
