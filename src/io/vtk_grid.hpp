// Internal: a mixed mesh as a VTK grid (cell data cell_type, quality, region; the given point arrays), shared by the
// .vtu writer and the pictures so that VTK's cell numbering is known in one place.
#pragma once
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>

#include <vector>

#include "hexdom/io.hpp"

namespace hexdom::detail {

vtkSmartPointer<vtkUnstructuredGrid> to_vtk_grid(const MixedMesh& mesh, const std::vector<PointArray>& point_data);

}  // namespace hexdom::detail
