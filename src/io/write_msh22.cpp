// Gmsh MSH 2.2 writer, ASCII or binary, for the tools that read no 4.1: every element with its physical group (the
// region or the boundary patch, named as in 4.1) and its elementary entity (the same number).
#include "msh_writer.hpp"

namespace hexdom::detail {

bool write_msh22(const MixedMesh& mesh, const std::string& path, const WriteOptions& options) {
  std::ofstream out(path, std::ios::binary);
  if (!out) return false;
  const bool binary = options.binary;
  MshWriter w(out, binary);
  write_preamble(w, "2.2", binary, groups_of(mesh));
  w.text("$Nodes\n" + std::to_string(mesh.points.size()) + "\n");
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    w.integer(static_cast<int>(i + 1));
    w.value(mesh.points[i][0]), w.value(mesh.points[i][1]), w.value(mesh.points[i][2], '\n');
  }
  w.text(binary ? "\n$EndNodes\n$Elements\n" : "$EndNodes\n$Elements\n");
  w.text(std::to_string(mesh.boundary.size() + mesh.cells.size()) + "\n");
  // Binary 2.2 writes a header (type, count, tags) before each run of one type: one run per block.
  int tag = 1;
  for (const auto& [key, items] : element_blocks(mesh)) {
    const auto [dim, entity, type] = key;
    if (binary) w.integer(type), w.integer(static_cast<int>(items.size())), w.integer(2);
    for (std::size_t i : items) {
      const int n = dim == 2 ? mesh.boundary[i].size : node_count(mesh.cells[i].type);
      const int* v = dim == 2 ? mesh.boundary[i].v.data() : mesh.cells[i].v.data();
      w.integer(tag++);
      if (!binary) w.integer(type), w.integer(2);
      w.integer(entity), w.integer(entity);
      for (int k = 0; k < n; ++k) w.integer(v[k] + 1, k + 1 == n ? '\n' : ' ');
    }
  }
  w.text(binary ? "\n$EndElements\n" : "$EndElements\n");
  out.close();
  return static_cast<bool>(out);
}

}  // namespace hexdom::detail
