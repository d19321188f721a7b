// Internal to src/io: the Gmsh element types hexdom understands and the raw content of a .msh file.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "hexdom/geometry.hpp"

namespace hexdom::msh {

enum ElementType : int {
  line = 1,
  triangle = 2,
  quad = 3,
  tet = 4,
  hex = 5,
  prism = 6,
  pyramid = 7,
  point = 15,
  trihedron = 135
};

// Number of nodes of a Gmsh element type, 0 when unknown (then a binary file cannot be skipped through).
int nodes_of(int type);
// Number of corner (linear) nodes, which come first in Gmsh's order for every higher-order element.
int corners_of(int type);
int dimension_of(int type);

struct Content {
  std::vector<Point> nodes;
  std::vector<int> type;       // per element
  std::vector<int> physical;   // first physical tag of the element's entity (2.2: of the element), 0 if none
  std::vector<int> entity;     // elementary entity tag
  std::vector<int> offset{0};  // element e's corner nodes are corners[offset[e] .. offset[e+1])
  std::vector<int> corners;    // dense node indices
  // $PhysicalNames: (dimension, physical tag) -> name.
  std::map<std::pair<int, int>, std::string> physical_names;
  // $NodeData views by name: the first component per dense node index, NaN where the view gives none.
  std::map<std::string, std::vector<double>> node_data;
};

// Reads MSH 2.2 or 4.1, ASCII or binary. Throws Error(unreadable_input) with the path and the problem; a file
// without $Elements too when `elements` is true.
Content read(const std::string& path, bool elements = true);

}  // namespace hexdom::msh
