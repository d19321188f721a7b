// CAD input (src/cad): STEP read into its faces, meshed on the model itself, its faces as named boundary groups; bad
// CAD files refused in one line. The distances to the model are measured with OpenCASCADE's own BRepExtrema, not
// with the projection hexdom uses.
#include <gtest/gtest.h>
#include <BRepAlgoAPI_BuilderAlgo.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepTools.hxx>
#include <STEPControl_Reader.hxx>
#include <STEPControl_Writer.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <gp_Ax2.hxx>
#include <gp_Pln.hxx>

#include <tbb/global_control.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "cli_runner.hpp"
#include "core/faces.hpp"
#include "fixtures.hpp"
#include "hexdom/error.hpp"
#include "hexdom/features.hpp"
#include "hexdom/io.hpp"
#include "hexdom/pipeline.hpp"
#include "hexdom/quality.hpp"
#include "hexdom/regions.hpp"
#include "hexdom/size_field.hpp"
#include "invariants.hpp"
#include "lattice.hpp"

using namespace hexdom;
namespace fs = std::filesystem;

namespace {

const std::string t20 = fixtures::data("real/t20_data.step");

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("hexdom_cad_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// The model's faces as OpenCASCADE numbers them (hexdom's patch k is face k).
TopTools_IndexedMapOfShape faces_of(const std::string& step) {
  STEPControl_Reader reader;
  EXPECT_EQ(reader.ReadFile(step.c_str()), IFSelect_RetDone);
  reader.TransferRoots();
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(reader.OneShape(), TopAbs_FACE, faces);
  return faces;
}

double distance_to(const TopoDS_Shape& face, const Point& p) {
  BRepExtrema_DistShapeShape d(BRepBuilderAPI_MakeVertex(gp_Pnt(p[0], p[1], p[2])).Vertex(), face);
  return d.IsDone() ? d.Value() : HUGE_VAL;
}

int exit_code_of(const std::function<void()>& read) {
  try {
    read();
  } catch (const Error& e) {
    return static_cast<int>(e.code());
  }
  return 0;
}

}  // namespace

TEST(Cad, ReadsAStepPartIntoItsFacesOnTheModel) {
  Surface s = read_surface(t20);
  ASSERT_TRUE(s.exact);
  const CadInfo& info = s.exact->info();
  EXPECT_EQ(info.format, "STEP");
  EXPECT_EQ(info.unit, "millimetre");
  EXPECT_EQ(info.solids, 1u);
  EXPECT_EQ(info.faces, 21u);
  EXPECT_EQ(info.edges, 48u);
  EXPECT_EQ(info.vertices, 28u);
  EXPECT_NEAR(info.volume, 18388.46, 0.1);  // OpenCASCADE's GProp (data/real/SOURCES.md: 18388)
  const std::set<int> patches(s.patch.begin(), s.patch.end());
  EXPECT_EQ(patches.size(), 21u);
  EXPECT_EQ(*patches.begin(), 1);
  EXPECT_EQ(s.patch_names.at(7), "face_7");
  const SurfaceReport r = check_surface(s);
  ASSERT_TRUE(r.valid()) << r.refusal;
  EXPECT_EQ(r.flipped_triangles, 0u) << "the faces' orientation is the model's";
  EXPECT_NEAR(r.volume, info.volume, 2e-3 * info.volume);
  // Every vertex on its face: BRepMesh's nodes are points of the surfaces.
  const TopTools_IndexedMapOfShape faces = faces_of(t20);
  const double diagonal = r.box.diagonal();
  double worst = 0;
  for (std::size_t t = 0; t < s.triangles.size(); t += 7)
    worst = std::max(worst, distance_to(faces(s.patch[t]), s.points[s.triangles[t][0]]));
  EXPECT_LT(worst, 1e-7 * diagonal);
}

// A STEP part meshed directly, against the same part meshed from Gmsh's triangulation of it at the defaults
// (t20 78.6 %, linkrods 55.0 % by volume, docs/benchmarks.md "CAD parts"): valid and conforming, the model's volume
// (OpenCASCADE's GProp) within 0.5 %, one boundary group per CAD face, every boundary vertex on its face.
struct StepPart {
  const char* file;
  std::size_t faces;
  double hex_floor;  // by volume: the part from Gmsh's triangles; measured t20 84.3, linkrods 61.7 %
};

void PrintTo(const StepPart& p, std::ostream* os) { *os << p.file; }  // the test's name in ctest's list

class StepParts : public ::testing::TestWithParam<StepPart> {};

TEST_P(StepParts, MeshOnTheModelWithAGroupPerFace) {
  const std::string step = fixtures::data(std::string("real/") + GetParam().file);
  const Surface s = read_surface(step);
  const MeshResult r = mesh(s, MeshOptions{});
  lattice::expect_solver_ready(r.mesh);
  const double volume = s.exact->info().volume;
  EXPECT_NEAR(r.stats.volume, volume, 5e-3 * volume);
  EXPECT_GE(r.stats.hex_ratio_volume, GetParam().hex_floor);
  std::set<int> groups;
  for (const BoundaryFace& f : r.mesh.boundary) groups.insert(f.patch);
  EXPECT_EQ(groups.size(), GetParam().faces) << "one boundary group per CAD face";
  EXPECT_EQ(r.mesh.patch_names.at(static_cast<int>(GetParam().faces)), "face_" + std::to_string(GetParam().faces));
  // Every boundary vertex on the model: on the face of one of its boundary faces, within 1e-6 of the diagonal.
  const TopTools_IndexedMapOfShape faces = faces_of(step);
  std::map<int, int> face_of;
  for (const BoundaryFace& f : r.mesh.boundary)
    for (int k = 0; k < f.size; ++k) face_of.emplace(f.v[k], f.patch);
  const double diagonal = r.surface.box.diagonal();
  double worst = 0;
  for (const auto& [v, face] : face_of) worst = std::max(worst, distance_to(faces(face), r.mesh.points[v]));
  EXPECT_LT(worst, 1e-6 * diagonal);
  EXPECT_EQ(r.snap.refused, 0u);
}

INSTANTIATE_TEST_SUITE_P(Cad, StepParts,
                         ::testing::Values(StepPart{"t20_data.step", 21, 0.786}, StepPart{"linkrods.step", 37, 0.55}),
                         [](const auto& info) { return std::string(info.param.file).substr(0, 4); });

// With --face-uv every face of t20 (flat, conical, cylindrical, the blends at the hexagon's corners) is resampled
// in its own (u, v): the points laid on it are on the face itself, not on its triangulation, and the triangulation
// made in the face's parameter plane is flipped to Delaunay on the surface; the resampled boundary is a valid solid
// of the same genus, and the part meshed so keeps the floor of the same part from Gmsh's triangles. Without it, none.
TEST(Cad, FacesAreResampledInTheirOwnParameters) {
  const Surface s = read_surface(t20);
  SurfaceOptions o;
  o.size_fraction = 0.02;
  EXPECT_EQ(resample(s, o, t20).result.face_maps, 0u);
  o.resample.face_uv = true;
  const SurfaceResult run = resample(s, o, t20);
  ASSERT_TRUE(run.result.resampled) << run.result.why_not;
  EXPECT_EQ(run.result.kept_patches, 0u);
  EXPECT_EQ(run.result.face_maps, 21u);
  EXPECT_GT(run.result.surface_flips, 0u);
  const Surface& out = run.result.surface;
  Surface checked = out;  // the check may renumber what it repairs
  const SurfaceReport report = check_surface(checked);
  EXPECT_TRUE(report.valid()) << report.refusal;
  EXPECT_EQ(report.genus, 1);
  // The points laid on the faces (order >= 0; the curves' are -1, put on the model with the rest later), each
  // against its own face (the resampled surface's patches are the input's feature patches, each on one face).
  const std::vector<int> face_of = patch_groups(s, detect_features(s, defaults::feature_angle));
  const TopTools_IndexedMapOfShape faces = faces_of(t20);
  double worst = 0;
  std::size_t laid = 0;
  for (std::size_t t = 0; t < out.triangles.size(); t += 5)
    for (int v : out.triangles[t]) {
      if (run.result.order[static_cast<std::size_t>(v)] < 0) continue;
      ++laid;
      const int face = face_of[static_cast<std::size_t>(out.patch[t])];
      worst = std::max(worst, distance_to(faces(face), out.points[v]));
    }
  EXPECT_GT(laid, 500u);
  EXPECT_LT(worst, 1e-7 * report.box.diagonal());
  MeshOptions m;
  m.face_uv = true;
  const MeshResult r = mesh(s, m);
  lattice::expect_solver_ready(r.mesh);
  EXPECT_NEAR(r.stats.volume, s.exact->info().volume, 5e-3 * s.exact->info().volume);
  EXPECT_GE(r.stats.hex_ratio_volume, 0.786);  // 82.9 % measured
}

// A cylinder's side is one periodic face, its seam a CAD edge: cut into disks, each laid out in the face's (u, v)
// unwrapped across the seam; every point laid on it on the cylinder itself, the boundary a valid solid.
TEST(Cad, APeriodicFaceIsResampledInItsOwnParameters) {
  const fs::path path = temp_dir() / "cylinder.brep";
  BRepTools::Write(BRepPrimAPI_MakeCylinder(1.0, 2.0).Shape(), path.c_str());
  const Surface s = read_surface(path.string());
  SurfaceOptions o;
  o.resample.size = 0.1;  // at 0.2 the chords round a unit radius lose 0.7 % of the volume, past the tolerance
  o.resample.face_uv = true;
  const SurfaceResult run = resample(s, o, path.string());
  ASSERT_TRUE(run.result.resampled) << run.result.why_not;
  EXPECT_EQ(run.result.kept_patches, 0u);
  EXPECT_GE(run.result.face_maps, 3u);  // the two disks, and the side in pieces
  Surface checked = run.result.surface;
  const SurfaceReport report = check_surface(checked);
  EXPECT_TRUE(report.valid()) << report.refusal;
  EXPECT_EQ(report.genus, 0);
  double worst = 0;
  std::size_t on_side = 0;
  for (std::size_t v = 0; v < run.result.surface.points.size(); ++v) {
    if (run.result.order[v] < 0) continue;
    const Point& p = run.result.surface.points[v];
    const double off = std::min({std::fabs(std::hypot(p[0], p[1]) - 1), std::fabs(p[2]), std::fabs(p[2] - 2)});
    worst = std::max(worst, off);
    on_side += p[2] > 0.1 && p[2] < 1.9;
  }
  EXPECT_GT(on_side, 100u);
  EXPECT_LT(worst, 1e-9);
}

TEST(Cad, BadCadFilesAreRefusedInOneLine) {
  const fs::path d = temp_dir();
  { std::ofstream(d / "empty.step"); }
  EXPECT_EQ(exit_code_of([&] { read_surface((d / "empty.step").string()); }), 3);
  // Cut in the middle of its DATA section.
  {
    std::ifstream in(t20, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(d / "truncated.step", std::ios::binary) << text.substr(0, text.size() / 2);
  }
  EXPECT_EQ(exit_code_of([&] { read_surface((d / "truncated.step").string()); }), 3);
  // One square face: an open shell.
  BRepTools::Write(BRepBuilderAPI_MakeFace(gp_Pln(gp::Origin(), gp::DZ()), 0, 1, 0, 1).Face(),
                   (d / "open.brep").c_str());
  EXPECT_EQ(exit_code_of([&] { read_surface((d / "open.brep").string()); }), 4);
  // An edge alone: no face, no solid.
  STEPControl_Writer writer;
  writer.Transfer(BRepBuilderAPI_MakeEdge(gp_Pnt(0, 0, 0), gp_Pnt(1, 0, 0)).Edge(), STEPControl_AsIs);
  writer.Write((d / "edge.step").c_str());
  EXPECT_EQ(exit_code_of([&] { read_surface((d / "edge.step").string()); }), 4);
  // From the command line: one line naming the file, the documented code, nothing written.
  for (const auto& [file, code] : std::vector<std::pair<std::string, int>>{{"empty.step", 3}, {"open.brep", 4}}) {
    const fs::path out = d / (file + ".msh");
    const CommandResult c = run_hexdom("-q mesh " + (d / file).string() + " -o " + out.string());
    EXPECT_EQ(c.code, code) << c.err;
    EXPECT_EQ(std::count(c.err.begin(), c.err.end(), '\n'), 1) << c.err;
    EXPECT_NE(c.err.find(file), std::string::npos) << c.err;
    EXPECT_TRUE(c.out.empty()) << c.out;
    EXPECT_FALSE(fs::exists(out));
  }
  // A BREP box is read like a STEP one.
  BRepTools::Write(BRepPrimAPI_MakeBox(2, 1, 1).Shape(), (d / "box.brep").c_str());
  const Surface box = read_surface((d / "box.brep").string());
  EXPECT_EQ(box.exact->info().format, "BREP");
  EXPECT_EQ(box.exact->info().faces, 6u);
}

// The curvature source measures the model's own surfaces: a sphere 1 / R at every vertex, a box 0; the
// triangulation's estimate of the sphere is off by its chords.
TEST(Cad, CurvatureComesFromTheModel) {
  const fs::path d = temp_dir();
  const double radius = 2;
  BRepTools::Write(BRepPrimAPI_MakeSphere(radius).Shape(), (d / "sphere.brep").c_str());
  BRepTools::Write(BRepPrimAPI_MakeBox(2, 1, 1).Shape(), (d / "box.brep").c_str());
  const Surface sphere = read_surface((d / "sphere.brep").string()), box = read_surface((d / "box.brep").string());
  const FeatureGraph f = detect_features(sphere);
  const std::vector<double> model = model_curvature(sphere, f), chords = vertex_curvature(sphere, f);
  std::size_t measured = 0;
  double chord_error = 0;
  for (std::size_t v = 0; v < sphere.points.size(); ++v) {
    if (std::fabs(sphere.points[v][2]) > radius - 1e-6) continue;  // the poles, where (u, v) is singular
    EXPECT_NEAR(model[v], 1 / radius, 1e-6) << v;
    chord_error = std::max(chord_error, std::fabs(chords[v] - 1 / radius));
    ++measured;
  }
  EXPECT_GT(measured, 20u);
  EXPECT_GT(chord_error, 1e-3);  // what the model's measure is for
  for (double k : model_curvature(box, detect_features(box))) EXPECT_EQ(k, 0.0);
}

// Solids written apart, fused (OpenCASCADE's general fuse) into solids that share faces, as a STEP file.
std::string step_of_solids(const std::vector<TopoDS_Shape>& solids, const std::string& name) {
  BRepAlgoAPI_BuilderAlgo fuse;
  TopTools_ListOfShape list;
  for (const TopoDS_Shape& s : solids) list.Append(s);
  fuse.SetArguments(list);
  fuse.Build();
  EXPECT_TRUE(fuse.IsDone());
  STEPControl_Writer writer;
  writer.Transfer(fuse.Shape(), STEPControl_AsIs);
  const std::string path = (temp_dir() / name).string();
  writer.Write(path.c_str());
  return path;
}

std::size_t cells_of(const MixedMesh& m, int region) {
  return static_cast<std::size_t>(
      std::count_if(m.cells.begin(), m.cells.end(), [&](const Cell& c) { return c.region == region; }));
}

// Per region, the volume of its cells; and the area of the faces two regions share, with the largest distance of
// their vertices from `on_face` (the shared face's equation, 0 on it).
struct RegionMeasures {
  std::map<int, double> volume;
  double shared_area = 0, off_face = 0;
};
RegionMeasures measure_regions(const MixedMesh& m, const std::function<double(const Point&)>& on_face) {
  RegionMeasures r;
  for (const Cell& c : m.cells) r.volume[c.region] += cell_volume(m.points, c.type, c.v.data());
  const std::vector<CellFace> faces = collect_faces(m.cells);
  for (std::size_t i = 0; i + 1 < faces.size(); ++i) {
    if (faces[i].key != faces[i + 1].key || m.cells[faces[i].cell].region == m.cells[faces[i + 1].cell].region)
      continue;
    const CellFace& f = faces[i];
    const Point& a = m.points[f.nodes[0]];
    for (int k = 1; k + 1 < f.size; ++k)
      r.shared_area += 0.5 * norm(cross(m.points[f.nodes[k]] - a, m.points[f.nodes[k + 1]] - a));
    for (int k = 0; k < f.size; ++k) r.off_face = std::max(r.off_face, std::fabs(on_face(m.points[f.nodes[k]])));
  }
  return r;
}

// Solids that share faces: one mesh, a region (volume group) each, conforming across the faces they share, which
// stay on the model — two boxes side by side (a plane between them), a cylinder inside a box (a curved face and two
// discs between them), a sphere inside a box (one closed face). A solid's cells fill its own volume.
TEST(Cad, SolidsSharingFacesMeshAsOneConformingMesh) {
  const std::string boxes = step_of_solids(
      {BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 1, 1, 1).Shape(), BRepPrimAPI_MakeBox(gp_Pnt(1, 0, 0), 1, 1, 1).Shape()},
      "two_boxes.step");
  const Surface s = read_surface(boxes);
  EXPECT_EQ(s.exact->info().solids, 2u);
  EXPECT_EQ(region_count(s), 2);
  Surface checked = s;
  const SurfaceReport report = check_surface(checked);
  ASSERT_TRUE(report.valid()) << report.refusal;
  EXPECT_NEAR(report.volume, 2.0, 1e-9);
  const MeshResult r = mesh(s, MeshOptions{});
  lattice::expect_solver_ready(r.mesh);
  EXPECT_NEAR(r.stats.volume, 2.0, 1e-9);
  {  // the same mesh on one thread
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    const MeshResult alone = mesh(s, MeshOptions{});
    EXPECT_EQ(alone.mesh.points, r.mesh.points);
    ASSERT_EQ(alone.mesh.cells.size(), r.mesh.cells.size());
    for (std::size_t c = 0; c < r.mesh.cells.size(); ++c)
      EXPECT_TRUE(alone.mesh.cells[c].v == r.mesh.cells[c].v && alone.mesh.cells[c].region == r.mesh.cells[c].region);
  }
  EXPECT_GE(r.stats.hex_ratio_volume, 0.95);  // 99.8 % measured (docs/benchmarks.md)
  const RegionMeasures boxes_measured = measure_regions(r.mesh, [](const Point& p) { return p[0] - 1; });
  ASSERT_EQ(boxes_measured.volume.size(), 2u);
  for (const auto& [region, volume] : boxes_measured.volume) EXPECT_NEAR(volume, 1.0, 1e-9) << "region " << region;
  EXPECT_NEAR(boxes_measured.shared_area, 1.0, 1e-9) << "the shared face covered once, by faces of both solids";
  EXPECT_LT(boxes_measured.off_face, 1e-12);
  // A group per CAD face, the shared one too: its faces those between the two solids, each once, on x = 1.
  std::map<int, double> group_area;
  for (const BoundaryFace& f : r.mesh.boundary) {
    const Point& a = r.mesh.points[f.v[0]];
    for (int k = 1; k + 1 < f.size; ++k)
      group_area[f.patch] += 0.5 * norm(cross(r.mesh.points[f.v[k]] - a, r.mesh.points[f.v[k + 1]] - a));
  }
  EXPECT_EQ(group_area.size(), 11u) << "a boundary group per CAD face";
  int shared_group = -1;
  for (const BoundaryFace& f : r.mesh.boundary) {
    bool on_plane = true;
    for (int k = 0; k < f.size; ++k) on_plane = on_plane && std::fabs(r.mesh.points[f.v[k]][0] - 1) < 1e-12;
    if (on_plane) {
      EXPECT_TRUE(shared_group < 0 || shared_group == f.patch) << "the faces on x = 1 are one group";
      shared_group = f.patch;
    }
  }
  ASSERT_GE(shared_group, 0);
  EXPECT_NEAR(group_area[shared_group], 1.0, 1e-9);
  for (const auto& [group, area] : group_area) EXPECT_NEAR(area, 1.0, 1e-9) << "group " << group;
  // From the command line, read back by Gmsh: a volume group per solid, with its cells.
  const std::string msh = (temp_dir() / "two_boxes.msh").string();
  const CommandResult c1 = run_hexdom("mesh " + boxes + " -o " + msh);
  ASSERT_EQ(c1.code, 0) << c1.err;
  EXPECT_NE(c1.out.find("solids: region_0 " + std::to_string(cells_of(r.mesh, 0)) + " cells, volume 1, region_1 " +
                        std::to_string(cells_of(r.mesh, 1)) + " cells, volume 1\n"),
            std::string::npos)
      << c1.out;
  const CommandResult g = run_python(std::string(HEXDOM_SOURCE_DIR) + "/tests/gmsh_groups.py " + msh);
  ASSERT_EQ(g.code, 0) << g.out;
  EXPECT_NE(g.out.find("2 " + std::to_string(shared_group + 1) + " face_" + std::to_string(shared_group) + " "),
            std::string::npos)
      << g.out;
  std::map<int, std::size_t> cells;
  for (const Cell& x : r.mesh.cells) cells[x.region]++;
  for (const auto& [region, n] : cells)
    EXPECT_NE(g.out.find("3 " + std::to_string(region + 1) + " region_" + std::to_string(region) + " " +
                         std::to_string(n) + "\n"),
              std::string::npos)
        << g.out;

  const double radius = 0.3, length = 1.0;
  const std::string inside =
      step_of_solids({BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 2, 1, 1).Shape(),
                      BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0.5, 0.5, 0.5), gp::DX()), radius, length).Shape()},
                     "box_cylinder.step");
  const MeshResult c = mesh(read_surface(inside), MeshOptions{});
  lattice::expect_solver_ready(c.mesh);
  EXPECT_NEAR(c.stats.volume, 2.0, 5e-3 * 2.0);
  EXPECT_GE(c.stats.hex_ratio_volume, 0.55);  // 64.2 % measured
  EXPECT_LE(c.stats.cells_below_0_1(), c.mesh.cells.size() / 1000);
  const RegionMeasures measured = measure_regions(c.mesh, [&](const Point& p) {
    const double rho = std::hypot(p[1] - 0.5, p[2] - 0.5);
    return std::min({std::fabs(rho - radius), std::fabs(p[0] - 0.5), std::fabs(p[0] - 1.5)});
  });
  ASSERT_EQ(measured.volume.size(), 2u);
  const double cylinder = M_PI * radius * radius * length;
  const double smaller = std::min(measured.volume.begin()->second, measured.volume.rbegin()->second);
  // The cylinder's cells fill the polygonal prism its resampled boundary makes: 1-2 % under the round one.
  EXPECT_LT(smaller, cylinder);
  EXPECT_GT(smaller, 0.97 * cylinder);
  // Covered once by flat faces: chords about h long round the circle take 0.5-1 % off the curved face's area.
  const double shared = 2 * M_PI * radius * length + 2 * M_PI * radius * radius;
  EXPECT_LT(measured.shared_area, shared);
  EXPECT_GT(measured.shared_area, 0.985 * shared);
  EXPECT_LT(measured.off_face, 1e-6) << "the shared faces' vertices on the model";

  // A sphere inside a box: a shared face with no border at all.
  const std::string ball = step_of_solids({BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 1, 1, 1).Shape(),
                                           BRepPrimAPI_MakeSphere(gp_Pnt(0.5, 0.5, 0.5), 0.3).Shape()},
                                          "box_sphere.step");
  const MeshResult b = mesh(read_surface(ball), MeshOptions{});
  lattice::expect_solver_ready(b.mesh);
  EXPECT_NEAR(b.stats.volume, 1.0, 1e-9);
  const RegionMeasures in_ball = measure_regions(b.mesh, [](const Point& p) {
    return norm(p - Point{0.5, 0.5, 0.5}) - 0.3;
  });
  ASSERT_EQ(in_ball.volume.size(), 2u);
  const double sphere = 4.0 / 3.0 * M_PI * 0.027;
  const double inner = std::min(in_ball.volume.begin()->second, in_ball.volume.rbegin()->second);
  EXPECT_LT(inner, sphere);
  EXPECT_GT(inner, 0.95 * sphere);
  EXPECT_LT(in_ball.off_face, 1e-6);
  EXPECT_GT(in_ball.shared_area, 0.97 * 4 * M_PI * 0.09);
}

