// Tet meshes with known hex structure: a jittered lattice tetrahedralized by TetGen, and a block of cubes split
// into six tets each. Used by the tests and by bench/.
#pragma once
#include <algorithm>
#include <map>
#include <random>

#include "hexdom/tet_mesh.hpp"
#include "hexdom/tetrahedralize.hpp"

namespace lattice {

using namespace hexdom;

// A deterministic uniform number in [-1, 1).
inline double jitter(std::mt19937& rng) { return static_cast<double>(rng()) / 2147483648.0 - 1.0; }

// The surface of the box [0, n]^3 * spacing as an n x n grid of squares per face, two triangles each (along
// alternating diagonals if asked), oriented outward. Its points are the boundary lattice points in (i, j, k) order.
inline Surface grid_box_surface(int n, double spacing = 1.0, bool alternate = false) {
  Surface s;
  std::map<std::array<int, 3>, int> id;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k)
        if (i == 0 || i == n || j == 0 || j == n || k == 0 || k == n) {
          id[{i, j, k}] = static_cast<int>(s.points.size());
          s.points.push_back({spacing * i, spacing * j, spacing * k});
        }
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side <= 1; ++side)
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
          auto at = [&](int u, int w) {
            std::array<int, 3> c{};
            c[axis] = side * n;
            c[(axis + 1) % 3] = u;
            c[(axis + 2) % 3] = w;
            return id.at(c);
          };
          int q[4] = {at(a, b), at(a + 1, b), at(a + 1, b + 1), at(a, b + 1)};
          if (side == 0) std::swap(q[1], q[3]);
          if (!alternate || (a + b) % 2 == 0) {
            s.triangles.push_back({q[0], q[1], q[2]});
            s.triangles.push_back({q[0], q[2], q[3]});
          } else {
            s.triangles.push_back({q[0], q[1], q[3]});
            s.triangles.push_back({q[1], q[2], q[3]});
          }
        }
  return s;
}

// (n+1)^3 lattice points on [0, n]^3: interior points jittered by `amount` of the spacing in every direction,
// boundary points only along their face (`along_edges`: those of the box's edges along them too); the box surface is
// two triangles per square, interior by TetGen.
inline TetMesh jittered(int n, double amount, unsigned seed = 1, bool along_edges = false) {
  std::mt19937 rng(seed);
  Surface s = grid_box_surface(n, 1.0, true);
  std::vector<Point> interior;
  int next_boundary = 0;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k) {
        const int ijk[3] = {i, j, k};
        Point p{double(i), double(j), double(k)};
        int on = 0;
        for (int c = 0; c < 3; ++c) on += ijk[c] == 0 || ijk[c] == n;
        for (int c = 0; c < 3; ++c) {
          const double d = amount * jitter(rng);
          if (on == 0 || ((on == 1 || (on == 2 && along_edges)) && ijk[c] != 0 && ijk[c] != n)) p[c] += d;
        }
        if (on == 0)
          interior.push_back(p);
        else
          s.points[next_boundary++] = p;  // the surface lists its points in this same order
      }
  TetgenOptions o;
  o.refine = false;
  o.interior_points = interior;
  return tetrahedralize(s, o).mesh;
}

// n^3 unit cubes, each split into six tets around its 0-6 diagonal: the split is the same in every cube, so faces
// match. The paper's Fig. 2 case for n = 2.
inline TetMesh six_tet_cubes(int n) {
  TetMesh m;
  auto id = [&](int i, int j, int k) { return (i * (n + 1) + j) * (n + 1) + k; };
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k) m.points.push_back({double(i), double(j), double(k)});
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const int c[8] = {id(i, j, k),     id(i + 1, j, k),     id(i + 1, j + 1, k),     id(i, j + 1, k),
                          id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)};
        const int ring[] = {1, 2, 3, 7, 4, 5};
        for (int r = 0; r < 6; ++r) {
          Tet t{c[0], c[ring[r]], c[ring[(r + 1) % 6]], c[6]};
          const Point& a = m.points[t[0]];
          if (det3(m.points[t[1]] - a, m.points[t[2]] - a, m.points[t[3]] - a) < 0) std::swap(t[1], t[2]);
          m.tets.push_back(t);
        }
      }
  // Boundary: one-tet faces.
  std::map<std::array<int, 3>, std::pair<int, std::array<int, 3>>> faces;
  for (const Tet& t : m.tets) {
    const int f[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    for (const auto& l : f) {
      std::array<int, 3> o{t[l[0]], t[l[1]], t[l[2]]}, k = o;
      std::sort(k.begin(), k.end());
      auto& e = faces[k];
      ++e.first;
      e.second = o;
    }
  }
  for (const auto& [k, e] : faces)
    if (e.first == 1) {
      m.boundary.push_back(e.second);
      m.boundary_patch.push_back(0);
    }
  return m;
}

}  // namespace lattice
