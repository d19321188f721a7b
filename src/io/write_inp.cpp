// Abaqus .inp writer: nodes, elements by type (C3D8, C3D6, C3D5, C3D4, in Gmsh's node order, which is Abaqus's for
// these four), an element set per region (`region_<r>`) and an element-based surface per boundary patch
// (`boundary_<p>`: each boundary face as its cell and the Abaqus face label S1..S6). Every cell type is written,
// pyramids included.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "mesh_formats.hpp"

namespace hexdom::detail {

namespace {

// Abaqus's faces of each element in its local node numbers (0-based here), S1 first; for C3D5 the base, then the
// four sides from node 1's.
const std::vector<std::vector<int>>& abaqus_faces(CellType t) {
  static const std::vector<std::vector<int>> tet{{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}};
  static const std::vector<std::vector<int>> pyramid{{0, 1, 2, 3}, {0, 4, 1}, {1, 4, 2}, {2, 4, 3}, {3, 4, 0}};
  static const std::vector<std::vector<int>> prism{{0, 1, 2}, {5, 4, 3}, {0, 1, 4, 3}, {1, 2, 5, 4}, {3, 5, 2, 0}};
  static const std::vector<std::vector<int>> hex{{0, 1, 2, 3}, {4, 7, 6, 5}, {0, 4, 5, 1},
                                                 {1, 5, 6, 2}, {2, 6, 7, 3}, {3, 7, 4, 0}};
  switch (t) {
    case CellType::tet:
      return tet;
    case CellType::pyramid:
      return pyramid;
    case CellType::prism:
      return prism;
    default:
      return hex;
  }
}

const char* abaqus_type(CellType t) {
  constexpr const char* names[] = {"C3D4", "C3D5", "C3D6", "C3D8"};
  return names[static_cast<int>(t)];
}

using FaceKey = std::array<int, 4>;
FaceKey key_of(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  FaceKey k{-1, -1, -1, -1};
  std::copy(v.begin(), v.end(), k.begin());
  return k;
}

// A group's name as an Abaqus label: letters, digits and underscores, starting with a letter, at most 80
// characters; the group's id is appended when the name had to change, so two names cannot become one.
std::string inp_name(const GroupNames& names, int id, const std::string& prefix) {
  const std::string given = group_name(names, id, prefix);
  std::string s = given.substr(0, 70);
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  if (!std::isalpha(static_cast<unsigned char>(s[0]))) s = "g" + s;
  return s == given ? s : s + "_" + std::to_string(id);
}

}  // namespace

bool write_inp(const MixedMesh& mesh, const std::string& path, const WriteOptions&) {
  std::ofstream out(path, std::ios::binary);
  if (!out) return false;
  out << "*HEADING\nhexdom mesh: " << mesh.points.size() << " nodes, " << mesh.cells.size() << " elements\n*NODE\n";
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    out << i + 1 << ", " << exact_number(mesh.points[i][0]) << ", " << exact_number(mesh.points[i][1]) << ", "
        << exact_number(mesh.points[i][2]) << "\n";
  // Elements by (region, type), numbered in that order: one *ELEMENT block each, its ELSET the region's.
  std::map<std::pair<int, int>, std::vector<std::size_t>> blocks;
  for (std::size_t c = 0; c < mesh.cells.size(); ++c)
    blocks[{mesh.cells[c].region, static_cast<int>(mesh.cells[c].type)}].push_back(c);
  std::vector<std::size_t> number_of(mesh.cells.size());
  std::size_t next = 1;
  for (const auto& [key, cells] : blocks) {
    const auto type = static_cast<CellType>(key.second);
    out << "*ELEMENT, TYPE=" << abaqus_type(type) << ", ELSET=" << inp_name(mesh.region_names, key.first, "region")
        << "\n";
    for (std::size_t c : cells) {
      number_of[c] = next++;
      out << number_of[c];
      for (int k = 0; k < node_count(type); ++k) out << ", " << mesh.cells[c].v[k] + 1;
      out << "\n";
    }
  }
  // Each boundary face found as a face of its cell, by its vertices; a surface per patch. A face two solids share
  // is taken on the first cell that has it: a surface of one side.
  std::map<FaceKey, int> patch_of;
  for (const BoundaryFace& f : mesh.boundary) patch_of[key_of({f.v.begin(), f.v.begin() + f.size})] = f.patch;
  std::map<int, std::vector<std::pair<std::size_t, int>>> surfaces;  // patch -> (element, face label)
  for (std::size_t c = 0; c < mesh.cells.size() && !patch_of.empty(); ++c) {
    const std::vector<std::vector<int>>& faces = abaqus_faces(mesh.cells[c].type);
    for (std::size_t k = 0; k < faces.size(); ++k) {
      std::vector<int> v;
      for (int local : faces[k]) v.push_back(mesh.cells[c].v[local]);
      const auto it = patch_of.find(key_of(v));
      if (it == patch_of.end()) continue;
      surfaces[it->second].push_back({number_of[c], static_cast<int>(k) + 1});
      patch_of.erase(it);
    }
  }
  for (auto& [patch, faces] : surfaces) {
    std::sort(faces.begin(), faces.end());
    out << "*SURFACE, TYPE=ELEMENT, NAME=" << inp_name(mesh.patch_names, patch, "boundary") << "\n";
    for (const auto& [element, label] : faces) out << element << ", S" << label << "\n";
  }
  out.close();
  return static_cast<bool>(out);
}

}  // namespace hexdom::detail
