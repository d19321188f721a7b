// Slivers lying flat on the boundary peeled off: a tetrahedron two of whose faces are boundary triangles of one
// group, nearly in one plane, is the boundary's two triangles abc, abd seen from inside with a fourth corner on each
// side of the edge ab; no vertex move can open it, as all four corners lie on the surface. Removing it flips the
// boundary's edge ab into cd (the tet's two inner faces become the boundary), which moves the surface by the sliver's
// thickness only.
#include <algorithm>
#include <cmath>
#include <map>

#include "core/faces.hpp"
#include "core/topology.hpp"
#include "hexdom/optimize.hpp"
#include "hexdom/quality.hpp"

namespace hexdom {

namespace {

using Key = std::array<int, 4>;  // face_key's

Vec3 normal_of(const std::vector<Point>& p, const std::array<int, 4>& f) {
  return cross(p[f[1]] - p[f[0]], p[f[2]] - p[f[0]]);
}

double cos_between(const Vec3& u, const Vec3& v) {
  const double l = norm(u) * norm(v);
  return l > 0 ? dot(u, v) / l : -1;
}

}  // namespace

std::size_t peel_boundary_slivers(MixedMesh& mesh, double below, double max_fold_degrees, double* volume) {
  std::map<Key, int> face_at;     // boundary triangle -> its index in mesh.boundary
  std::map<Edge, int> edge_uses;  // boundary edge -> boundary faces on it
  for (std::size_t i = 0; i < mesh.boundary.size(); ++i) {
    const BoundaryFace& f = mesh.boundary[i];
    for (int k = 0; k < f.size; ++k) ++edge_uses[edge_of(f.v[k], f.v[(k + 1) % f.size])];
    if (f.size == 3) face_at[face_key(f.v[0], f.v[1], f.v[2])] = static_cast<int>(i);
  }
  const double cos_limit = std::cos(max_fold_degrees * pi / 180);
  const CellTopology& tet = topology(CellType::tet);
  std::vector<char> dead_cell(mesh.cells.size(), 0), dead_face(mesh.boundary.size(), 0);
  std::size_t peeled = 0;
  for (std::size_t c = 0; c < mesh.cells.size(); ++c) {
    const Cell& cell = mesh.cells[c];
    if (cell.type != CellType::tet || !(scaled_jacobian(mesh, cell) < below)) continue;
    std::array<int, 2> on_boundary{}, inner{};  // local face numbers
    int n_on = 0, n_in = 0;
    std::array<std::array<int, 4>, 4> face{};
    for (int k = 0; k < 4; ++k) {
      for (int j = 0; j < 3; ++j) face[k][j] = cell.v[tet.face[k].v[j]];
      face[k][3] = -1;
      const bool boundary = face_at.count(face_key(face[k][0], face[k][1], face[k][2])) > 0;
      if (boundary && n_on < 2) on_boundary[n_on] = k;
      if (!boundary && n_in < 2) inner[n_in] = k;
      (boundary ? n_on : n_in)++;
    }
    if (n_on != 2) continue;
    const int f0 = face_at.at(face_key(face[on_boundary[0]][0], face[on_boundary[0]][1], face[on_boundary[0]][2]));
    const int f1 = face_at.at(face_key(face[on_boundary[1]][0], face[on_boundary[1]][1], face[on_boundary[1]][2]));
    const BoundaryFace b0 = mesh.boundary[static_cast<std::size_t>(f0)],
                       b1 = mesh.boundary[static_cast<std::size_t>(f1)];
    if (b0.patch != b1.patch) continue;  // across a group's border: the edge between them is a curve to keep
    // The new boundary faces: the inner ones turned outward for the solid (the tet's faces point away from it).
    std::array<std::array<int, 4>, 2> made{};
    for (int j = 0; j < 2; ++j) made[j] = {face[inner[j]][0], face[inner[j]][2], face[inner[j]][1], -1};
    // The edge they share must not be on the boundary already (the surface would pinch there).
    int shared[2], n_shared = 0;
    for (int v : made[0])
      if (v >= 0 && std::find(made[1].begin(), made[1].begin() + 3, v) != made[1].begin() + 3 && n_shared < 2)
        shared[n_shared++] = v;
    if (n_shared != 2 || edge_uses.count(edge_of(shared[0], shared[1]))) continue;
    // Flat: the old faces and the new ones all face the same way, within the fold limit.
    const Vec3 n0 = normal_of(mesh.points, b0.v), n1 = normal_of(mesh.points, b1.v);
    bool flat = cos_between(n0, n1) >= cos_limit;
    for (const auto& m : made) flat = flat && cos_between(normal_of(mesh.points, m), n0 + n1) >= cos_limit;
    if (!flat) continue;
    dead_cell[c] = 1;
    if (volume) *volume += cell_volume(mesh, cell);
    for (int f : {f0, f1}) {
      dead_face[static_cast<std::size_t>(f)] = 1;
      const BoundaryFace& b = mesh.boundary[static_cast<std::size_t>(f)];
      face_at.erase(face_key(b.v[0], b.v[1], b.v[2]));
      for (int k = 0; k < 3; ++k)
        if (--edge_uses[edge_of(b.v[k], b.v[(k + 1) % 3])] == 0) edge_uses.erase(edge_of(b.v[k], b.v[(k + 1) % 3]));
    }
    const int patch = b0.patch;
    for (const auto& m : made) {
      BoundaryFace b;
      b.size = 3;
      b.v = m;
      b.patch = patch;
      face_at[face_key(m[0], m[1], m[2])] = static_cast<int>(mesh.boundary.size());
      for (int k = 0; k < 3; ++k) ++edge_uses[edge_of(m[k], m[(k + 1) % 3])];
      mesh.boundary.push_back(b);
      dead_face.push_back(0);
    }
    ++peeled;
  }
  if (peeled == 0) return 0;
  erase_marked(mesh.cells, dead_cell);
  erase_marked(mesh.boundary, dead_face);
  return peeled;
}

}  // namespace hexdom
