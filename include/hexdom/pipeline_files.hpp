// The commands on files: each reads its input, calls the in-memory function of hexdom/pipeline.hpp and writes its
// output (never half-written). Errors name the input file.
#pragma once
#include <string>

#include "hexdom/io.hpp"
#include "hexdom/pipeline.hpp"

namespace hexdom {

// Reads a surface file, meshes it and writes the mesh (write_mesh_result) unless `output` is empty.
MeshResult mesh_file(const std::string& input, const std::string& output, const MeshOptions& options,
                     const WriteOptions& write = {}, const Progress& progress = {});
// Writes a mesh run's mesh (.vtu, .msh or .inp), with the points' insertion order and smoothness as point data added
// to `write`'s.
void write_mesh_result(const MeshResult& result, const std::string& output, const WriteOptions& write = {});

// The frame field of a surface file, not written (for `hexdom field`, which may draw it first).
FieldResult field_file(const std::string& input, const FieldOptions& options, const Progress& progress = {});
// Writes the background mesh with the frames (u, v, w), smoothness, size and boundary flag to `path` (.vtu), and
// the surface with its cross field next to it (`<stem>_surface.vtu`). Returns the second path.
std::string write_field(const FieldResult& field, const std::string& path);

// Reads a surface file and resamples its boundary; writes `output` only when it was resampled.
SurfaceResult surface_file(const std::string& input, const std::string& output, const SurfaceOptions& options);

// Reads a tet mesh file (.msh, .vtu), recombines it and writes the result.
RecombineResult recombine_file(const std::string& input, const std::string& output, const RecombineRunOptions& options,
                               const WriteOptions& write = {}, const Progress& progress = {});

}  // namespace hexdom
