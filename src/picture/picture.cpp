#include "hexdom/picture.hpp"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkDoubleArray.h>
#include <vtkExtractGeometry.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPlane.h>
#include <vtkPointData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "display.hpp"
#include "hexdom/atomic_file.hpp"
#include "hexdom/error.hpp"
#include "hexdom/quality.hpp"
#include "io/vtk_grid.hpp"

namespace hexdom {

CutPlane parse_cut(const std::string& text) {
  if (text == "x") return {{1, 0, 0}};
  if (text == "y") return {{0, 1, 0}};
  if (text == "z") return {{0, 0, 1}};
  Vec3 n{};
  char c1 = 0, c2 = 0;
  std::istringstream in(text);
  if (in >> n[0] >> c1 >> n[1] >> c2 >> n[2] && c1 == ',' && c2 == ',' && (in >> std::ws).eof()) {
    const double len = norm(n);
    if (len > 0 && std::isfinite(len)) return {n / len};
  }
  throw Error(ExitCode::usage, "--cut '" + text + "': expected x, y, z or nx,ny,nz (not all zero)");
}

const std::array<std::array<double, 3>, cell_type_count>& cell_type_colours() {
  // Indexed by CellType: tet, pyramid, prism, hex (the paper's Figs. 6, 8, 9).
  static const std::array<std::array<double, 3>, cell_type_count> colours{
      {{1.0, 0.85, 0.0}, {0.1, 0.65, 0.1}, {0.85, 0.1, 0.1}, {0.72, 0.72, 0.72}}};
  return colours;
}

std::vector<double> cell_qualities(const MixedMesh& mesh) {
  std::vector<double> q;
  q.reserve(mesh.cells.size());
  for (const Cell& c : mesh.cells) q.push_back(scaled_jacobian(mesh, c));
  return q;
}

std::string cut_caption(const MeshStats& stats) {
  char text[160];
  std::snprintf(text, sizeof text, "N = %zu   H# = %.1f %%   Hvol = %.1f %%", stats.cells, 100 * stats.hex_ratio_number,
                100 * stats.hex_ratio_volume);
  return text;
}

namespace {

// Viridis (matplotlib's perceptually uniform map), sampled at nine points and interpolated into 256 colours.
void viridis(vtkLookupTable* lut) {
  static const double anchors[9][3] = {{0.267, 0.005, 0.329}, {0.283, 0.141, 0.458}, {0.254, 0.265, 0.530},
                                       {0.207, 0.372, 0.553}, {0.164, 0.471, 0.558}, {0.128, 0.567, 0.551},
                                       {0.135, 0.659, 0.518}, {0.478, 0.821, 0.318}, {0.993, 0.906, 0.144}};
  lut->SetNumberOfTableValues(256);
  for (int i = 0; i < 256; ++i) {
    const double x = i / 255.0 * 8;
    const int k = std::min(7, static_cast<int>(x));
    const double f = x - k;
    lut->SetTableValue(i, anchors[k][0] + f * (anchors[k + 1][0] - anchors[k][0]),
                       anchors[k][1] + f * (anchors[k + 1][1] - anchors[k][1]),
                       anchors[k][2] + f * (anchors[k + 1][2] - anchors[k][2]), 1.0);
  }
}

void add_text(vtkRenderer* r, const std::string& s, double x, double y, int size) {
  vtkNew<vtkTextActor> text;
  text->SetInput(s.c_str());
  text->GetTextProperty()->SetFontSize(size);
  text->GetTextProperty()->SetColor(0, 0, 0);
  text->GetTextProperty()->SetJustificationToCentered();
  text->GetTextProperty()->SetVerticalJustification(VTK_TEXT_CENTERED);
  text->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  text->SetPosition(x, y);
  r->AddActor2D(text);
}

// One panel: the clipped mesh, its colours, the camera, the legend or colour bar, the texts.
void fill_renderer(vtkRenderer* renderer, const PicturePanel& panel, const CutPlane& cut, int font) {
  if (panel.per_cell && panel.scalar.size() != panel.mesh->cells.size())
    throw Error(ExitCode::internal, "picture: " + std::to_string(panel.scalar.size()) + " values for " +
                                        std::to_string(panel.mesh->cells.size()) + " cells");
  const MixedMesh& mesh = *panel.mesh;
  std::vector<PointArray> point_data;
  if (!panel.scalar_name.empty() && !panel.per_cell) point_data.push_back({panel.scalar_name, 1, panel.scalar});
  vtkSmartPointer<vtkUnstructuredGrid> grid = detail::to_vtk_grid(mesh, point_data);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("colour");
  rgb->SetNumberOfComponents(3);
  for (const Cell& c : mesh.cells) {
    const auto& col = cell_type_colours()[static_cast<int>(c.type)];
    rgb->InsertNextTuple3(255 * col[0], 255 * col[1], 255 * col[2]);
  }
  grid->GetCellData()->AddArray(rgb);

  BoundingBox box;
  for (const Point& p : mesh.points) box.add(p);
  const Point centre = box.centre();
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(centre.data());
  plane->SetNormal(cut.normal.data());
  vtkNew<vtkExtractGeometry> extract;  // whole cells: those below the plane and those it crosses
  extract->SetInputData(grid);
  extract->SetImplicitFunction(plane);
  extract->ExtractInsideOn();
  extract->ExtractBoundaryCellsOn();
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputConnection(extract->GetOutputPort());

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(surface->GetOutputPort());
  vtkNew<vtkLookupTable> lut;
  if (panel.scalar_name.empty()) {
    mapper->SetScalarModeToUseCellFieldData();
    mapper->SelectColorArray("colour");
    mapper->SetColorModeToDirectScalars();
    // The legend: one label per type, black text on the type's colour (readable on any shade).
    const char* names[] = {"tetrahedra", "pyramids", "prisms", "hexahedra"};
    std::array<std::size_t, cell_type_count> count{};
    for (const Cell& c : mesh.cells) ++count[static_cast<int>(c.type)];
    for (int t = cell_type_count - 1, row = 0; t >= 0; --t, ++row) {
      vtkNew<vtkTextActor> label;
      label->SetInput((" " + std::string(names[t]) + " " + std::to_string(count[t]) + " ").c_str());
      vtkTextProperty* p = label->GetTextProperty();
      p->SetFontSize(std::max(9, font * 3 / 4));
      p->SetColor(0, 0, 0);
      p->SetBackgroundColor(cell_type_colours()[t].data());
      p->SetBackgroundOpacity(1.0);
      label->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
      label->SetPosition(0.01, 0.08 + 0.055 * (cell_type_count - 1 - row));
      renderer->AddActor2D(label);
    }
  } else {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (double s : panel.scalar)
      if (std::isfinite(s)) lo = std::min(lo, s), hi = std::max(hi, s);
    if (!(lo <= hi)) lo = 0, hi = 1;
    if (lo == hi) hi = lo + 1;
    viridis(lut);
    lut->SetNanColor(0.6, 0.6, 0.6, 1);
    lut->SetTableRange(lo, hi);
    mapper->SetLookupTable(lut);
    if (panel.per_cell) {
      vtkNew<vtkDoubleArray> values;
      values->SetName(panel.scalar_name.c_str());
      for (double v : panel.scalar) values->InsertNextValue(v);
      grid->GetCellData()->AddArray(values);
      mapper->SetScalarModeToUseCellFieldData();
    } else {
      mapper->SetScalarModeToUsePointFieldData();
      mapper->InterpolateScalarsBeforeMappingOn();
    }
    mapper->SelectColorArray(panel.scalar_name.c_str());
    mapper->SetScalarRange(lo, hi);
    mapper->SetColorModeToMapScalars();
    vtkNew<vtkScalarBarActor> bar;
    bar->SetLookupTable(lut);
    bar->SetTitle(panel.scalar_name.c_str());
    bar->GetTitleTextProperty()->SetColor(0, 0, 0);
    bar->GetLabelTextProperty()->SetColor(0, 0, 0);
    bar->SetNumberOfLabels(5);
    bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    bar->SetPosition(0.88, 0.2);
    bar->SetWidth(0.1);
    bar->SetHeight(0.6);
    renderer->AddActor2D(bar);
  }
  mapper->ScalarVisibilityOn();

  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->EdgeVisibilityOn();
  actor->GetProperty()->SetEdgeColor(0.1, 0.1, 0.1);
  actor->GetProperty()->SetAmbient(0.35);
  actor->GetProperty()->SetDiffuse(0.65);
  renderer->AddActor(actor);
  renderer->SetBackground(1, 1, 1);

  // Seen from the positive side of the plane, a little from above and aside so that depth reads.
  const Vec3 n = cut.normal;
  Vec3 up = std::abs(n[2]) < 0.9 ? Vec3{0, 0, 1} : Vec3{0, 1, 0};
  up = up - dot(up, n) * n;
  up = up / norm(up);
  const Vec3 side = cross(up, n);
  const Vec3 view = n + 0.45 * up + 0.55 * side;
  const double far = 3 * box.diagonal();
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(centre.data());
  const Point eye = centre + far * view / norm(view);
  camera->SetPosition(eye.data());
  camera->SetViewUp(up.data());
  renderer->ResetCamera();
  camera->Zoom(1.05);
}

}  // namespace

void write_picture(const std::vector<PicturePanel>& panels, const PictureOptions& options, const std::string& png) {
  if (panels.empty()) throw Error(ExitCode::internal, png + ": a picture needs at least one panel");
  if (options.width < 16 || options.height < 16 || options.width > 8192 || options.height > 8192)
    throw Error(ExitCode::usage, png + ": picture size must be between 16 and 8192 pixels");
  const detail::RenderDisplay display(png);  // before any VTK window exists

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(options.width, options.height);
  window->SetMultiSamples(0);  // exact colours at pixel level: the tests classify them
  const int font = std::max(10, options.height / 32);
  const double share = 1.0 / static_cast<double>(panels.size());
  // Each panel: the title in a strip above the view of the mesh, the caption in a strip below, so that neither is
  // drawn over the mesh.
  const double strip = std::min(0.2, 1.8 * font / options.height);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    vtkNew<vtkRenderer> renderer, above, below;
    renderer->SetViewport(i * share, strip, (i + 1) * share, 1 - strip);
    above->SetViewport(i * share, 1 - strip, (i + 1) * share, 1);
    below->SetViewport(i * share, 0, (i + 1) * share, strip);
    fill_renderer(renderer, panels[i], options.cut, font);
    for (vtkRenderer* r : {above.Get(), below.Get()}) r->SetBackground(1, 1, 1);
    if (!panels[i].title.empty()) add_text(above, panels[i].title, 0.5, 0.5, font);
    if (!panels[i].caption.empty()) add_text(below, panels[i].caption, 0.5, 0.5, font);
    for (vtkRenderer* r : {renderer.Get(), above.Get(), below.Get()}) window->AddRenderer(r);
  }
  window->Render();
  vtkNew<vtkWindowToImageFilter> image;
  image->SetInput(window);
  image->SetInputBufferTypeToRGB();
  image->ReadFrontBufferOff();
  image->Update();
  write_atomically(png, [&](const std::string& tmp) {
    vtkNew<vtkPNGWriter> writer;
    writer->WriteToMemoryOn();
    writer->SetInputConnection(image->GetOutputPort());
    writer->Write();
    vtkUnsignedCharArray* bytes = writer->GetResult();
    if (writer->GetErrorCode() != 0 || !bytes) return false;
    const auto* data = reinterpret_cast<const char*>(bytes->GetPointer(0));
    return write_bytes(tmp, std::string(data, data + bytes->GetNumberOfValues()));
  });
}

}  // namespace hexdom
