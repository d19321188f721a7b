// The CGNS output read back through the CGNS library and judged by its own checker (cgnscheck, Debian's
// cgns-convert): one zone, a section per cell type with the right counts, every cell positive in the SIDS node
// order, the volume the mesh has, a boundary condition per boundary group.
#include <cgnslib.h>
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <map>
#include <vector>

#include "cli_runner.hpp"
#include "fixtures.hpp"
#include "hexdom/io.hpp"
#include "hexdom/pipeline.hpp"

using namespace hexdom;
namespace fs = std::filesystem;

namespace {

// Each linear CGNS element split into tetrahedra in the SIDS node order (the order of CGNS's own element test,
// src/tests/elemtest.c: a prism's first triangle turns towards its second), for its volume.
const std::map<CGNS_ENUMT(ElementType_t), std::vector<std::array<int, 4>>>& sids_splits() {
  static const std::map<CGNS_ENUMT(ElementType_t), std::vector<std::array<int, 4>>> splits{
      {CGNS_ENUMV(TETRA_4), {{0, 1, 2, 3}}},
      {CGNS_ENUMV(PYRA_5), {{0, 1, 2, 4}, {0, 2, 3, 4}}},
      {CGNS_ENUMV(PENTA_6), {{0, 1, 2, 3}, {1, 2, 3, 4}, {2, 3, 4, 5}}},
      {CGNS_ENUMV(HEXA_8), {{0, 1, 3, 4}, {1, 2, 3, 6}, {1, 6, 3, 4}, {1, 5, 6, 4}, {3, 6, 7, 4}}}};
  return splits;
}

// The corners of each element in the SIDS node order, as (corner, three neighbours right-handed): all positive when
// the element is positive in that order (the pyramid's apex, with four edges, left out). A split into tetrahedra is
// not a test: a valid cell with a folded quad face can have one of a split's tets negative.
const std::map<CGNS_ENUMT(ElementType_t), std::vector<std::array<int, 4>>>& sids_corners() {
  static const std::map<CGNS_ENUMT(ElementType_t), std::vector<std::array<int, 4>>> corners{
      {CGNS_ENUMV(TETRA_4), {{0, 1, 2, 3}}},
      {CGNS_ENUMV(PYRA_5), {{0, 1, 3, 4}, {1, 2, 0, 4}, {2, 3, 1, 4}, {3, 0, 2, 4}}},
      {CGNS_ENUMV(PENTA_6), {{0, 1, 2, 3}, {1, 2, 0, 4}, {2, 0, 1, 5}, {3, 5, 4, 0}, {4, 3, 5, 1}, {5, 4, 3, 2}}},
      {CGNS_ENUMV(HEXA_8),
       {{0, 1, 3, 4},
        {1, 2, 0, 5},
        {2, 3, 1, 6},
        {3, 0, 2, 7},
        {4, 7, 5, 0},
        {5, 4, 6, 1},
        {6, 5, 7, 2},
        {7, 6, 4, 3}}}};
  return corners;
}

double signed_volume(const std::vector<std::array<double, 3>>& p, const std::array<int, 4>& t, const cgsize_t* nodes) {
  const auto& a = p[nodes[t[0]] - 1];
  std::array<std::array<double, 3>, 3> e{};
  for (int k = 0; k < 3; ++k)
    for (int d = 0; d < 3; ++d) e[k][d] = p[nodes[t[k + 1]] - 1][d] - a[d];
  return (e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) - e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
          e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0])) /
         6;
}

}  // namespace

