// The fallback for patches the cross-field resampling cannot map: CGAL's isotropic remeshing (split, collapse,
// flip, tangential relaxation, every vertex projected back onto the input) of their triangles at a target edge
// length, the feature curves kept as polylines the vertices slide along, the corners fixed.
#pragma once
#include <vector>

#include "hexdom/surface.hpp"

namespace hexdom::resampling {

struct RemeshRequest {
  // Per triangle of the surface: remeshed (1) or left as it is (0). The triangles sharing a vertex with a remeshed
  // one are remeshed too, so that the curve between the two kinds can be coarsened without leaving slivers on the
  // side that stays.
  std::vector<char> selected;
  // Per triangle: the smooth patch it belongs to; an edge between two patches is a feature and stays one.
  std::vector<int> patch;
  // The surface every moved vertex is put back on (the input: the surface remeshed may hold resampled patches, whose
  // triangles are chords of it) and its smooth patch per triangle.
  const Surface* input = nullptr;
  std::vector<int> input_patch;
  double target = 0;  // edge length
  int iterations = 5;
  // The tangential relaxation after the remeshing's iterations instead of in each: CGAL 5.5's own reads the
  // constraint of a null edge (past its arrays) at a vertex whose triangles have all lost their normal, which a
  // surface already remeshed and put back on its input can hold (two vertices projected onto one point); given the
  // features through a map that knows the null edge, the same relaxation refuses that move.
  bool relax_after = false;
};

// The surface with the selected triangles remeshed; `patch` per triangle as the request's. The vertices of the
// triangles not selected (nor next to a selected one) stay where they are, and so do those triangles unless one of
// their edges is split.
Surface remesh_patches(const Surface& surface, const RemeshRequest& request);

// The selected triangles (1 per triangle) and those within `rings` rings of them, through shared vertices.
std::vector<char> within_rings(const Surface& surface, std::vector<char> selected, int rings);

}  // namespace hexdom::resampling