// The names of a .msh input's physical surfaces reach every output, --group merges and names groups, and Gmsh's own
// reader sees them.
TEST(Groups, PhysicalNamesOfAMshInputSurviveAndMerge) {
  const fs::path d = temp_dir();
  Surface box = lattice::grid_box_surface(4, 0.25);
  box.patch.resize(box.triangles.size());
  for (std::size_t t = 0; t < box.triangles.size(); ++t) {
    const Vec3 n = area_normal(box, box.triangles[t]);
    int axis = 0;
    for (int k = 1; k < 3; ++k)
      if (std::fabs(n[k]) > std::fabs(n[axis])) axis = k;
    box.patch[t] = 1 + 2 * axis + (n[axis] > 0);  // 1..6: -x, +x, -y, +y, -z, +z
  }
  box.patch_names = {{1, "inlet"}, {2, "outlet"}, {3, "wall one"}};
  write_surface(box, (d / "box.msh").string());
  const Surface in = read_surface((d / "box.msh").string());
  EXPECT_EQ(in.patch, box.patch) << "a physical tag read back is the patch written";
  EXPECT_EQ(in.patch_names.at(3), "wall one");

  MeshOptions o;
  o.size = 0.25;
  o.groups = {{"walls", {3, 4, 5, 6}}};
  const MeshResult r = mesh(in, o);
  lattice::expect_solver_ready(r.mesh);
  std::map<int, std::size_t> faces;
  for (const BoundaryFace& f : r.mesh.boundary) faces[f.patch]++;
  ASSERT_EQ(faces.size(), 3u);
  EXPECT_EQ(faces.begin()->first, 1);
  EXPECT_EQ(faces.rbegin()->first, 3);
  EXPECT_EQ(faces[3], 4 * faces[1]) << "four sides merged, each as large as an end";
  EXPECT_EQ(r.mesh.patch_names.at(1), "inlet");
  EXPECT_EQ(r.mesh.patch_names.at(3), "walls");

  write_mesh(r.mesh, (d / "out.vtu").string());
  const MixedMesh vtu = read_mesh((d / "out.vtu").string());
  EXPECT_EQ(vtu.patch_names, (GroupNames{{1, "inlet"}, {2, "outlet"}, {3, "walls"}}));
  EXPECT_EQ(vtu.boundary.size(), r.mesh.boundary.size());
  const CommandResult vm = run_python("-c \"import meshio; m = meshio.read('" + (d / "out.vtu").string() +
                                      "'); print(sorted(set(b.type for b in m.cells)), len(m.cells))\"");
  EXPECT_EQ(vm.code, 0) << vm.out;
  EXPECT_NE(vm.out.find("'quad'"), std::string::npos) << vm.out;
  for (const std::string name : {"out.msh", "out22.msh"}) {
    WriteOptions w;
    if (name == "out22.msh") w.msh_version = MshVersion::v22;
    write_mesh(r.mesh, (d / name).string(), w);
    EXPECT_EQ(read_mesh((d / name).string()).patch_names, r.mesh.patch_names);
    const CommandResult g = run_python(std::string(HEXDOM_SOURCE_DIR) + "/tests/gmsh_groups.py " + (d / name).string());
    ASSERT_EQ(g.code, 0) << g.out;
    const std::string& out = g.out;
    EXPECT_NE(out.find("2 2 inlet " + std::to_string(faces[1]) + "\n"), std::string::npos) << out;
    EXPECT_NE(out.find("2 4 walls " + std::to_string(faces[3]) + "\n"), std::string::npos) << out;
    EXPECT_NE(out.find("3 1 region_0 " + std::to_string(r.mesh.cells.size()) + "\n"), std::string::npos) << out;
  }
  write_mesh(r.mesh, (d / "out.inp").string());
  const std::string inp = slurp(d / "out.inp");
  EXPECT_NE(inp.find("*SURFACE, TYPE=ELEMENT, NAME=inlet\n"), std::string::npos);
  EXPECT_NE(inp.find("*SURFACE, TYPE=ELEMENT, NAME=walls\n"), std::string::npos);

  // From the command line, and an id the boundary does not have refused before the work.
  const CommandResult c = run_hexdom("-q mesh " + (d / "box.msh").string() + " --size 0.25 -o " +
                                     (d / "cli.msh").string() + " --group walls=3,4,5,6 --group ends=1,2");
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_EQ(read_mesh((d / "cli.msh").string()).patch_names, (GroupNames{{1, "ends"}, {3, "walls"}}));
  for (const std::string bad : {"walls=3,9", "walls=", "=3", "walls=3,,4", "walls=3,3", "walls=-1"}) {
    const CommandResult b =
        run_hexdom("-q mesh " + (d / "box.msh").string() + " -o " + (d / "bad.msh").string() + " --group " + bad);
    EXPECT_EQ(b.code, 2) << bad << ": " << b.err;
    EXPECT_EQ(std::count(b.err.begin(), b.err.end(), '\n'), 1) << b.err;
    EXPECT_FALSE(fs::exists(d / "bad.msh"));
  }
}
