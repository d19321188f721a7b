// Gmsh MSH 4.1 writer, ASCII or binary: one volume entity per region, one surface entity per boundary patch,
// a physical group on each so that solvers can find them. MSH 2.2 is in write_msh22.cpp.
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <tuple>
#include <type_traits>

#include "hexdom/quality.hpp"
#include "mesh_formats.hpp"
#include "msh_writer.hpp"

namespace hexdom::detail {

int gmsh_type(CellType t) {
  constexpr int types[] = {4, 7, 6, 5};
  return types[static_cast<int>(t)];
}

bool write_msh(const MixedMesh& mesh, const std::string& path, const WriteOptions& options) {
  if (options.msh_version == MshVersion::v22) return write_msh22(mesh, path, options);
  std::ofstream out(path, std::ios::binary);
  if (!out) return false;
  MshWriter w(out, options.binary);
  const bool binary = options.binary;

  BoundingBox box;
  for (const Point& p : mesh.points) box.add(p);
  const Groups groups = groups_of(mesh);
  const std::set<int>&regions = groups.regions, &patches = groups.patches;
  write_preamble(w, "4.1", binary, groups);
  w.text("$Entities\n");
  w.size(0), w.size(0), w.size(patches.size()), w.size(regions.size());
  w.line();
  auto entity = [&](int tag, const std::set<int>* bounding) {
    w.integer(tag);
    for (int k = 0; k < 3; ++k) w.value(box.min[k]);
    for (int k = 0; k < 3; ++k) w.value(box.max[k]);
    w.size(1), w.integer(tag);
    w.size(bounding ? bounding->size() : 0);
    if (bounding)
      for (int b : *bounding) w.integer(tag_of(b));
    w.line();
  };
  for (int p : patches) entity(tag_of(p), nullptr);
  for (int r : regions) entity(tag_of(r), regions.size() == 1 ? &patches : nullptr);
  w.text(binary ? "\n$EndEntities\n$Nodes\n" : "$EndEntities\n$Nodes\n");

  // All nodes in one block, classified on the first volume: simple, and accepted by Gmsh and meshio.
  const std::size_t n = mesh.points.size();
  const int node_entity = regions.empty() ? 1 : tag_of(*regions.begin());
  w.size(n ? 1 : 0), w.size(n), w.size(n ? 1 : 0), w.size(n);
  w.line();
  if (n) {
    w.integer(3), w.integer(node_entity), w.integer(0), w.size(n);
    w.line();
    for (std::size_t i = 0; i < n; ++i) w.size(i + 1, '\n');
    for (const Point& p : mesh.points) {
      w.value(p[0]), w.value(p[1]), w.value(p[2], '\n');
    }
  }
  w.text(binary ? "\n$EndNodes\n$Elements\n" : "$EndNodes\n$Elements\n");

  const ElementBlocks blocks = element_blocks(mesh);
  const std::size_t total = mesh.boundary.size() + mesh.cells.size();
  w.size(blocks.size()), w.size(total), w.size(total ? 1 : 0), w.size(total);
  w.line();
  std::size_t tag = 1;
  for (const auto& [key, items] : blocks) {
    const auto [dim, ent, type] = key;
    w.integer(dim), w.integer(ent), w.integer(type), w.size(items.size());
    w.line();
    for (std::size_t i : items) {
      w.size(tag++);
      if (dim == 2) {
        const BoundaryFace& f = mesh.boundary[i];
        for (int k = 0; k < f.size; ++k) w.size(static_cast<std::size_t>(f.v[k]) + 1, k + 1 == f.size ? '\n' : ' ');
      } else {
        const Cell& c = mesh.cells[i];
        const int nn = node_count(c.type);
        for (int k = 0; k < nn; ++k) w.size(static_cast<std::size_t>(c.v[k]) + 1, k + 1 == nn ? '\n' : ' ');
      }
    }
  }
  w.text(binary ? "\n$EndElements\n" : "$EndElements\n");
  out.close();
  return static_cast<bool>(out);
}

}  // namespace hexdom::detail
