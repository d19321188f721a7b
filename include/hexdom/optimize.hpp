// Mesh improvement after the recombination, as Gmsh and TetGen users expect of a mesher: the vertices inside the
// domain are moved to raise the scaled Jacobian of the worst cells around them.
//
// The boundary stays where it is (its vertices, found from the cells, do not move), so the cells still tile the same
// volume. Only a vertex with a cell below `below` moves: in practice those of the tetrahedral regions, the apexes of
// pyramids and the corners of the cells that meet them — TetGen's slivers, and the closing cells of the conformity
// step, which are accepted from a scaled Jacobian of 0.02. A move never lowers the worst cell around the vertex, never
// folds a quad face through it past `max_warp_degrees` (or past its present fold, if more), never takes a hexahedron or
// prism below `min_quality` or changes one's volume by more than `volume_tolerance` (so the hex ratio by volume stays
// the recombination's, to that share of itself), and keeps every hexahedron valid inside (its Jacobian's Bernstein
// bound positive): what the recombination guaranteed still holds.
#pragma once
#include <cstddef>

#include "hexdom/defaults.hpp"
#include "hexdom/mixed_mesh.hpp"

namespace hexdom {

struct OptimizeOptions {
  int sweeps = defaults::optimize_sweeps;                // passes over the vertices, in index order; 0: none
  double below = 0.3;                                    // a vertex moves only when a cell around it is worse than this
  double max_warp_degrees = defaults::max_warp_degrees;  // as RecombineOptions::max_warp_degrees
  double min_quality = defaults::min_quality;  // as RecombineOptions::min_quality: hexahedra and prisms stay above it
  double volume_tolerance = 0.05;  // no hexahedron or prism changes its volume by more than this share of it
};

struct OptimizeStats {
  std::size_t vertices = 0;   // inside vertices with a cell below `below`
  std::size_t moved = 0;      // of those, moved at least once
  double worst_before = 1.0;  // the mesh's worst scaled Jacobian, before and after
  double worst_after = 1.0;
  double seconds = 0.0;
};

// A pattern search per vertex (the six axis directions, the step halved from a quarter of its mean edge down to
// 1 %), a move kept when the sum of 1/q over its cells goes down within the limits above. Sequential, in vertex
// order: the same mesh whatever the thread count.
OptimizeStats optimize_vertices(MixedMesh& mesh, const OptimizeOptions& options = {});

}  // namespace hexdom
