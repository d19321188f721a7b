// The mesh's boundary vertices put on the exact geometry (a CAD model) once the cells are made: the boundary points
// were put on it before TetGen, this catches what the stages since moved or added.
#include <algorithm>
#include <cmath>

#include "hexdom/optimize.hpp"
#include "hexdom/quality.hpp"

namespace hexdom {

SnapStats snap_to_geometry(MixedMesh& mesh, const ExactGeometry& geometry) {
  SnapStats s;
  std::vector<std::vector<int>> patches(mesh.points.size());  // per vertex, the patches of its boundary faces
  for (const BoundaryFace& f : mesh.boundary)
    for (int k = 0; k < f.size; ++k) patches[f.v[k]].push_back(f.patch);
  for (std::vector<int>& p : patches) {
    std::sort(p.begin(), p.end());
    p.erase(std::unique(p.begin(), p.end()), p.end());
  }
  std::vector<std::vector<std::size_t>> cells_at(mesh.points.size());
  for (std::size_t c = 0; c < mesh.cells.size(); ++c)
    for (int k = 0; k < node_count(mesh.cells[c].type); ++k)
      if (!patches[mesh.cells[c].v[k]].empty()) cells_at[mesh.cells[c].v[k]].push_back(c);
  auto worst_at = [&](std::size_t v) {
    double q = 1.0;
    for (std::size_t c : cells_at[v]) q = std::min(q, scaled_jacobian(mesh, mesh.cells[c]));
    return q;
  };
  for (std::size_t v = 0; v < mesh.points.size(); ++v) {
    if (patches[v].empty()) continue;
    const Point here = mesh.points[v], there = geometry.project(here, patches[v]);
    const double d = norm(there - here);
    if (!(d > 0)) continue;
    const double before = worst_at(v);
    mesh.points[v] = there;
    const double after = worst_at(v);
    // Kept unless it spoils a cell: the move is the chord error of a triangulation, far under the cells' size.
    if (after > 0 && (after >= before - 0.01 || after >= 0.1)) {
      ++s.moved, s.largest_move = std::max(s.largest_move, d);
    } else {
      mesh.points[v] = here, ++s.refused, s.largest_left = std::max(s.largest_left, d);
    }
  }
  return s;
}

}  // namespace hexdom
