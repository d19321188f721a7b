#include "hexdom/mixed_mesh.hpp"

#include <cmath>

namespace hexdom {

std::string_view cell_type_name(CellType t) {
  constexpr std::string_view names[] = {"tetrahedron", "pyramid", "prism", "hexahedron"};
  return names[static_cast<int>(t)];
}

namespace {
// The corner triples were checked by hand on the reference cells (all give det > 0) and are checked again by the
// quality tests on unit elements.
const CellTopology tet_topology{4,
                                {{{3, {0, 2, 1, -1}}, {3, {0, 1, 3, -1}}, {3, {0, 3, 2, -1}}, {3, {1, 2, 3, -1}}}},
                                4,
                                {{{0, 1, 2, 3}, {1, 2, 0, 3}, {2, 0, 1, 3}, {3, 0, 2, 1}}},
                                std::sqrt(2.0)};
const CellTopology pyramid_topology{
    5,
    {{{4, {0, 3, 2, 1}}, {3, {0, 1, 4, -1}}, {3, {1, 2, 4, -1}}, {3, {2, 3, 4, -1}}, {3, {3, 0, 4, -1}}}},
    4,
    {{{0, 1, 3, 4}, {1, 2, 0, 4}, {2, 3, 1, 4}, {3, 0, 2, 4}}},
    std::sqrt(2.0)};
const CellTopology prism_topology{
    5,
    {{{3, {0, 2, 1, -1}}, {3, {3, 4, 5, -1}}, {4, {0, 1, 4, 3}}, {4, {1, 2, 5, 4}}, {4, {2, 0, 3, 5}}}},
    6,
    {{{0, 1, 2, 3}, {1, 2, 0, 4}, {2, 0, 1, 5}, {3, 5, 4, 0}, {4, 3, 5, 1}, {5, 4, 3, 2}}},
    2.0 / std::sqrt(3.0)};
const CellTopology hex_topology{
    6,
    {{{4, {0, 3, 2, 1}},
      {4, {4, 5, 6, 7}},
      {4, {0, 1, 5, 4}},
      {4, {1, 2, 6, 5}},
      {4, {2, 3, 7, 6}},
      {4, {3, 0, 4, 7}}}},
    8,
    {{{0, 1, 3, 4}, {1, 2, 0, 5}, {2, 3, 1, 6}, {3, 0, 2, 7}, {4, 7, 5, 0}, {5, 4, 6, 1}, {6, 5, 7, 2}, {7, 6, 4, 3}}},
    1.0};
}  // namespace

const CellTopology& topology(CellType t) {
  static const CellTopology* table[] = {&tet_topology, &pyramid_topology, &prism_topology, &hex_topology};
  return *table[static_cast<int>(t)];
}

}  // namespace hexdom
