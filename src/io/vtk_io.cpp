// .vtu through VTK's XML writer (binary, zlib-compressed), and the mixed mesh as a VTK grid.
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "hexdom/atomic_file.hpp"
#include "hexdom/error.hpp"
#include "hexdom/quality.hpp"
#include "mesh_formats.hpp"
#include "vtk_grid.hpp"

namespace hexdom::detail {

namespace {

int vtk_type(CellType t) {
  constexpr int types[] = {VTK_TETRA, VTK_PYRAMID, VTK_WEDGE, VTK_HEXAHEDRON};
  return types[static_cast<int>(t)];
}

}  // namespace

namespace {
void add_point_arrays(vtkUnstructuredGrid* grid, const std::vector<PointArray>& arrays, std::size_t points);
bool write_grid(vtkUnstructuredGrid* grid, const std::string& path);
}  // namespace

vtkSmartPointer<vtkUnstructuredGrid> to_vtk_grid(const MixedMesh& mesh, const std::vector<PointArray>& point_data) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.points.size()));
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    points->SetPoint(static_cast<vtkIdType>(i), mesh.points[i].data());

  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  grid->Allocate(static_cast<vtkIdType>(mesh.cells.size()));
  vtkNew<vtkIntArray> type_array, region_array;
  vtkNew<vtkDoubleArray> quality_array;
  type_array->SetName("cell_type");  // Gmsh's element type number: 4 tet, 5 hex, 6 prism, 7 pyramid
  region_array->SetName("region");
  quality_array->SetName("quality");  // minimum scaled Jacobian
  vtkIdType ids[8];
  for (const Cell& c : mesh.cells) {
    const int n = node_count(c.type);
    for (int k = 0; k < n; ++k) ids[k] = c.v[c.type == CellType::prism ? prism_to_vtk[k] : k];
    grid->InsertNextCell(vtk_type(c.type), n, ids);
    type_array->InsertNextValue(gmsh_type(c.type));
    region_array->InsertNextValue(c.region);
    quality_array->InsertNextValue(scaled_jacobian(mesh, c));
  }
  grid->GetCellData()->AddArray(type_array);
  grid->GetCellData()->AddArray(quality_array);
  grid->GetCellData()->AddArray(region_array);
  add_point_arrays(grid, point_data, mesh.points.size());
  return grid;
}

bool write_vtu(const MixedMesh& mesh, const std::string& path, const WriteOptions& options) {
  return write_grid(to_vtk_grid(mesh, options.point_data), path);
}

namespace {
void add_point_arrays(vtkUnstructuredGrid* grid, const std::vector<PointArray>& arrays, std::size_t points) {
  for (const PointArray& a : arrays) {
    if (a.values.size() != points * static_cast<std::size_t>(a.components))
      throw Error(ExitCode::internal, "point array '" + a.name + "' has the wrong size");
    vtkNew<vtkDoubleArray> array;
    array->SetName(a.name.c_str());
    array->SetNumberOfComponents(a.components);
    array->SetNumberOfTuples(static_cast<vtkIdType>(points));
    std::copy(a.values.begin(), a.values.end(), array->GetPointer(0));
    grid->GetPointData()->AddArray(array);
  }
}

bool write_grid(vtkUnstructuredGrid* grid, const std::string& path) {
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(grid);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToZLib();
  // Into memory first: VTK's file writing does not report a full disk; ours does (write_bytes).
  writer->WriteToOutputStringOn();
  return writer->Write() == 1 && write_bytes(path, writer->GetOutputString());
}
}  // namespace

bool write_surface_vtu(const Surface& s, const std::string& path, const std::vector<PointArray>& point_data,
                       const std::vector<CellArray>& cell_data) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(s.points.size()));
  for (std::size_t i = 0; i < s.points.size(); ++i) points->SetPoint(static_cast<vtkIdType>(i), s.points[i].data());
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  grid->Allocate(static_cast<vtkIdType>(s.triangles.size()));
  for (const Triangle& t : s.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    grid->InsertNextCell(VTK_TRIANGLE, 3, ids);
  }
  add_point_arrays(grid, point_data, s.points.size());
  for (const CellArray& a : cell_data) {
    if (a.values.size() != s.triangles.size())
      throw Error(ExitCode::internal, "cell array '" + a.name + "' has the wrong size");
    vtkNew<vtkDoubleArray> array;
    array->SetName(a.name.c_str());
    array->SetNumberOfTuples(static_cast<vtkIdType>(a.values.size()));
    std::copy(a.values.begin(), a.values.end(), array->GetPointer(0));
    grid->GetCellData()->AddArray(array);
  }
  return write_grid(grid, path);
}

}  // namespace hexdom::detail
