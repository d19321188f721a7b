// Reading surfaces and meshes, writing meshes. Formats are recognised by content first, by extension second.
// Every failure throws hexdom::Error with a one-line message that starts with the file's name.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "hexdom/mixed_mesh.hpp"
#include "hexdom/size_field.hpp"
#include "hexdom/surface.hpp"
#include "hexdom/validate.hpp"

namespace hexdom {

enum class FileFormat { unknown, stl, obj, off, ply, msh, vtu, step, iges, brep };
FileFormat detect_format(const std::string& path);  // throws if the file cannot be opened
const char* format_name(FileFormat f);

// Triangles of a surface file (STL, OBJ, OFF, PLY; Gmsh .msh 2.2/4.1 ASCII or binary), or of a CAD model (STEP,
// IGES, BREP: read_cad, its patches the model's faces, the model kept in `exact`).
// STL vertices are welded on exact coordinates. Quads are split along their shorter diagonal.
Surface read_surface(const std::string& path);

// read_surface + check_surface; throws Error(invalid_geometry) with "path: refusal" when the surface is refused.
Surface read_valid_surface(const std::string& path, SurfaceReport* report = nullptr, const CheckOptions& options = {});

struct MeshReadInfo {
  std::size_t trihedra = 0;          // Gmsh's zero-volume 4-node "trihedra" glued on hanging quads (not kept)
  std::size_t ignored_elements = 0;  // points, lines and other elements that are not cells or boundary faces
};
// 3D cells and boundary faces of a .msh (2.2/4.1) or .vtu file. Higher-order cells keep their corner nodes.
MixedMesh read_mesh(const std::string& path, MeshReadInfo* info = nullptr);

// A user size field: the nodes of a .msh ($NodeData view "size") or .vtu (point array "size") file, of any mesh
// or of points alone, with their sizes. Throws Error(unreadable_input) naming the file when it has no such array,
// or a size that is not positive and finite.
SizeSamples read_size_field(const std::string& path);

// The SHA-256 of a file's bytes as 64 hexadecimal digits (reports record their input's); throws
// Error(unreadable_input) when it cannot be read.
std::string file_sha256(const std::string& path);

// Named per-point arrays for the .vtu writer (e.g. a frame field): `components` values per point.
struct PointArray {
  std::string name;
  int components = 1;
  std::vector<double> values;
};

enum class MshVersion { v41, v22 };

// The volume mesh formats write_mesh writes, by extension: .vtu, .msh, .inp (Abaqus), .cgns.
inline const std::vector<std::string>& mesh_output_extensions() {
  static const std::vector<std::string> extensions{".vtu", ".msh", ".inp", ".cgns"};
  return extensions;
}

struct WriteOptions {
  bool binary = false;                       // .msh only: binary instead of ASCII (.vtu is always binary, compressed)
  MshVersion msh_version = MshVersion::v41;  // .msh only: 2.2 for the tools that read no 4.1
  std::vector<PointArray> point_data;        // .vtu only
};

// A surface with per-vertex and per-triangle arrays, as .vtu (triangles; for inspection in ParaView) or .msh; or
// the triangles alone as .stl (binary, 32-bit floats), .obj, .off or .ply (binary, doubles).
struct CellArray {
  std::string name;
  std::vector<double> values;  // one per triangle
};
void write_surface(const Surface& surface, const std::string& path, const std::vector<PointArray>& point_data = {},
                   const std::vector<CellArray>& cell_data = {});

// Writes .vtu (cells with cell data cell_type, quality, region) or .msh 4.1 or 2.2 (cells and boundary faces, with
// physical groups; entities in 4.1). Chosen by the extension. Written to a temporary file first and renamed: never
// half-written.
void write_mesh(const MixedMesh& mesh, const std::string& path, const WriteOptions& options = {});

}  // namespace hexdom
