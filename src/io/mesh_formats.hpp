// Internal to src/io: the per-format halves of read_mesh and write_mesh.
#pragma once
#include <string>

#include "hexdom/io.hpp"

namespace hexdom::detail {

MixedMesh read_vtu(const std::string& path, MeshReadInfo& info);
// The points of a .vtu and their point array `name` (empty when the file has none).
std::vector<double> read_vtu_point_array(const std::string& path, const std::string& name, std::vector<Point>& points);
bool write_vtu(const MixedMesh& mesh, const std::string& path, const WriteOptions& options);
bool write_surface_vtu(const Surface& s, const std::string& path, const std::vector<PointArray>& point_data,
                       const std::vector<CellArray>& cell_data);
// A surface as .stl (binary), .obj, .off or .ply (binary), by `extension`.
bool write_soup(const Surface& s, const std::string& path, const std::string& extension);
bool write_msh(const MixedMesh& mesh, const std::string& path, const WriteOptions& options);
bool write_msh22(const MixedMesh& mesh, const std::string& path, const WriteOptions& options);
bool write_inp(const MixedMesh& mesh, const std::string& path, const WriteOptions& options);
bool write_cgns(const MixedMesh& mesh, const std::string& path, const WriteOptions& options);

// A double in text that reads back to the same double (17 significant digits), for the ASCII writers.
std::string exact_number(double v);

// Gmsh element type of a cell type, and back.
int gmsh_type(CellType t);

}  // namespace hexdom::detail
