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

}  // namespace hexdom
