// Internal to src/io: what the .msh 4.1 and 2.2 writers share: values as ASCII or binary, the physical names, the
// elements in blocks.
#pragma once
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "hexdom/mixed_mesh.hpp"
#include "mesh_formats.hpp"

namespace hexdom::detail {

class MshWriter {
 public:
  MshWriter(std::ofstream& out, bool binary) : out_(out), binary_(binary) {}
  template <class T>
  void value(T v, char sep = ' ') {
    if (binary_) {
      out_.write(reinterpret_cast<const char*>(&v), sizeof v);
    } else {
      if constexpr (std::is_floating_point_v<T>) {
        out_ << exact_number(v);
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

// Entity and physical tags must be positive: region r is volume r + 1, patch p is surface p + 1.
inline int tag_of(int id) { return id + 1; }

// The regions of the cells and the patches of the boundary faces, with their names.
struct Groups {
  std::set<int> regions, patches;
  const GroupNames* region_names = nullptr;
  const GroupNames* patch_names = nullptr;
};
inline Groups groups_of(const MixedMesh& mesh) {
  Groups g;
  for (const Cell& c : mesh.cells) g.regions.insert(c.region);
  for (const BoundaryFace& f : mesh.boundary) g.patches.insert(f.patch);
  g.region_names = &mesh.region_names;
  g.patch_names = &mesh.patch_names;
  return g;
}

// A group's name as a .msh quoted string holds it: on one line, without quotes.
inline std::string msh_name(const GroupNames* names, int id, const std::string& prefix) {
  std::string s = group_name(names ? *names : GroupNames{}, id, prefix);
  for (char& c : s)
    if (c == '"' || c == '\n' || c == '\r') c = '_';
  return s;
}

// $MeshFormat (`version`, and in binary the integer 1 that shows the byte order), then $PhysicalNames: each
// patch's and region's name (boundary_<p> and region_<r> for those without one).
inline void write_preamble(MshWriter& w, const std::string& version, bool binary, const Groups& g) {
  w.text("$MeshFormat\n" + version + (binary ? " 1 8\n" : " 0 8\n"));
  if (binary) {
    w.integer(1);
    w.text("\n");
  }
  std::string s = "$EndMeshFormat\n$PhysicalNames\n" + std::to_string(g.regions.size() + g.patches.size()) + "\n";
  for (int p : g.patches)
    s += "2 " + std::to_string(tag_of(p)) + " \"" + msh_name(g.patch_names, p, "boundary") + "\"\n";
  for (int r : g.regions)
    s += "3 " + std::to_string(tag_of(r)) + " \"" + msh_name(g.region_names, r, "region") + "\"\n";
  w.text(s + "$EndPhysicalNames\n");
}

// (dim, entity tag, Gmsh type) -> the indices of the boundary faces (dim 2) or cells (dim 3), in a fixed order so
// that the output is reproducible.
using ElementBlocks = std::map<std::tuple<int, int, int>, std::vector<std::size_t>>;
inline ElementBlocks element_blocks(const MixedMesh& mesh) {
  ElementBlocks blocks;
  for (std::size_t i = 0; i < mesh.boundary.size(); ++i)
    blocks[{2, tag_of(mesh.boundary[i].patch), mesh.boundary[i].size == 3 ? 2 : 3}].push_back(i);
  for (std::size_t i = 0; i < mesh.cells.size(); ++i)
    blocks[{3, tag_of(mesh.cells[i].region), gmsh_type(mesh.cells[i].type)}].push_back(i);
  return blocks;
}

}  // namespace hexdom::detail
