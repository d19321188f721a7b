// .vtu through VTK's XML reader, behind our own checks: the header's counts against the file's size before VTK
// allocates for them, then every cell's type, node count and point indices, every coordinate finite. VTK's messages
// are captured (vtk_messages) and the first becomes the reason given.
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkCellTypes.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "contained.hpp"
#include "hexdom/error.hpp"
#include "mesh_formats.hpp"
#include "scanner.hpp"
#include "vtk_grid.hpp"

namespace hexdom::detail {

namespace {

class CapturedOutput : public vtkOutputWindow {
 public:
  static CapturedOutput* New();
  vtkTypeMacro(CapturedOutput, vtkOutputWindow) void DisplayText(const char* text) override {
    if (text) messages += text;
  }
  std::string messages;
};
vtkStandardNewMacro(CapturedOutput)

}  // namespace

std::string& vtk_messages() {
  static CapturedOutput* output = [] {
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    CapturedOutput* o = CapturedOutput::New();
    vtkOutputWindow::SetInstance(o);
    return o;
  }();
  return output->messages;
}

namespace {

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw Error(ExitCode::unreadable_input, path + ": not a valid VTK XML unstructured grid (" + why + ")");
}

// The integer value of attribute `name` in the tag starting at `tag`, or -1 when absent.
long long attribute(const std::string& path, const std::string& data, std::size_t tag, const char* name) {
  const std::size_t close = data.find('>', tag);
  const std::string key = std::string(" ") + name + "=\"";
  const std::size_t at = data.find(key, tag);
  if (at == std::string::npos || at > close) return -1;
  const char* begin = data.c_str() + at + key.size();
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(begin, &end, 10);
  if (end == begin || *end != '"' || errno == ERANGE || v < 0)
    refuse(path, std::string(name) + " is '" + Scanner::printable(std::string(begin, std::strcspn(begin, "\"")) + "'"));
  return v;
}

// Every piece's counts present, not negative, and within what the file can hold: a point takes at least 12 bytes
// (three 32-bit coordinates), a cell 9 (one 32-bit index, an offset, a type byte), and zlib shrinks data at most
// 1032 times.
void check_header(const std::string& path) {
  const std::string data = read_whole_file(path);
  const std::size_t appended = data.find("<AppendedData");
  const std::string head = data.substr(0, appended);
  if (head.find("<VTKFile") == std::string::npos || head.find("type=\"UnstructuredGrid\"") == std::string::npos)
    refuse(path, "no VTKFile of type UnstructuredGrid");
  const double ratio = head.find("vtkZLibDataCompressor") != std::string::npos ? 1032.0 : 1.0;
  double least = 0;
  bool pieces = false;
  for (std::size_t at = head.find("<Piece"); at != std::string::npos; at = head.find("<Piece", at + 1)) {
    const long long points = attribute(path, head, at, "NumberOfPoints");
    const long long cells = attribute(path, head, at, "NumberOfCells");
    if (points < 0 || cells < 0) refuse(path, "a Piece without NumberOfPoints and NumberOfCells");
    if (cells > 0 && points == 0) refuse(path, std::to_string(cells) + " cells on no points");
    least += (12.0 * static_cast<double>(points) + 9.0 * static_cast<double>(cells)) / ratio;
    pieces = true;
  }
  if (!pieces) refuse(path, "no Piece");
  if (least > static_cast<double>(data.size()))
    refuse(path, "its counts need more than the file's " + std::to_string(data.size()) + " bytes");
}

// VTK's first message, without its file and line prefix.
std::string first_message() {
  std::string m = vtk_messages();
  const std::size_t colon = m.find("): ");
  if (colon != std::string::npos) m = m.substr(colon + 3);
  return Scanner::printable(m.substr(0, m.find('\n')), 120);
}

vtkSmartPointer<vtkUnstructuredGrid> read_grid(const std::string& path) {
  check_header(path);
  vtk_messages().clear();
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  const bool said = vtk_messages().find("ERR") != std::string::npos || vtk_messages().find("rror") != std::string::npos;
  if (!grid || reader->GetErrorCode() != 0 || said) refuse(path, said ? first_message() : "VTK cannot read it");
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i) {
    double p[3];
    grid->GetPoint(i, p);
    for (double x : p)
      if (!std::isfinite(x)) refuse(path, "point " + std::to_string(i) + " has a non-finite coordinate");
  }
  return grid;
}

int nodes_of(int vtk) {
  switch (vtk) {
    case VTK_TRIANGLE:
      return 3;
    case VTK_QUAD:
    case VTK_TETRA:
      return 4;
    case VTK_PYRAMID:
      return 5;
    case VTK_WEDGE:
      return 6;
    case VTK_HEXAHEDRON:
      return 8;
    default:
      return 0;
  }
}

// The groups' names as our writer puts them in field data: an integer array per group, named as it, holding its
// id and its dimension (2: boundary, 3: region), meshio's convention for Gmsh's physical names.
void read_names(vtkUnstructuredGrid* grid, MixedMesh& mesh) {
  vtkFieldData* fields = grid->GetFieldData();
  for (int a = 0; a < fields->GetNumberOfArrays(); ++a) {
    vtkDataArray* array = fields->GetArray(a);
    if (!array || !array->GetName() || array->GetNumberOfTuples() != 2 || array->GetNumberOfComponents() != 1) continue;
    const double id = array->GetTuple1(0), dimension = array->GetTuple1(1);
    if (!(std::fabs(id) < 1e9) || (dimension != 2 && dimension != 3)) continue;
    (dimension == 2 ? mesh.patch_names : mesh.region_names)[static_cast<int>(id)] = array->GetName();
  }
}

