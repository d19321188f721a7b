// A tetrahedral mesh with its boundary triangles: what TetGen gives and what recombination takes. Plain data.
#pragma once
#include <array>
#include <vector>

#include "hexdom/geometry.hpp"
#include "hexdom/surface.hpp"

namespace hexdom {

using Tet = std::array<int, 4>;  // positive orientation: det(p1-p0, p2-p0, p3-p0) > 0 (Gmsh's convention)

struct TetMesh {
  std::vector<Point> points;
  std::vector<Tet> tets;
  std::vector<Triangle> boundary;     // outward
  std::vector<int> boundary_patch;    // one per boundary triangle
};

}  // namespace hexdom

#include "hexdom/mixed_mesh.hpp"

namespace hexdom {

// The tet mesh as a mixed mesh (all cells tetrahedra, boundary triangles with their patch), for writing and stats.
MixedMesh to_mixed_mesh(const TetMesh& tets);

}  // namespace hexdom
