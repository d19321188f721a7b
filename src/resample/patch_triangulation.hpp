// A resampled patch's triangulation (boundary resampling): constrained Delaunay in the patch's map, then the input
// vertices that stand too far from it added as points, so that the new boundary stays within a tolerance of the input.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "hexdom/geometry.hpp"
#include "resample/patch_map.hpp"

namespace hexdom::resampling {

struct PatchPoints {
  std::vector<P2> uv;                           // per point of the patch, in its map
  std::vector<Point> xyz;                       // the same points in space
  std::vector<std::array<int, 2>> constraints;  // border segments, as point indices
};

struct PatchTriangulation {
  std::vector<std::array<int, 3>> faces;  // point indices, counter-clockwise in the map; index >= the given points:
                                          // extras[added[index - points]]
  std::vector<int> added;                 // indices into `extras`, in the order they were added
  std::string why_not;                    // empty on success
};

// Triangulates `points`; then, while some of `extras` (candidate points on the input surface, inside the border)
// lies farther than `tolerance` from the face over it in the map, adds those and triangulates again (at most
// `rounds` times). A point found twice in the map, or all of them on one line, is refused with a reason.
PatchTriangulation triangulate_patch(const PatchPoints& points, const PatchPoints& extras, double tolerance,
                                     int rounds = 4);

}  // namespace hexdom::resampling
