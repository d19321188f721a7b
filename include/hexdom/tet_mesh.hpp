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
  std::vector<Triangle> boundary;   // outward
  std::vector<int> boundary_patch;  // one per boundary triangle
  // Per tet, the solid it lies in, for a part of several solids (their shared faces are triangles of two tets of
  // different regions); empty: one region, 0. No cell the recombination makes crosses from one region to another.
  std::vector<int> region;
  int region_of(std::size_t tet) const { return region.empty() ? 0 : region[tet]; }
};

}  // namespace hexdom

#include "hexdom/mixed_mesh.hpp"

namespace hexdom {

// The tet mesh as a mixed mesh (all cells tetrahedra, boundary triangles with their patch), for writing and stats.
MixedMesh to_mixed_mesh(const TetMesh& tets);

// Appends the tets of one solid, in region `region`, to `all`: a point at the coordinates of one already there is
// that point (the faces solids share are the same triangles on both sides, their points the same coordinates).
// The boundary triangles come too; those of faces the solids share are `all`'s to drop once every solid is in.
void append_region(TetMesh& all, const TetMesh& part, int region);

// The vertices sharing a tet with each vertex, sorted: `neighbours[offset[v]] .. [offset[v + 1] - 1]`.
void vertex_neighbours(const TetMesh& tets, std::vector<int>& offset, std::vector<int>& neighbours);

// Removes the flat tets (of zero volume as quality.hpp says) that lie on the boundary by two faces: TetGen, bound by
// `Y` to the input's triangles, must put one under every pair of near-coplanar input triangles that fold the wrong
// way. Peeling one flips the boundary edge between the two faces: the surface moves by the tet's thickness. Tets
// with three or four boundary faces are kept (peeling would drop a boundary vertex), and so are those on a patch
// marked in `kept_patch` (a face another solid shares, which must stay as that solid has it). Returns how many were
// peeled.
std::size_t peel_flat_boundary_tets(TetMesh& tets, const std::vector<char>& kept_patch = {});

}  // namespace hexdom
