// A patch's triangulation made in a parameter plane flipped towards Delaunay on the surface (boundary resampling).
#pragma once
#include <array>
#include <cstddef>
#include <functional>
#include <vector>

#include "resample/patch_map.hpp"

namespace hexdom::resampling {

// Lawson's flips with the angles measured in space: an edge whose two opposite corners sum past 180 degrees is
// flipped, when the quad it splits is convex in the plane (the two new triangles stay counter-clockwise there, so
// the triangulation stays valid in its map) and the edge is not in `fixed` (border segments). `faces`:
// counter-clockwise in the plane, point indices; `uv` and `xyz` give each point in the plane and in space. Each edge
// is flipped at most a few times (the angle criterion on a curved surface has no potential that strictly falls).
// Returns the flips made.
std::size_t flip_to_surface_delaunay(std::vector<std::array<int, 3>>& faces, const std::function<P2(int)>& uv,
                                     const std::function<Point(int)>& xyz,
                                     const std::vector<std::array<int, 2>>& fixed);

}  // namespace hexdom::resampling
