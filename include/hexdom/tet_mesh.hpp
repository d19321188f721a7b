// A tetrahedral mesh with its boundary triangles: what TetGen gives and what recombination takes. Plain data.
#pragma once
#include <algorithm>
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
};

}  // namespace hexdom

#include "hexdom/mixed_mesh.hpp"

namespace hexdom {

// The tet mesh as a mixed mesh (all cells tetrahedra, boundary triangles with their patch), for writing and stats.
MixedMesh to_mixed_mesh(const TetMesh& tets);

// Entries grouped by vertex in one buffer (CSR): `each(emit)` calls emit(v, x) for every entry, the same ones in the
// same order each time (it runs twice: to count, then to fill); vertex v's entries end up in flat[off[v]] ..
// flat[off[v + 1] - 1], in the order emitted.
template <class Off, class T, class Each>
void group_by_vertex(std::size_t vertices, const Each& each, std::vector<Off>& off, std::vector<T>& flat) {
  off.assign(vertices + 1, 0);
  each([&](int v, const T&) { ++off[v + 1]; });
  for (std::size_t v = 0; v < vertices; ++v) off[v + 1] += off[v];
  flat.resize(static_cast<std::size_t>(off[vertices]));
  std::vector<Off> fill(off.begin(), off.end() - 1);
  each([&](int v, const T& x) { flat[fill[v]++] = x; });
}

// Per-vertex lists in one buffer: vertex v's entries are flat[off[v]] .. flat[off[v + 1] - 1]. Each run is sorted and
// made unique, then moved down; `off` is rewritten to the packed runs. One buffer, not a vector per vertex: at two
// million vertices those were a gigabyte of temporaries.
template <class T>
void pack_sorted_unique_runs(std::vector<T>& flat, std::vector<int>& off) {
  std::size_t w = 0;
  for (std::size_t v = 0; v + 1 < off.size(); ++v) {
    const auto b = flat.begin() + off[v], e = flat.begin() + off[v + 1];
    std::sort(b, e);
    const auto u = std::unique(b, e);
    off[v] = static_cast<int>(w);
    w = static_cast<std::size_t>(std::move(b, u, flat.begin() + static_cast<std::ptrdiff_t>(w)) - flat.begin());
  }
  off.back() = static_cast<int>(w);
  flat.resize(w);
  flat.shrink_to_fit();
}

// The vertices sharing a tet with each vertex, sorted: `neighbours[offset[v]] .. [offset[v + 1] - 1]`.
void vertex_neighbours(const TetMesh& tets, std::vector<int>& offset, std::vector<int>& neighbours);

// Removes the flat tets (volume at most `max_volume`) that lie on the boundary by two faces: TetGen, bound by `Y` to
// the input's triangles, must put one under every pair of near-coplanar input triangles that fold the wrong way.
// Peeling one flips the boundary edge between the two faces: the surface moves by the tet's thickness, the volume by
// at most `max_volume`. Tets with three or four boundary faces are kept (peeling would drop a boundary vertex).
// Returns how many were peeled.
std::size_t peel_flat_boundary_tets(TetMesh& tets, double max_volume);

}  // namespace hexdom
