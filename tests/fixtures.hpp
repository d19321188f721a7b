// Hand-built meshes with known answers, shared by the tests.
#pragma once
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "hexdom/mixed_mesh.hpp"
#include "hexdom/quality.hpp"
#include "hexdom/surface.hpp"

namespace fixtures {

using hexdom::Cell;
using hexdom::CellType;
using hexdom::MixedMesh;

inline std::string data(const std::string& relative) { return std::string(HEXDOM_DATA_DIR) + "/" + relative; }

// Unit cube corners in Gmsh hex order.
inline std::vector<hexdom::Point> cube_points() {
  return {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
}

inline Cell cell(CellType t, std::initializer_list<int> v) {
  Cell c;
  c.type = t;
  std::copy(v.begin(), v.end(), c.v.begin());
  return c;
}

// A tet with its nodes swapped, if needed, so that its volume is positive.
inline Cell positive_tet(const std::vector<hexdom::Point>& pts, int a, int b, int c, int d) {
  Cell t = cell(CellType::tet, {a, b, c, d});
  if (hexdom::cell_volume(pts, CellType::tet, t.v.data()) < 0) std::swap(t.v[0], t.v[1]);
  return t;
}

inline MixedMesh cube_hex() {
  MixedMesh m;
  m.points = cube_points();
  m.cells.push_back(cell(CellType::hex, {0, 1, 2, 3, 4, 5, 6, 7}));
  return m;
}

inline MixedMesh cube_5_tets() {
  MixedMesh m;
  m.points = cube_points();
  for (auto t : {std::array<int, 4>{0, 1, 2, 5}, {0, 2, 3, 7}, {0, 5, 4, 7}, {2, 5, 6, 7}, {0, 2, 5, 7}})
    m.cells.push_back(positive_tet(m.points, t[0], t[1], t[2], t[3]));
  return m;
}

inline MixedMesh cube_6_tets() {
  MixedMesh m;
  m.points = cube_points();
  const int ring[] = {1, 2, 3, 7, 4, 5};  // around the diagonal 0-6
  for (int k = 0; k < 6; ++k) m.cells.push_back(positive_tet(m.points, 0, ring[k], ring[(k + 1) % 6], 6));
  return m;
}

// A hex whose top face carries two tets: the quad 4-5-6-7 hangs against triangles 4-5-6 and 4-6-7.
inline MixedMesh hanging_quad() {
  MixedMesh m = cube_hex();
  m.points.push_back({0.5, 0.5, 2.0});
  m.cells.push_back(positive_tet(m.points, 4, 5, 6, 8));
  m.cells.push_back(positive_tet(m.points, 4, 6, 7, 8));
  return m;
}

// The box [0,x] x [0,y] x [0,z] added to `s` as a CAD program exports it: two outward triangles a face.
inline void add_box(hexdom::Surface& s, const hexdom::Point& lo, const hexdom::Point& hi) {
  const int b = static_cast<int>(s.points.size());
  for (int k = 0; k < 8; ++k) s.points.push_back({k & 1 ? hi[0] : lo[0], k & 2 ? hi[1] : lo[1], k & 4 ? hi[2] : lo[2]});
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    s.triangles.push_back({b + q[0], b + q[1], b + q[2]});
    s.triangles.push_back({b + q[0], b + q[2], b + q[3]});
  }
}
inline hexdom::Surface box(double x, double y, double z) {
  hexdom::Surface s;
  add_box(s, {0, 0, 0}, {x, y, z});
  return s;
}

// Two nested cubes, the outer [0,3]^3 and the inner [1,2]^3, both with outward triangles: a solid with a cavity once
// the inner one is turned inward.
inline hexdom::Surface nested_cubes() {
  hexdom::Surface s;
  add_box(s, {0, 0, 0}, {3, 3, 3});
  add_box(s, {1, 1, 1}, {2, 2, 2});
  return s;
}

// A closed cylinder of radius 1 and height 2 on the z axis: `around` segments, `rings` rows, caps fanned from the
// centre.
inline hexdom::Surface cylinder(int around, int rings) {
  hexdom::Surface s;
  const double pi = 3.14159265358979323846;
  for (int r = 0; r <= rings; ++r)
    for (int k = 0; k < around; ++k) {
      const double t = 2 * pi * k / around;
      s.points.push_back({std::cos(t), std::sin(t), 2.0 * r / rings});
    }
  const int centre = static_cast<int>(s.points.size());
  s.points.push_back({0, 0, 0});
  s.points.push_back({0, 0, 2});
  auto id = [&](int r, int k) { return r * around + (k % around); };
  for (int r = 0; r < rings; ++r)
    for (int k = 0; k < around; ++k) {
      s.triangles.push_back({id(r, k), id(r, k + 1), id(r + 1, k + 1)});
      s.triangles.push_back({id(r, k), id(r + 1, k + 1), id(r + 1, k)});
    }
  for (int k = 0; k < around; ++k) {
    s.triangles.push_back({centre, id(0, k + 1), id(0, k)});
    s.triangles.push_back({centre + 1, id(rings, k), id(rings, k + 1)});
  }
  return s;
}

// The unit sphere as an icosahedron split `levels` times (each triangle into four, the new points pushed onto the
// sphere): 20 * 4^levels triangles, no sharp edge, one closed patch.
inline hexdom::Surface icosphere(int levels) {
  hexdom::Surface s;
  const double t = (1 + std::sqrt(5.0)) / 2;
  for (const auto& p : std::vector<hexdom::Point>{{-1, t, 0},
                                                  {1, t, 0},
                                                  {-1, -t, 0},
                                                  {1, -t, 0},
                                                  {0, -1, t},
                                                  {0, 1, t},
                                                  {0, -1, -t},
                                                  {0, 1, -t},
                                                  {t, 0, -1},
                                                  {t, 0, 1},
                                                  {-t, 0, -1},
                                                  {-t, 0, 1}})
    s.points.push_back(hexdom::unit(p));
  s.triangles = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> middle;
    auto mid = [&](int a, int b) {
      const auto [it, fresh] =
          middle.emplace(std::make_pair(std::min(a, b), std::max(a, b)), static_cast<int>(s.points.size()));
      const hexdom::Point pa = s.points[a], pb = s.points[b];
      if (fresh) s.points.push_back(hexdom::unit({pa[0] + pb[0], pa[1] + pb[1], pa[2] + pb[2]}));
      return it->second;
    };
    std::vector<hexdom::Triangle> split;
    for (const auto& [a, b, c] : s.triangles) {
      const int ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      split.insert(split.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
    }
    s.triangles = std::move(split);
  }
  return s;
}

}  // namespace fixtures
