// CGNS writer (the CGNS library, Debian's libcgns-dev 3.4): one base, one unstructured zone; the cells in a section
// per type (HEXA_8, PENTA_6, PYRA_5, TETRA_4: Gmsh's node orders are the CGNS SIDS's for these, a prism's first
// triangle turning towards its second), the boundary faces after them in a TRI_3 and a QUAD_4 section, a boundary
// condition per boundary group over its faces (FaceCenter), and the volume groups as a cell-centred `region` field.
#include <cgnslib.h>

#include <map>
#include <string>
#include <vector>

#include "mesh_formats.hpp"

namespace hexdom::detail {

namespace {

struct Cgns {
  int file = -1;
  ~Cgns() {
    if (file >= 0) cg_close(file);
  }
};

// A group's name as CGNS takes it: at most 32 characters, no '/'.
std::string cgns_name(const GroupNames& names, int id, const char* prefix) {
  std::string s = group_name(names, id, prefix);
  for (char& c : s)
    if (c == '/') c = '_';
  if (s.size() > 32) s = s.substr(0, 32 - std::to_string(id).size() - 1) + "_" + std::to_string(id);
  return s;
}

}  // namespace

bool write_cgns(const MixedMesh& mesh, const std::string& path, const WriteOptions&) {
  Cgns f;
  int base = 0, zone = 0, index = 0;
  if (cg_open(path.c_str(), CG_MODE_WRITE, &f.file) != CG_OK) return false;
  if (cg_base_write(f.file, "hexdom", 3, 3, &base) != CG_OK) return false;
  // The coordinates are in the input's unit, which hexdom does not know: dimensional, unit unknown.
  if (cg_goto(f.file, base, "end") != CG_OK || cg_dataclass_write(CGNS_ENUMV(NormalizedByUnknownDimensional)) != CG_OK)
    return false;
  cgsize_t size[3] = {static_cast<cgsize_t>(mesh.points.size()), static_cast<cgsize_t>(mesh.cells.size()), 0};
  if (cg_zone_write(f.file, base, "mesh", size, CGNS_ENUMV(Unstructured), &zone) != CG_OK) return false;
  const char* axes[] = {"CoordinateX", "CoordinateY", "CoordinateZ"};
  for (int k = 0; k < 3; ++k) {
    std::vector<double> x(mesh.points.size());
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = mesh.points[i][k];
    if (cg_coord_write(f.file, base, zone, CGNS_ENUMV(RealDouble), axes[k], x.data(), &index) != CG_OK) return false;
  }
  // Cells by type, hexahedra first; elements are numbered across the sections from 1.
  cgsize_t next = 1;
  std::vector<int> region;
  const std::pair<CellType, CGNS_ENUMT(ElementType_t)> types[] = {{CellType::hex, CGNS_ENUMV(HEXA_8)},
                                                                  {CellType::prism, CGNS_ENUMV(PENTA_6)},
                                                                  {CellType::pyramid, CGNS_ENUMV(PYRA_5)},
                                                                  {CellType::tet, CGNS_ENUMV(TETRA_4)}};
  const char* names[] = {"hexahedra", "prisms", "pyramids", "tetrahedra"};
  for (int t = 0; t < 4; ++t) {
    std::vector<cgsize_t> nodes;
    const int n = node_count(types[t].first);
    for (const Cell& c : mesh.cells)
      if (c.type == types[t].first) {
        for (int k = 0; k < n; ++k) nodes.push_back(c.v[k] + 1);
        region.push_back(c.region);
      }
    if (nodes.empty()) continue;
    const cgsize_t count = static_cast<cgsize_t>(nodes.size()) / n;
    if (cg_section_write(f.file, base, zone, names[t], types[t].second, next, next + count - 1, 0, nodes.data(),
                         &index) != CG_OK)
      return false;
    next += count;
  }
  // The boundary faces, triangles then quads, each boundary group a boundary condition over its faces.
  std::map<int, std::vector<cgsize_t>> faces_of;
  for (int size : {3, 4}) {
    std::vector<cgsize_t> nodes;
    const cgsize_t first = next;
    for (const BoundaryFace& b : mesh.boundary) {
      if (b.size != size) continue;
      for (int k = 0; k < size; ++k) nodes.push_back(b.v[k] + 1);
      faces_of[b.patch].push_back(next++);
    }
    if (nodes.empty()) continue;
    if (cg_section_write(f.file, base, zone, size == 3 ? "boundary triangles" : "boundary quads",
                         size == 3 ? CGNS_ENUMV(TRI_3) : CGNS_ENUMV(QUAD_4), first, next - 1, 0, nodes.data(),
                         &index) != CG_OK)
      return false;
  }
  for (const auto& [patch, faces] : faces_of) {
    int bc = 0;
    const std::string name = cgns_name(mesh.patch_names, patch, "boundary");
    if (cg_boco_write(f.file, base, zone, name.c_str(), CGNS_ENUMV(BCTypeUserDefined), CGNS_ENUMV(PointList),
                      static_cast<cgsize_t>(faces.size()), faces.data(), &bc) != CG_OK ||
        cg_boco_gridlocation_write(f.file, base, zone, bc, CGNS_ENUMV(FaceCenter)) != CG_OK)
      return false;
  }
  // The volume groups: a cell-centred solution field, in the sections' order.
  int solution = 0, field = 0;
  std::vector<double> values(region.begin(), region.end());
  if (!values.empty() &&
      (cg_sol_write(f.file, base, zone, "groups", CGNS_ENUMV(CellCenter), &solution) != CG_OK ||
       cg_field_write(f.file, base, zone, solution, CGNS_ENUMV(RealDouble), "region", values.data(), &field) != CG_OK))
    return false;
  const int file = f.file;
  f.file = -1;
  return cg_close(file) == CG_OK;
}

}  // namespace hexdom::detail
