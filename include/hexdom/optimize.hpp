// Mesh improvement after the recombination, as Gmsh and TetGen users expect of a mesher: the tetrahedra flipped and
// the vertices moved to raise the scaled Jacobian of the worst cells around them.
//
// A vertex inside the domain moves freely; one on the boundary slides on it (each trial put back on the input
// surface, or on the mesh's own boundary when there is none), and only where the boundary is smooth: every boundary
// face at it of one patch and within 30 degrees of their mean direction. A vertex of a feature curve slides along it
// where the curve runs straight through it and lies on the input surface (with an input surface that is not a CAD
// model's triangulation); corners stay. The boundary faces never turn further than that, and the volume enclosed
// never strays further from the surface's than it started (or 0.01 % of it). Only a vertex with a cell below `below`
// moves: in practice those of the tetrahedral regions, the apexes of pyramids and the corners of the cells that meet
// them — TetGen's slivers, and the closing cells of the conformity step, which are accepted from a scaled Jacobian of
// 0.02. A move never lowers the worst cell around the vertex, never folds a quad face through it past
// `max_warp_degrees` (or past its present fold, if more), never takes a hexahedron or prism below `min_quality` or
// changes one's volume by more than `volume_tolerance` (so the hex ratio by volume stays the recombination's, to that
// share of itself), and keeps every hexahedron valid inside (its Jacobian's Bernstein bound positive): what the
// recombination guaranteed still holds.
#pragma once
#include <cstddef>

#include "hexdom/defaults.hpp"
#include "hexdom/mixed_mesh.hpp"
#include "hexdom/surface.hpp"

