#include "hexdom/tet_mesh.hpp"

namespace hexdom {

MixedMesh to_mixed_mesh(const TetMesh& t) {
  MixedMesh m;
  m.points = t.points;
  m.cells.reserve(t.tets.size());
  for (const Tet& tet : t.tets) {
    Cell c;
    c.type = CellType::tet;
    std::copy(tet.begin(), tet.end(), c.v.begin());
    m.cells.push_back(c);
  }
  m.boundary.reserve(t.boundary.size());
  for (std::size_t f = 0; f < t.boundary.size(); ++f)
    m.boundary.push_back({3, {t.boundary[f][0], t.boundary[f][1], t.boundary[f][2], -1},
                          f < t.boundary_patch.size() ? t.boundary_patch[f] : 0});
  return m;
}

}  // namespace hexdom
