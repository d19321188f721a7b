// The boundary cross field (the paper's PDE (1)): per surface vertex, a 4-symmetric direction field in the tangent
// plane, smooth, aligned with the sharp feature curves.
#pragma once
#include <string>
#include <vector>

#include "hexdom/features.hpp"
#include "hexdom/geometry.hpp"
#include "hexdom/surface.hpp"

namespace hexdom {

struct SurfaceCrossField {
  std::vector<Vec3> normal;        // per vertex, unit (angle-weighted)
  std::vector<Vec3> d1, d2;        // per vertex: the cross's two directions; d2 = normal x d1
  std::vector<double> smoothness;  // per vertex: 1 - mean angle to the neighbours' crosses / (pi/4), in [0, 1]
  std::vector<char> constrained;   // per vertex: fixed by a feature curve (Dirichlet)
  std::size_t unconstrained_components = 0;  // solved as the smallest eigenvector (no feature to follow)
};

// Laplace(z) = 0 for z = exp(4 i theta) in per-vertex tangent bases with parallel transport along the edges
// (cotangent weights), z fixed on feature curves to the curve's direction; components with no feature take the
// smallest eigenvector of the same connection Laplacian. Sparse solves with Eigen.
SurfaceCrossField solve_cross_field(const Surface& surface, const FeatureGraph& features);

}  // namespace hexdom
