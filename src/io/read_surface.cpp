// Surface readers: ours for STL, OBJ, OFF and PLY (src/io/read_*.cpp) and for Gmsh .msh; format detection.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "hexdom/cad.hpp"
#include "hexdom/error.hpp"
#include "hexdom/io.hpp"
#include "msh_format.hpp"
#include "surface_readers.hpp"

namespace hexdom {

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

FileFormat from_extension(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".stl") return FileFormat::stl;
  if (ext == ".obj") return FileFormat::obj;
  if (ext == ".off") return FileFormat::off;
  if (ext == ".ply") return FileFormat::ply;
  if (ext == ".msh") return FileFormat::msh;
  if (ext == ".vtu") return FileFormat::vtu;
  if (ext == ".step" || ext == ".stp") return FileFormat::step;
  if (ext == ".iges" || ext == ".igs") return FileFormat::iges;
  if (ext == ".brep" || ext == ".brp") return FileFormat::brep;
  return FileFormat::unknown;
}

// Splits quads along the shorter diagonal, refuses larger polygons (a fan over a non-convex one would be wrong).
void add_polygon(const std::string& path, Surface& s, const std::vector<std::size_t>& poly) {
  auto id = [&](std::size_t k) { return static_cast<int>(poly[k]); };
  if (poly.size() == 3) {
    s.triangles.push_back({id(0), id(1), id(2)});
  } else if (poly.size() == 4) {
    const double d02 = norm(s.points[poly[0]] - s.points[poly[2]]);
    const double d13 = norm(s.points[poly[1]] - s.points[poly[3]]);
    if (d02 <= d13) {
      s.triangles.push_back({id(0), id(1), id(2)});
      s.triangles.push_back({id(0), id(2), id(3)});
    } else {
      s.triangles.push_back({id(0), id(1), id(3)});
      s.triangles.push_back({id(1), id(2), id(3)});
    }
  } else {
    throw Error(ExitCode::unreadable_input,
                path + ": has a face with " + std::to_string(poly.size()) + " sides; hexdom reads triangles and quads");
  }
}

Surface read_soup(const std::string& path, FileFormat format) {
  detail::Scanner in(path, detail::read_whole_file(path), format_name(format));
  detail::PolygonSoup soup;
  switch (format) {
    case FileFormat::stl:
      soup = detail::read_stl(in);
      break;
    case FileFormat::obj:
      soup = detail::read_obj(in);
      break;
    case FileFormat::off:
      soup = detail::read_off(in);
      break;
    default:
      soup = detail::read_ply(in);
      break;
  }
  Surface s;
  s.points = std::move(soup.points);
  std::vector<std::size_t> poly;
  for (std::size_t p = 0; p < soup.polygons(); ++p) {
    poly.assign(soup.corners.begin() + soup.offset[p], soup.corners.begin() + soup.offset[p + 1]);
    add_polygon(path, s, poly);
  }
  return s;
}

Surface read_msh_surface(const std::string& path) {
  const msh::Content c = msh::read(path);
  Surface s;
  s.points = c.nodes;
  // The patches are the physical surfaces, the groups a user named for the solver; a file with none has no patches
  // (Gmsh's elementary entities, one per CAD face, would make every face border a feature curve: linkrods_gmsh.msh
  // 40.1 -> 16.4 % of the volume in hexahedra). Elements outside every physical surface share one more patch.
  int unassigned = 0;
  for (std::size_t e = 0; e < c.type.size(); ++e)
    if (msh::dimension_of(c.type[e]) == 2) unassigned = std::max(unassigned, c.physical[e]);
  std::vector<std::size_t> poly;
  for (std::size_t e = 0; e < c.type.size(); ++e) {
    if (msh::dimension_of(c.type[e]) != 2) continue;
    poly.assign(c.corners.begin() + c.offset[e], c.corners.begin() + c.offset[e + 1]);
    add_polygon(path, s, poly);
    // Gmsh's tags are positive, patches count from 0 (the writers add 1 back): a tag survives a run.
    if (unassigned > 0) s.patch.resize(s.triangles.size(), c.physical[e] > 0 ? c.physical[e] - 1 : unassigned);
  }
  for (const auto& [key, name] : c.physical_names)
    if (key.first == 2) s.patch_names[key.second - 1] = name;
  compact_points(s.points, s.triangles);  // a volume mesh's interior nodes, CAD points
  return s;
}

}  // namespace

