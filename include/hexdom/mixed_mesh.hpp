// A hex-dominant volume mesh: points, cells of four kinds, and the boundary faces with their patch id (and, in a mesh
// of several solids, the faces two solids share, each once, as groups of their own).
// Node order of every cell is Gmsh's (docs/file-formats.md); a cell with positive orientation has positive volume.
// Writers convert to other orders (VTK's wedge is the mirror of Gmsh's prism).
#pragma once
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "hexdom/geometry.hpp"
#include "hexdom/groups.hpp"

namespace hexdom {

enum class CellType : std::uint8_t { tet = 0, pyramid = 1, prism = 2, hex = 3 };
constexpr int cell_type_count = 4;

constexpr int node_count(CellType t) {
  constexpr int n[] = {4, 5, 6, 8};
  return n[static_cast<int>(t)];
}
std::string_view cell_type_name(CellType t);

struct Cell {
  CellType type = CellType::tet;
  std::array<int, 8> v{-1, -1, -1, -1, -1, -1, -1, -1};  // first node_count(type) are used
  int region = 0;
};

struct BoundaryFace {
  std::uint8_t size = 3;  // 3 or 4
  std::array<int, 4> v{-1, -1, -1, -1};
  int patch = 0;
};

struct MixedMesh {
  std::vector<Point> points;
  std::vector<Cell> cells;
  std::vector<BoundaryFace> boundary;
  GroupNames patch_names, region_names;  // names of some of the patches and regions
};

// Topology of the reference cells in Gmsh order: faces listed with outward orientation (counter-clockwise seen from
// outside) and, for the scaled Jacobian, each corner with its three neighbours in right-handed order.
struct LocalFace {
  int size;
  std::array<int, 4> v;
};
struct CellTopology {
  int faces;
  std::array<LocalFace, 6> face;
  int corners;                               // corners at which the Jacobian is sampled (a pyramid's apex is not)
  std::array<std::array<int, 4>, 8> corner;  // corner[i] = {vertex, n1, n2, n3}
  double jacobian_scale;                     // makes the ideal element's scaled Jacobian 1
};
const CellTopology& topology(CellType t);

}  // namespace hexdom