TEST(MeshIO, CgnsReadsBackThroughTheCgnsLibrary) {
  MeshOptions o;
  o.size = 0.15;
  const MeshResult r = mesh(read_surface(fixtures::data("paper/cube_hemisphere_h0.05.stl")), o);
  ASSERT_GT(r.stats.by_type[static_cast<int>(CellType::prism)].count, 0u);
  const fs::path path = fs::temp_directory_path() / ("hexdom_cgns_" + std::to_string(::getpid()) + ".cgns");
  write_mesh(r.mesh, path.string());

  const CommandResult check = run_command("cgnscheck " + path.string());
  EXPECT_EQ(check.code, 0) << check.out;
  EXPECT_EQ(check.out.find("ERROR"), std::string::npos) << check.out;

  int file = 0;
  ASSERT_EQ(cg_open(path.c_str(), CG_MODE_READ, &file), CG_OK);
  int zones = 0;
  ASSERT_EQ(cg_nzones(file, 1, &zones), CG_OK);
  ASSERT_EQ(zones, 1);
  char name[33];
  cgsize_t size[3];
  ASSERT_EQ(cg_zone_read(file, 1, 1, name, size), CG_OK);
  EXPECT_EQ(static_cast<std::size_t>(size[0]), r.mesh.points.size());
  EXPECT_EQ(static_cast<std::size_t>(size[1]), r.mesh.cells.size());
  std::vector<std::array<double, 3>> p(static_cast<std::size_t>(size[0]));
  const char* axes[] = {"CoordinateX", "CoordinateY", "CoordinateZ"};
  for (int k = 0; k < 3; ++k) {
    std::vector<double> x(p.size());
    cgsize_t lo = 1, hi = size[0];
    ASSERT_EQ(cg_coord_read(file, 1, 1, axes[k], CGNS_ENUMV(RealDouble), &lo, &hi, x.data()), CG_OK);
    for (std::size_t i = 0; i < p.size(); ++i) p[i][k] = x[i];
  }
  int sections = 0;
  ASSERT_EQ(cg_nsections(file, 1, 1, &sections), CG_OK);
  std::map<CGNS_ENUMT(ElementType_t), std::size_t> count;
  double volume = 0;
  std::size_t negative = 0;
  for (int s = 1; s <= sections; ++s) {
    CGNS_ENUMT(ElementType_t) type;
    cgsize_t start = 0, end = 0, data = 0;
    int boundary = 0, parents = 0;
    ASSERT_EQ(cg_section_read(file, 1, 1, s, name, &type, &start, &end, &boundary, &parents), CG_OK);
    ASSERT_EQ(cg_ElementDataSize(file, 1, 1, s, &data), CG_OK);
    std::vector<cgsize_t> nodes(static_cast<std::size_t>(data));
    ASSERT_EQ(cg_elements_read(file, 1, 1, s, nodes.data(), nullptr), CG_OK);
    count[type] += static_cast<std::size_t>(end - start + 1);
    const auto split = sids_splits().find(type);
    if (split == sids_splits().end()) continue;  // the boundary faces
    int n = 0;
    ASSERT_EQ(cg_npe(type, &n), CG_OK);
    for (std::size_t e = 0; e + n <= nodes.size(); e += n) {
      for (const auto& t : split->second) volume += signed_volume(p, t, nodes.data() + e);
      for (const auto& c : sids_corners().at(type)) negative += signed_volume(p, c, nodes.data() + e) <= 0;
    }
  }
  EXPECT_EQ(count[CGNS_ENUMV(HEXA_8)], r.stats.by_type[static_cast<int>(CellType::hex)].count);
  EXPECT_EQ(count[CGNS_ENUMV(PENTA_6)], r.stats.by_type[static_cast<int>(CellType::prism)].count);
  EXPECT_EQ(count[CGNS_ENUMV(PYRA_5)], r.stats.by_type[static_cast<int>(CellType::pyramid)].count);
  EXPECT_EQ(count[CGNS_ENUMV(TETRA_4)], r.stats.by_type[static_cast<int>(CellType::tet)].count);
  EXPECT_EQ(count[CGNS_ENUMV(TRI_3)], r.stats.boundary_triangles);
  EXPECT_EQ(count[CGNS_ENUMV(QUAD_4)], r.stats.boundary_quads);
  EXPECT_EQ(negative, 0u);
  // Folded quad faces (up to --max-warp) make a cell's volume depend on the diagonals of its split: close, not equal.
  EXPECT_NEAR(volume, r.stats.volume, 2e-3 * r.stats.volume);
  // A boundary condition per boundary group, over that group's faces.
  std::map<int, std::size_t> faces;
  for (const BoundaryFace& f : r.mesh.boundary) faces[f.patch]++;
  int bocos = 0;
  ASSERT_EQ(cg_nbocos(file, 1, 1, &bocos), CG_OK);
  EXPECT_EQ(static_cast<std::size_t>(bocos), faces.size());
  std::size_t listed = 0;
  for (int b = 1; b <= bocos; ++b) {
    CGNS_ENUMT(BCType_t) bc;
    CGNS_ENUMT(PointSetType_t) set;
    CGNS_ENUMT(DataType_t) normal_type;
    cgsize_t points = 0, normal_list = 0;
    int normal_index = 0, datasets = 0;
    ASSERT_EQ(
        cg_boco_info(file, 1, 1, b, name, &bc, &set, &points, &normal_index, &normal_list, &normal_type, &datasets),
        CG_OK);
    std::size_t expected = 0;
    for (const auto& [id, n] : faces)
      if (group_name(r.mesh.patch_names, id, "boundary") == name) expected = n;
    EXPECT_EQ(static_cast<std::size_t>(points), expected) << name;
    listed += static_cast<std::size_t>(points);
  }
  EXPECT_EQ(listed, r.mesh.boundary.size());
  cg_close(file);
  fs::remove(path);
}
