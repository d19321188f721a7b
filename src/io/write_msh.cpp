// Gmsh MSH 4.1 writer, ASCII or binary: one volume entity per region, one surface entity per boundary patch,
// a physical group on each so that solvers can find them.
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <tuple>
#include <type_traits>

#include "hexdom/quality.hpp"
#include "mesh_formats.hpp"

namespace hexdom::detail {

int gmsh_type(CellType t) {
  constexpr int types[] = {4, 7, 6, 5};
  return types[static_cast<int>(t)];
}

namespace {

class MshWriter {
 public:
  MshWriter(std::ofstream& out, bool binary) : out_(out), binary_(binary) {}
  template <class T>
  void value(T v, char sep = ' ') {
    if (binary_) {
      out_.write(reinterpret_cast<const char*>(&v), sizeof v);
    } else {
      if constexpr (std::is_floating_point_v<T>) {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%.17g", v);
        out_ << buffer;
      } else {
        out_ << v;
      }
      out_ << sep;
    }
  }
  void size(std::size_t v, char sep = ' ') { binary_ ? value<std::uint64_t>(v) : value<std::size_t>(v, sep); }
  void integer(int v, char sep = ' ') { value<int>(v, sep); }
  void line() {
    if (!binary_) out_ << '\n';
  }
  void text(const std::string& s) { out_ << s; }

 private:
  std::ofstream& out_;
  bool binary_;
};

}  // namespace

bool write_msh(const MixedMesh& mesh, const std::string& path, const WriteOptions& options) {
  std::ofstream out(path, std::ios::binary);
  if (!out) return false;
  MshWriter w(out, options.binary);
  const bool binary = options.binary;

  BoundingBox box;
  for (const Point& p : mesh.points) box.add(p);
  std::set<int> regions, patches;
  for (const Cell& c : mesh.cells) regions.insert(c.region);
  for (const BoundaryFace& f : mesh.boundary) patches.insert(f.patch);
  // Entity tags must be positive: region r becomes volume r+1, patch p becomes surface p+1 (also the physical tags).
  auto tag_of = [](int id) { return id + 1; };

  w.text(binary ? "$MeshFormat\n4.1 1 8\n" : "$MeshFormat\n4.1 0 8\n");
  if (binary) {
    w.integer(1);
    w.text("\n");
  }
  w.text("$EndMeshFormat\n$PhysicalNames\n" + std::to_string(regions.size() + patches.size()) + "\n");
  for (int p : patches) w.text("2 " + std::to_string(tag_of(p)) + " \"boundary_" + std::to_string(p) + "\"\n");
  for (int r : regions) w.text("3 " + std::to_string(tag_of(r)) + " \"region_" + std::to_string(r) + "\"\n");
  w.text("$EndPhysicalNames\n$Entities\n");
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

  // Blocks: (dim, entity, gmsh type) -> element indices, in a fixed order so that output is reproducible.
  std::map<std::tuple<int, int, int>, std::vector<std::size_t>> blocks;
  for (std::size_t i = 0; i < mesh.boundary.size(); ++i)
    blocks[{2, tag_of(mesh.boundary[i].patch), mesh.boundary[i].size == 3 ? 2 : 3}].push_back(i);
  for (std::size_t i = 0; i < mesh.cells.size(); ++i)
    blocks[{3, tag_of(mesh.cells[i].region), gmsh_type(mesh.cells[i].type)}].push_back(i);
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