MixedMesh read_vtu_here(const std::string& path, MeshReadInfo& info) {
  const vtkSmartPointer<vtkUnstructuredGrid> grid = read_grid(path);
  MixedMesh mesh;
  const vtkIdType points = grid->GetNumberOfPoints();
  mesh.points.resize(static_cast<std::size_t>(points));
  for (vtkIdType i = 0; i < points; ++i) grid->GetPoint(i, mesh.points[i].data());
  vtkDataArray* regions = grid->GetCellData()->GetArray("region");
  if (regions && regions->GetNumberOfTuples() != grid->GetNumberOfCells()) refuse(path, "a region for every cell");
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c) {
    const int t = grid->GetCellType(c);
    const vtkIdType* pts = nullptr;
    vtkIdType n = 0;
    grid->GetCellPoints(c, n, pts);
    const int nodes = nodes_of(t);
    if (nodes == 0) {
      if (std::strcmp(vtkCellTypes::GetClassNameFromTypeId(t), "UnknownClass") == 0)
        refuse(path, "cell " + std::to_string(c) + " has the unknown type " + std::to_string(t));
      ++info.ignored_elements;  // a vertex, a line, a higher-order cell
      continue;
    }
    if (n != nodes)
      refuse(path, "cell " + std::to_string(c) + " of type " + std::to_string(t) + " has " + std::to_string(n) +
                       " nodes instead of " + std::to_string(nodes));
    for (vtkIdType k = 0; k < n; ++k)
      if (pts[k] < 0 || pts[k] >= points)
        refuse(path, "cell " + std::to_string(c) + " refers to point " + std::to_string(pts[k]) + " of " +
                         std::to_string(points));
    const double r = regions ? regions->GetTuple1(c) : 0;
    if (!(std::fabs(r) < 1e9)) refuse(path, "cell " + std::to_string(c) + " has the region " + std::to_string(r));
    const int region = static_cast<int>(r);
    if (t == VTK_TRIANGLE || t == VTK_QUAD) {
      BoundaryFace f;
      f.size = static_cast<std::uint8_t>(n);
      for (vtkIdType k = 0; k < n; ++k) f.v[k] = static_cast<int>(pts[k]);
      f.patch = region;
      mesh.boundary.push_back(f);
      continue;
    }
    Cell cell;
    cell.region = region;
    cell.type = t == VTK_TETRA     ? CellType::tet
                : t == VTK_PYRAMID ? CellType::pyramid
                : t == VTK_WEDGE   ? CellType::prism
                                   : CellType::hex;
    for (vtkIdType k = 0; k < n; ++k)
      cell.v[k] = static_cast<int>(pts[cell.type == CellType::prism ? prism_to_vtk[k] : k]);
    mesh.cells.push_back(cell);
  }
  read_names(grid, mesh);
  return mesh;
}

std::vector<double> point_array_here(const std::string& path, const std::string& name, std::vector<Point>& points) {
  const vtkSmartPointer<vtkUnstructuredGrid> grid = read_grid(path);
  points.resize(static_cast<std::size_t>(grid->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i) grid->GetPoint(i, points[i].data());
  vtkDataArray* array = grid->GetPointData()->GetArray(name.c_str());
  std::vector<double> values;
  if (!array || array->GetNumberOfTuples() != grid->GetNumberOfPoints()) return values;
  values.resize(points.size());
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i) values[i] = array->GetComponent(i, 0);
  return values;
}

constexpr const char* vtk_reader = "VTK's .vtu reader";

// VTK's reader may allocate what a compressed block's header says, up to 1032 times the file (zlib's largest
// ratio): past that and a gigabyte, a header is lying.
std::size_t reader_memory(const std::string& path) {
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  return ec ? 0 : (std::size_t{1} << 30) + 1100 * static_cast<std::size_t>(bytes);
}

}  // namespace

MixedMesh read_vtu(const std::string& path, MeshReadInfo& info) {
  Bytes in;
  in.data = run_contained(path, vtk_reader, reader_memory(path), [&] {
    MeshReadInfo i;
    const MixedMesh m = read_vtu_here(path, i);
    Bytes out;
    out.put(m.points), out.put(m.cells), out.put(m.boundary), out.put(i.trihedra), out.put(i.ignored_elements);
    out.put(m.patch_names), out.put(m.region_names);
    return out.data;
  });
  MixedMesh m;
  MeshReadInfo i;
  in.get(m.points), in.get(m.cells), in.get(m.boundary), in.get(i.trihedra), in.get(i.ignored_elements);
  in.get(m.patch_names), in.get(m.region_names);
  info.trihedra += i.trihedra;
  info.ignored_elements += i.ignored_elements;
  return m;
}

std::vector<double> read_vtu_point_array(const std::string& path, const std::string& name, std::vector<Point>& points) {
  Bytes in;
  in.data = run_contained(path, vtk_reader, reader_memory(path), [&] {
    std::vector<Point> p;
    const std::vector<double> values = point_array_here(path, name, p);
    Bytes out;
    out.put(p), out.put(values);
    return out.data;
  });
  std::vector<double> values;
  in.get(points), in.get(values);
  return values;
}

}  // namespace hexdom::detail
