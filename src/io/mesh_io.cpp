// read_mesh / write_mesh: dispatch on the format, Gmsh .msh content turned into a MixedMesh.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "hexdom/atomic_file.hpp"
#include "hexdom/error.hpp"
#include "hexdom/io.hpp"
#include "mesh_formats.hpp"
#include "msh_format.hpp"

namespace hexdom {

namespace {

MixedMesh from_msh(const msh::Content& c, MeshReadInfo& info) {
  MixedMesh mesh;
  mesh.points = c.nodes;
  for (std::size_t e = 0; e < c.type.size(); ++e) {
    const int* v = c.corners.data() + c.offset[e];
    const int n = c.offset[e + 1] - c.offset[e];
    const int id = c.physical[e] != 0 ? c.physical[e] : c.entity[e];
    // Gmsh writes linear and higher-order elements with the corner nodes first; only the corners are kept.
    const int base = [&] {
      switch (c.type[e]) {
        case 4:
        case 11:
          return 4;
        case 5:
        case 12:
        case 17:
          return 5;
        case 6:
        case 13:
        case 18:
          return 6;
        case 7:
        case 14:
        case 19:
          return 7;
        default:
          return c.type[e];
      }
    }();
    Cell cell;
    switch (base) {
      case msh::tet:
        cell.type = CellType::tet;
        break;
      case msh::pyramid:
        cell.type = CellType::pyramid;
        break;
      case msh::prism:
        cell.type = CellType::prism;
        break;
      case msh::hex:
        cell.type = CellType::hex;
        break;
      case msh::trihedron:
        ++info.trihedra;
        continue;
      default:
        if (msh::dimension_of(c.type[e]) == 2) {
          BoundaryFace f;
          f.size = static_cast<std::uint8_t>(n);
          for (int k = 0; k < n; ++k) f.v[k] = v[k];
          f.patch = id;
          mesh.boundary.push_back(f);
        } else {
          ++info.ignored_elements;
        }
        continue;
    }
    for (int k = 0; k < n; ++k) cell.v[k] = v[k];
    // Gmsh's physical tags are positive; our regions count from 0 (the writer adds 1 back).
    cell.region = id > 0 ? id - 1 : 0;
    mesh.cells.push_back(cell);
  }
  for (BoundaryFace& f : mesh.boundary) f.patch = f.patch > 0 ? f.patch - 1 : 0;
  for (const auto& [key, name] : c.physical_names)
    if (key.first >= 2) (key.first == 3 ? mesh.region_names : mesh.patch_names)[key.second - 1] = name;
  return mesh;
}

}  // namespace

MixedMesh read_mesh(const std::string& path, MeshReadInfo* info) {
  MeshReadInfo local;
  MeshReadInfo& i = info ? *info : local;
  switch (detect_format(path)) {
    case FileFormat::msh:
      return from_msh(msh::read(path), i);
    case FileFormat::vtu:
      return detail::read_vtu(path, i);
    default:
      throw Error(ExitCode::unreadable_input, path + ": not a volume mesh (hexdom reads .msh 2.2/4.1 and .vtu)");
  }
}

void write_surface(const Surface& surface, const std::string& path, const std::vector<PointArray>& point_data,
                   const std::vector<CellArray>& cell_data) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (ext == ".msh") {
    MixedMesh m;
    m.points = surface.points;
    for (std::size_t t = 0; t < surface.triangles.size(); ++t)
      m.boundary.push_back({3,
                            {surface.triangles[t][0], surface.triangles[t][1], surface.triangles[t][2], -1},
                            surface.patch.empty() ? 0 : surface.patch[t]});
    m.patch_names = surface.patch_names;
    write_mesh(m, path);
    return;
  }
  if (ext == ".stl" || ext == ".obj" || ext == ".off" || ext == ".ply") {
    write_atomically(path, [&](const std::string& tmp) { return detail::write_soup(surface, tmp, ext); });
    return;
  }
  if (ext != ".vtu")
    throw Error(ExitCode::usage,
                path + ": unknown surface output format '" + ext + "' (use .vtu, .msh, .stl, .obj, .off or .ply)");
  write_atomically(
      path, [&](const std::string& tmp) { return detail::write_surface_vtu(surface, tmp, point_data, cell_data); });
}

void write_mesh(const MixedMesh& mesh, const std::string& path, const WriteOptions& options) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  const std::vector<std::string>& known = mesh_output_extensions();
  if (std::find(known.begin(), known.end(), ext) == known.end())
    throw Error(ExitCode::usage, path + ": unknown output format '" + ext + "' (use .vtu, .msh, .inp or .cgns)");
  write_atomically(path, [&](const std::string& tmp) {
    return ext == ".vtu"    ? detail::write_vtu(mesh, tmp, options)
           : ext == ".inp"  ? detail::write_inp(mesh, tmp, options)
           : ext == ".cgns" ? detail::write_cgns(mesh, tmp, options)
                            : detail::write_msh(mesh, tmp, options);
  });
}

SizeSamples read_size_field(const std::string& path) {
  SizeSamples out;
  switch (detect_format(path)) {
    case FileFormat::msh: {
      msh::Content c = msh::read(path, false);
      out.points = std::move(c.nodes);
      const auto it = c.node_data.find("size");
      if (it != c.node_data.end()) out.size = std::move(it->second);
      break;
    }
    case FileFormat::vtu:
      out.size = detail::read_vtu_point_array(path, "size", out.points);
      break;
    default:
      throw Error(ExitCode::unreadable_input, path + ": a size field is read from .msh ($NodeData \"size\") or .vtu");
  }
  if (out.size.empty() || out.points.empty())
    throw Error(ExitCode::unreadable_input, path + ": no point data named \"size\" (the size field)");
  for (std::size_t i = 0; i < out.size.size(); ++i) {
    if (!(out.size[i] > 0) || !std::isfinite(out.size[i])) {
      char text[64];
      std::snprintf(text, sizeof text, "%.6g", out.size[i]);
      throw Error(ExitCode::unreadable_input, path + ": size " + text + " at point " + std::to_string(i) +
                                                  " (sizes must be positive and finite, at every point)");
    }
    for (double x : out.points[i])
      if (!std::isfinite(x)) throw Error(ExitCode::unreadable_input, path + ": a point with a non-finite coordinate");
  }
  return out;
}

}  // namespace hexdom