namespace hexdom {

struct OptimizeOptions {
  int sweeps = defaults::optimize_sweeps;                // passes over the vertices, in index order; 0: none
  double below = 0.3;                                    // a vertex moves only when a cell around it is worse than this
  double max_warp_degrees = defaults::max_warp_degrees;  // as RecombineOptions::max_warp_degrees
  double min_quality = defaults::min_quality;  // as RecombineOptions::min_quality: hexahedra and prisms stay above it
  double volume_tolerance = 0.05;  // no hexahedron or prism changes its volume by more than this share of it a round
  // The global size h, when known: a sliding vertex takes no input vertex further from the boundary than it was, or
  // than a tenth of the local edge length and of h (0: of the local edge length only).
  double size = 0;
  // Edges sharper than this (degrees) are features: a sliver on the boundary is peeled off only where the boundary
  // folds less (peel_boundary_slivers).
  double feature_angle = defaults::feature_angle;
};

struct OptimizeStats {
  std::size_t vertices = 0;   // inside vertices with a cell below `below`
  std::size_t moved = 0;      // of those, moved at least once
  double worst_before = 1.0;  // the mesh's worst scaled Jacobian, before and after
  double worst_after = 1.0;
  std::size_t flips = 0;      // tetrahedra flipped (flip_tets), both rounds
  std::size_t peeled = 0;     // slivers on the boundary removed (peel_boundary_slivers; with a surface to keep only)
  double peeled_volume = 0;   // theirs
  std::size_t collapsed = 0;  // edges collapsed under the floor (collapse_slivers)
  std::size_t pyramids_split = 0;  // pyramids on boundary quads left as two tetrahedra (split_boundary_pyramids)
  // When points were removed (collapsed): the old-to-new map of the mesh's points, -1 for a removed one; else empty.
  std::vector<int> point_map;
  double seconds = 0.0;
};

// A pattern search per vertex (the six axis directions, four in the tangent plane for a sliding one, two along a
// curve, the step halved from a quarter of its mean edge down to 1 %), a move kept when the sum of 1/q over its cells
// goes down within the limits above; then, while a cell at it is below 0.1, steps from half its mean edge in the 26
// directions of a cube's neighbours (8 on the surface, 2 on a curve) that raise its worst cell, no more of its cells
// below 0.1. `onto`: the surface the boundary vertices slide on (its enclosed volume the one aimed at); none: the
// mesh's own boundary, and the curves stay. Sequential, in vertex order: the same mesh whatever the thread count.
OptimizeStats optimize_vertices(MixedMesh& mesh, const OptimizeOptions& options = {}, const Surface* onto = nullptr);

// Flips of the tetrahedra below `below`: edge removal (the n tets around an inside edge replaced by 2n - 4, n = 3 to
// 7, the ring's best triangulation; n = 3 is the 3-2 flip, n = 4 the 4-4) and the 2-3 flip of a face, each kept when it
// raises the worst of the tets it replaces. Only tetrahedra of one region are flipped, so the boundary, the other
// cells and the faces they share with the tets stay as they are, and the volume is the same. Sequential: the same
// mesh whatever the thread count. Returns the flips made.
std::size_t flip_tets(MixedMesh& mesh, double below);

// Tetrahedra below `below` lying flat on the boundary removed: two of their faces boundary triangles of one group,
// the other two (which become the boundary, the edge between the first two flipped) facing the same way within
// `max_fold_degrees`, their shared edge not on the boundary yet. The boundary moves by the slivers' thickness; the
// cells still fill it. Sequential, in cell order. Returns how many were removed (peel_slivers.cpp); adds their
// volume to `volume` when given.
std::size_t peel_boundary_slivers(MixedMesh& mesh, double below, double max_fold_degrees, double* volume = nullptr);

// Cells below `below` collapsed away, worst first: an edge of the cell (shortest first) whose one end merges into
// the other, the tetrahedra on it removed and the other cells at the merged end given the kept one, when those cells
// all come out better than the worst they replace, the hexahedra and prisms above `min_quality` (or their own) and
// valid inside, no quad face folding past `max_warp_degrees` (or its own fold), and the faces stay manifold (the link
// condition). A boundary vertex merges only along a boundary triangle's edge, within one group, where its faces lie
// within `flat_degrees` of their mean and still do after, the volume enclosed moving by at most `volume_share` of it
// in all; a vertex between two solids stays. The merged vertices stay in `mesh.points`, unused (drop_unused_points).
// Sequential, in the order of the cells' quality: the same mesh whatever the thread count. Returns the merges made
// (collapse_slivers.cpp).
struct CollapseLimits {
  double below = 0.02;
  double min_quality = defaults::min_quality;
  double max_warp_degrees = defaults::max_warp_degrees;
  double flat_degrees = 10.0;
  double volume_share = 1e-4;
  bool boundary = true;  // false: boundary vertices stay
};
std::size_t collapse_slivers(MixedMesh& mesh, const CollapseLimits& limits = {});

// Pyramids standing on a boundary quad with a corner of a cell below `below` split into two tetrahedra (the diagonal
// whose worse half is the better; none when both halves would be flat), the quad into the two triangles under them, so
// that collapse_slivers may merge the quad's corners; merge_split_pyramids puts back, after, each pyramid whose two
// halves and two triangles are still there unless the halves are the better. Returns what was split, to put back.
struct PyramidSplit {
  Cell pyramid;
  BoundaryFace quad;
};
std::vector<PyramidSplit> split_boundary_pyramids(MixedMesh& mesh, double below);
std::size_t merge_split_pyramids(MixedMesh& mesh, const std::vector<PyramidSplit>& splits);  // returns those put back

// The points no cell uses removed, the others kept in their order; cells and boundary faces renumbered. Returns the
// old-to-new map (-1 for a removed point).
std::vector<int> drop_unused_points(MixedMesh& mesh);

// The optimization of `hexdom mesh` and `hexdom recombine`: the slivers flat on the boundary peeled (with `onto`),
// then rounds of flips, vertex moves, flips again (a move opens flips and a flip frees vertices) and collapses of what
// is under 0.02, a second round (defaults::optimize_rounds) while a cell is under 0.1. `options.sweeps` 0: nothing.
OptimizeStats optimize_mesh(MixedMesh& mesh, const OptimizeOptions& options = {}, const Surface* onto = nullptr);

struct SnapStats {
  std::size_t moved = 0;    // boundary vertices moved onto the geometry
  std::size_t refused = 0;  // left where they were: the move would have spoilt a cell
  double largest_move = 0, largest_left = 0;
};

// Every boundary vertex put on `geometry` (the patches of its boundary faces say where: a face, an edge, a vertex),
// unless that inverts a cell or lowers the worst cell at it by more than 0.01 below 0.1.
SnapStats snap_to_geometry(MixedMesh& mesh, const ExactGeometry& geometry);

}  // namespace hexdom
