// Pyramids standing on a boundary quad, next to a cell under the floor, split into two tetrahedra for the collapses
// and put back where nothing used them. A pyramid keeps its four base corners from merging (the quad would lose a
// corner), so the sliver beside it cannot go by an edge it shares with the pyramid; on the boundary the quad has no
// cell behind it, and two triangles serve the solver as well as the quad does.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/faces.hpp"
#include "core/topology.hpp"
#include "hexdom/optimize.hpp"
#include "hexdom/quality.hpp"

namespace hexdom {

namespace {

using Key = std::array<int, 4>;  // face_key's

Cell tet(int a, int b, int c, int d, int region) {
  Cell t;
  t.type = CellType::tet;
  t.v = {a, b, c, d, -1, -1, -1, -1};
  t.region = region;
  return t;
}

// The two tetrahedra of the pyramid split along its base's diagonal from corner `k` (0 or 1), in Gmsh order.
std::array<Cell, 2> halves(const Cell& p, int k) {
  const auto& v = p.v;
  if (k == 0) return {tet(v[0], v[1], v[2], v[4], p.region), tet(v[0], v[2], v[3], v[4], p.region)};
  return {tet(v[0], v[1], v[3], v[4], p.region), tet(v[1], v[2], v[3], v[4], p.region)};
}

// The boundary quad split along the diagonal from corner x to its opposite, keeping its orientation.
std::array<BoundaryFace, 2> split_face(const BoundaryFace& q, int x) {
  const int i = static_cast<int>(std::find(q.v.begin(), q.v.begin() + 4, x) - q.v.begin());
  BoundaryFace s = q, t = q;
  s.size = t.size = 3;
  s.v = {q.v[i], q.v[(i + 1) % 4], q.v[(i + 2) % 4], -1};
  t.v = {q.v[i], q.v[(i + 2) % 4], q.v[(i + 3) % 4], -1};
  return {s, t};
}

}  // namespace

std::vector<PyramidSplit> split_boundary_pyramids(MixedMesh& mesh, double below) {
  std::set<int> near;  // vertices of the cells under `below`
  for (const Cell& c : mesh.cells)
    if (scaled_jacobian(mesh, c) < below) near.insert(c.v.begin(), c.v.begin() + node_count(c.type));
  std::vector<PyramidSplit> splits;
  if (near.empty()) return splits;
  std::map<Key, int> quad_at;
  for (std::size_t i = 0; i < mesh.boundary.size(); ++i)
    if (mesh.boundary[i].size == 4) quad_at[face_key(mesh.boundary[i].v.data(), 4)] = static_cast<int>(i);
  const std::size_t cells = mesh.cells.size();
  for (std::size_t i = 0; i < cells; ++i) {
    const Cell p = mesh.cells[i];
    if (p.type != CellType::pyramid) continue;
    if (std::none_of(p.v.begin(), p.v.begin() + 5, [&](int v) { return near.count(v) > 0; })) continue;
    const auto quad = quad_at.find(face_key(p.v.data(), 4));
    if (quad == quad_at.end()) continue;
    // The diagonal whose worse tetrahedron is the better; the first on a tie, so the same mesh every run.
    int k = 0;
    double best = -HUGE_VAL;
    for (int d = 0; d < 2; ++d) {
      const auto t = halves(p, d);
      const double q = std::min(scaled_jacobian(mesh, t[0]), scaled_jacobian(mesh, t[1]));
      if (q > best) best = q, k = d;
    }
    if (!(best > 0)) continue;
    const auto t = halves(p, k);
    const auto f = split_face(mesh.boundary[quad->second], p.v[k]);
    splits.push_back({p, mesh.boundary[quad->second]});
    mesh.cells[i] = t[0];
    mesh.cells.push_back(t[1]);
    mesh.boundary[quad->second] = f[0];
    mesh.boundary.push_back(f[1]);
  }
  return splits;
}

std::size_t merge_split_pyramids(MixedMesh& mesh, const std::vector<PyramidSplit>& splits) {
  if (splits.empty()) return 0;
  std::map<Key, int> cell_at, face_at;
  for (std::size_t i = 0; i < mesh.cells.size(); ++i)
    if (mesh.cells[i].type == CellType::tet) cell_at[face_key(mesh.cells[i].v.data(), 4)] = static_cast<int>(i);
  for (std::size_t i = 0; i < mesh.boundary.size(); ++i)
    if (mesh.boundary[i].size == 3) face_at[face_key(mesh.boundary[i].v.data(), 3)] = static_cast<int>(i);
  std::vector<char> dead_cell(mesh.cells.size(), 0), dead_face(mesh.boundary.size(), 0);
  std::size_t merged = 0;
  for (const PyramidSplit& s : splits) {
    // Which diagonal it was split along: the one whose two tetrahedra and two triangles are all still there.
    for (int k = 0; k < 2; ++k) {
      const auto t = halves(s.pyramid, k);
      const auto f = split_face(s.quad, s.pyramid.v[k]);
      const auto c0 = cell_at.find(face_key(t[0].v.data(), 4)), c1 = cell_at.find(face_key(t[1].v.data(), 4));
      const auto f0 = face_at.find(face_key(f[0].v.data(), 3)), f1 = face_at.find(face_key(f[1].v.data(), 3));
      if (c0 == cell_at.end() || c1 == cell_at.end() || f0 == face_at.end() || f1 == face_at.end()) continue;
      // Put back unless the split is the better: the pyramid as good as the worse of its two halves.
      const double halves_q =
          std::min(scaled_jacobian(mesh, mesh.cells[c0->second]), scaled_jacobian(mesh, mesh.cells[c1->second]));
      if (scaled_jacobian(mesh, s.pyramid) < halves_q) break;
      mesh.cells[c0->second] = s.pyramid;
      dead_cell[c1->second] = 1;
      mesh.boundary[f0->second] = s.quad;
      dead_face[f1->second] = 1;
      ++merged;
      break;
    }
  }
  erase_marked(mesh.cells, dead_cell);
  erase_marked(mesh.boundary, dead_face);
  return merged;
}

}  // namespace hexdom
