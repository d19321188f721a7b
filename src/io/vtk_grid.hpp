// Internal: a mixed mesh as a VTK grid (cell data cell_type, quality, region; the given point arrays), shared by the
// .vtu writer and the pictures, and VTK's log kept from the terminal, so that VTK's cell numbering and its messages
// are handled in one place.
#pragma once
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>

#include <string>
#include <vector>

#include "hexdom/io.hpp"

namespace hexdom::detail {

// VTK's wedge is Gmsh's prism with each triangle reversed; the map is its own inverse.
inline constexpr int prism_to_vtk[6] = {0, 2, 1, 3, 5, 4};

// `grouped`: the cells ordered by type (each type's in the mesh's order), as the .vtu writes them so that readers
// such as meshio see one block per type; else in the mesh's order (the pictures' cell ids).
vtkSmartPointer<vtkUnstructuredGrid> to_vtk_grid(const MixedMesh& mesh, const std::vector<PointArray>& point_data,
                                                 bool grouped = false);

// Routes every message of VTK (errors, warnings, its logger) into a buffer instead of the terminal; returns that
// buffer, which holds what VTK said since it was last cleared.
std::string& vtk_messages();

}  // namespace hexdom::detail
