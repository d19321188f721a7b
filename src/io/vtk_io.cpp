// .vtu through VTK's XML writer (binary, zlib-compressed), and the mixed mesh as a VTK grid.
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <limits>
#include <set>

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

// The boundary faces after the cells, as triangles and quads: `cell_type` 2 or 3 (Gmsh's), `quality` NaN, `region`
// their group (what our reader and Gmsh's own .vtu export put there), and `boundary_id` (-1 on the cells); the
// groups' names in field data.
void add_boundary(vtkUnstructuredGrid* grid, const MixedMesh& mesh) {
  vtkCellData* data = grid->GetCellData();
  auto* type_array = vtkIntArray::SafeDownCast(data->GetArray("cell_type"));
  auto* quality_array = vtkDoubleArray::SafeDownCast(data->GetArray("quality"));
  auto* region_array = vtkIntArray::SafeDownCast(data->GetArray("region"));
  vtkNew<vtkIntArray> boundary_id;
  boundary_id->SetName("boundary_id");
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c) boundary_id->InsertNextValue(-1);
  std::set<int> patches;
  std::vector<const BoundaryFace*> faces;  // triangles, then quads: one block each for meshio
  for (const BoundaryFace& f : mesh.boundary) faces.push_back(&f);
  std::stable_sort(faces.begin(), faces.end(),
                   [](const BoundaryFace* a, const BoundaryFace* b) { return a->size < b->size; });
  for (const BoundaryFace* face : faces) {
    const BoundaryFace& f = *face;
    vtkIdType ids[4];
    for (int k = 0; k < f.size; ++k) ids[k] = f.v[k];
    grid->InsertNextCell(f.size == 3 ? VTK_TRIANGLE : VTK_QUAD, f.size, ids);
    type_array->InsertNextValue(f.size == 3 ? 2 : 3);
    quality_array->InsertNextValue(std::numeric_limits<double>::quiet_NaN());
    region_array->InsertNextValue(f.patch);
    boundary_id->InsertNextValue(f.patch);
    patches.insert(f.patch);
  }
  data->AddArray(boundary_id);
  std::set<int> regions;
  for (const Cell& c : mesh.cells) regions.insert(c.region);
  // meshio's convention for Gmsh's physical names: a field array per group, named as it, holding {id, dimension}.
  const auto add_names = [&](const std::set<int>& ids, const GroupNames& names, const char* prefix, int dimension) {
    for (int id : ids) {
      std::string name = group_name(names, id, prefix);
      if (grid->GetFieldData()->GetArray(name.c_str())) name += "_" + std::to_string(dimension);
      vtkNew<vtkIntArray> array;
      array->SetName(name.c_str());
      array->InsertNextValue(id);
      array->InsertNextValue(dimension);
      grid->GetFieldData()->AddArray(array);
    }
  };
  add_names(patches, mesh.patch_names, "boundary", 2);
  add_names(regions, mesh.region_names, "region", 3);
}
}  // namespace

vtkSmartPointer<vtkUnstructuredGrid> to_vtk_grid(const MixedMesh& mesh, const std::vector<PointArray>& point_data,
                                                 bool grouped) {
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
  std::vector<std::size_t> order(mesh.cells.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  if (grouped)
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return mesh.cells[a].type < mesh.cells[b].type; });
  for (const std::size_t i : order) {
    const Cell& c = mesh.cells[i];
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
  const vtkSmartPointer<vtkUnstructuredGrid> grid = to_vtk_grid(mesh, options.point_data, true);
  add_boundary(grid, mesh);
  return write_grid(grid, path);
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