const char* format_name(FileFormat f) {
  switch (f) {
    case FileFormat::stl:
      return "STL";
    case FileFormat::obj:
      return "OBJ";
    case FileFormat::off:
      return "OFF";
    case FileFormat::ply:
      return "PLY";
    case FileFormat::msh:
      return "Gmsh MSH";
    case FileFormat::vtu:
      return "VTK XML (.vtu)";
    case FileFormat::step:
      return "STEP";
    case FileFormat::iges:
      return "IGES";
    case FileFormat::brep:
      return "BREP";
    default:
      return "unknown";
  }
}

FileFormat detect_format(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path)) throw Error(ExitCode::unreadable_input, path + ": cannot open");
  char buffer[512] = {};
  in.read(buffer, sizeof buffer);
  const std::string head(buffer, static_cast<std::size_t>(in.gcount()));
  in.clear();
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::uint64_t>(in.tellg());
  std::size_t start = 0;
  while (start < head.size() && std::isspace(static_cast<unsigned char>(head[start]))) ++start;
  const std::string h = head.substr(start);
  auto starts = [&](const char* s) { return h.rfind(s, 0) == 0; };

  if (starts("$MeshFormat")) return FileFormat::msh;
  if (starts("ISO-10303-21")) return FileFormat::step;
  if (h.find("CASCADE Topology") != std::string::npos) return FileFormat::brep;
  if (starts("<?xml") || starts("<VTKFile")) return FileFormat::vtu;
  if (starts("ply")) return FileFormat::ply;
  if (starts("OFF") || starts("COFF") || starts("NOFF") || starts("STOFF") || starts("4OFF") || starts("nOFF"))
    return FileFormat::off;
  // A binary STL announces its size: an 80-byte header, a triangle count, 50 bytes a triangle. Checked before
  // "solid" because some binary STL headers begin with that word.
  if (head.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, head.data() + 80, 4);
    if (size == 84 + 50ull * n) return FileFormat::stl;
  }
  if (starts("solid")) return FileFormat::stl;
  const FileFormat by_extension = from_extension(path);
  if (by_extension != FileFormat::unknown) return by_extension;
  if (starts("v ") || starts("#") || head.find("\nv ") != std::string::npos) return FileFormat::obj;
  return FileFormat::unknown;
}

Surface read_surface(const std::string& path) {
  const FileFormat format = detect_format(path);
  Surface s;
  switch (format) {
    case FileFormat::stl:
    case FileFormat::obj:
    case FileFormat::off:
    case FileFormat::ply:
      s = read_soup(path, format);
      break;
    case FileFormat::msh:
      s = read_msh_surface(path);
      break;
    case FileFormat::step:
      return read_cad(path, CadFormat::step);
    case FileFormat::iges:
      return read_cad(path, CadFormat::iges);
    case FileFormat::brep:
      return read_cad(path, CadFormat::brep);
    case FileFormat::vtu:
      throw Error(ExitCode::unreadable_input, path + ": a .vtu file is a volume mesh, not a surface");
    default:
      throw Error(ExitCode::unreadable_input, path + ": unknown file format");
  }
  if (s.triangles.empty()) throw Error(ExitCode::unreadable_input, path + ": holds no triangles");
  for (std::size_t i = 0; i < s.points.size(); ++i)
    for (double x : s.points[i])
      if (!std::isfinite(x))
        throw Error(ExitCode::unreadable_input,
                    path + ": vertex " + std::to_string(i) + " has a non-finite coordinate");
  return s;
}

Surface read_valid_surface(const std::string& path, SurfaceReport* report, const CheckOptions& options) {
  SurfaceReport own;
  return checked_surface(read_surface(path), report ? *report : own, options, path);
}

}  // namespace hexdom
