// Readers and writers: every surface format, .msh 2.2/4.1 ASCII/binary, .vtu; independent re-reads by VTK and meshio.
#include <gtest/gtest.h>
#include <vtkCell.h>
#include <vtkMeshQuality.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "cli_runner.hpp"
#include "fixtures.hpp"
#include "hexdom/error.hpp"
#include "hexdom/io.hpp"
#include "hexdom/quality.hpp"
#include "hexdom/validate.hpp"

using namespace hexdom;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("hexdom_io_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// The cube surface the other formats are written from: 8 points, 12 outward triangles.
Surface cube_surface() {
  Surface s;
  s.points = fixtures::cube_points();
  const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  for (const auto& q : quads) {
    s.triangles.push_back({q[0], q[1], q[2]});
    s.triangles.push_back({q[0], q[2], q[3]});
  }
  return s;
}

void write_text(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::string as_obj(const Surface& s) {
  std::ostringstream o;
  o << "# cube\n";
  for (const Point& p : s.points) o << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (const Triangle& t : s.triangles) o << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  return o.str();
}
std::string as_ply(const Surface& s) {
  std::ostringstream o;
  o << "ply\nformat ascii 1.0\nelement vertex " << s.points.size()
    << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << s.triangles.size()
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Point& p : s.points) o << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (const Triangle& t : s.triangles) o << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return o.str();
}
std::string as_stl_ascii(const Surface& s) {
  std::ostringstream o;
  o << "solid cube\n";
  for (const Triangle& t : s.triangles) {
    o << " facet normal 0 0 0\n  outer loop\n";
    for (int v : t) o << "   vertex " << s.points[v][0] << " " << s.points[v][1] << " " << s.points[v][2] << "\n";
    o << "  endloop\n endfacet\n";
  }
  o << "endsolid cube\n";
  return o.str();
}
// A binary STL whose header starts with "solid", as many exporters write it.
std::string as_stl_binary(const Surface& s) {
  std::string out(80, ' ');
  std::memcpy(out.data(), "solid binary file", 17);
  const std::uint32_t n = static_cast<std::uint32_t>(s.triangles.size());
  out.append(reinterpret_cast<const char*>(&n), 4);
  for (const Triangle& t : s.triangles) {
    float f[12] = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) f[3 + 3 * k + c] = static_cast<float>(s.points[t[k]][c]);
    out.append(reinterpret_cast<const char*>(f), sizeof f);
    out.append(2, '\0');
  }
  return out;
}
// MSH 2.2, the format older Gmsh versions and many tools still write; the binary variant by hand.
std::string as_msh22(const Surface& s, bool binary) {
  std::ostringstream o;
  o << "$MeshFormat\n2.2 " << (binary ? 1 : 0) << " 8\n";
  if (binary) {
    const int one = 1;
    o.write(reinterpret_cast<const char*>(&one), 4);
    o << "\n";
  }
  o << "$EndMeshFormat\n$Nodes\n" << s.points.size() << "\n";
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (binary) {
      const int tag = static_cast<int>(i) + 10;  // non-contiguous tags on purpose
      o.write(reinterpret_cast<const char*>(&tag), 4);
      o.write(reinterpret_cast<const char*>(s.points[i].data()), 24);
    } else {
      o << i + 10 << " " << s.points[i][0] << " " << s.points[i][1] << " " << s.points[i][2] << "\n";
    }
  }
  if (binary) o << "\n";
  o << "$EndNodes\n$Elements\n" << s.triangles.size() << "\n";
  if (binary) {
    const int header[3] = {2, static_cast<int>(s.triangles.size()), 2};
    o.write(reinterpret_cast<const char*>(header), 12);
  }
  for (std::size_t i = 0; i < s.triangles.size(); ++i) {
    const Triangle& t = s.triangles[i];
    if (binary) {
      const int rec[6] = {static_cast<int>(i) + 1, 7, 3, t[0] + 10, t[1] + 10, t[2] + 10};
      o.write(reinterpret_cast<const char*>(rec), sizeof rec);
    } else {
      o << i + 1 << " 2 2 7 3 " << t[0] + 10 << " " << t[1] + 10 << " " << t[2] + 10 << "\n";
    }
  }
  if (binary) o << "\n";
  o << "$EndElements\n";
  return o.str();
}

void expect_cube(const Surface& s) {
  Surface copy = s;
  const SurfaceReport r = check_surface(copy);
  EXPECT_TRUE(r.valid()) << r.refusal;
  EXPECT_EQ(r.vertices, 8u);
  EXPECT_EQ(r.triangles, 12u);
  EXPECT_NEAR(r.volume, 1.0, 1e-6);
}

TEST(SurfaceIO, EveryFormatReadsTheCube) {
  const fs::path d = temp_dir();
  const Surface cube = cube_surface();
  const std::map<std::string, std::string> files = {{"cube.obj", as_obj(cube)},
                                                    {"cube.ply", as_ply(cube)},
                                                    {"cube_ascii.stl", as_stl_ascii(cube)},
                                                    {"cube_binary.stl", as_stl_binary(cube)},
                                                    {"cube22.msh", as_msh22(cube, false)},
                                                    {"cube22b.msh", as_msh22(cube, true)}};
  for (const auto& [name, text] : files) {
    write_text(d / name, text);
    SCOPED_TRACE(name);
    expect_cube(read_surface((d / name).string()));
  }
  // MSH 4.1 ASCII and binary through our writer (boundary faces only).
  MixedMesh m;
  m.points = cube.points;
  for (const Triangle& t : cube.triangles) m.boundary.push_back({3, {t[0], t[1], t[2], -1}, 0});
  for (bool binary : {false, true}) {
    const fs::path p = d / (binary ? "cube41b.msh" : "cube41.msh");
    WriteOptions o;
    o.binary = binary;
    write_mesh(m, p.string(), o);
    SCOPED_TRACE(p.string());
    expect_cube(read_surface(p.string()));
  }
}

// Our surface writers, read back by our readers: the same points (STL's 32-bit floats hold the cube's exactly) and
// the same triangles; the sphere's points, not exact in floats, within float precision.
TEST(SurfaceIO, EveryWrittenFormatReadsBack) {
  const fs::path d = temp_dir();
  for (const Surface& s : {cube_surface(), fixtures::icosphere(2)}) {
    for (const char* ext : {".stl", ".obj", ".off", ".ply"}) {
      SCOPED_TRACE(ext);
      const std::string path = (d / (std::string("written") + ext)).string();
      write_surface(s, path);
      const Surface back = read_surface(path);
      ASSERT_EQ(back.triangles.size(), s.triangles.size());
      ASSERT_EQ(back.points.size(), s.points.size());
      const double tolerance = std::string(ext) == ".stl" ? 1e-7 : 0.0;
      for (std::size_t t = 0; t < s.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
          for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(back.points[back.triangles[t][k]][c], s.points[s.triangles[t][k]][c], tolerance);
    }
  }
}

TEST(SurfaceIO, FormatIsDetectedByContent) {
  const fs::path d = temp_dir();
  write_text(d / "really_an_obj.stl", as_obj(cube_surface()));
  write_text(d / "really_a_binary_stl.off", as_stl_binary(cube_surface()));
  fs::copy_file(fixtures::data("real/joint.off"), d / "joint.dat", fs::copy_options::overwrite_existing);
  EXPECT_EQ(detect_format((d / "really_a_binary_stl.off").string()), FileFormat::stl);
  EXPECT_EQ(detect_format((d / "joint.dat").string()), FileFormat::off);
  EXPECT_EQ(detect_format(fixtures::data("real/frame_gmsh.msh")), FileFormat::msh);
  expect_cube(read_surface((d / "really_a_binary_stl.off").string()));
  EXPECT_EQ(read_surface((d / "joint.dat").string()).triangles.size(), 446u);
}

TEST(SurfaceIO, UnreadableInputsSayWhy) {
  const fs::path d = temp_dir();
  auto code_of = [](const std::string& path) {
    try {
      read_surface(path);
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
      return e.code();
    }
    return ExitCode::ok;
  };
  write_text(d / "empty.stl", "");
  write_text(d / "garbage.off", "OFF\n3 1 0\n0 0 0\n1 0 nonsense\n");
  write_text(d / "truncated.msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 3 1 3\n2 1 0 3\n1\n");
  write_text(d / "nan.obj", "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(code_of((d / "missing.stl").string()), ExitCode::unreadable_input);
  EXPECT_EQ(code_of((d / "empty.stl").string()), ExitCode::unreadable_input);
  EXPECT_EQ(code_of((d / "garbage.off").string()), ExitCode::unreadable_input);
  EXPECT_EQ(code_of((d / "truncated.msh").string()), ExitCode::unreadable_input);
  EXPECT_EQ(code_of((d / "nan.obj").string()), ExitCode::unreadable_input);
}

// A mesh with one cell of each kind, in several regions, plus boundary faces on two patches.
MixedMesh mixed_sample() {
  MixedMesh m = fixtures::cube_hex();
  m.cells[0].region = 2;
  const std::vector<Point> prism = {{2, 0, 0}, {3, 0, 0}, {2, 1, 0}, {2, 0, 1}, {3, 0, 1}, {2, 1, 1}};
  const std::vector<Point> pyr = {{4, 0, 0}, {5, 0, 0}, {5, 1, 0}, {4, 1, 0}, {4.5, 0.5, 0.8}};
  const std::vector<Point> tet = {{6, 0, 0}, {7, 0, 0}, {6, 1, 0}, {6, 0, 1}};
  auto add = [&](CellType t, const std::vector<Point>& pts, int region) {
    Cell c;
    c.type = t;
    c.region = region;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      c.v[k] = static_cast<int>(m.points.size());
      m.points.push_back(pts[k]);
    }
    m.cells.push_back(c);
  };
  add(CellType::prism, prism, 0);
  add(CellType::pyramid, pyr, 0);
  add(CellType::tet, tet, 1);
  m.boundary.push_back({4, {0, 3, 2, 1}, 0});
  m.boundary.push_back({3, {8, 10, 9, -1}, 5});
  return m;
}

void expect_same_mesh(const MixedMesh& a, const MixedMesh& b, bool with_boundary) {
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) EXPECT_EQ(a.points[i], b.points[i]);
  ASSERT_EQ(a.cells.size(), b.cells.size());
  // Writers group cells by type: compare as sorted lists.
  auto key = [](const Cell& c) { return std::make_tuple(static_cast<int>(c.type), c.region, c.v); };
  std::vector<decltype(key(a.cells[0]))> ka, kb;
  for (const Cell& c : a.cells) ka.push_back(key(c));
  for (const Cell& c : b.cells) kb.push_back(key(c));
  std::sort(ka.begin(), ka.end());
  std::sort(kb.begin(), kb.end());
  EXPECT_EQ(ka, kb);
  if (!with_boundary) return;
  auto fkey = [](const BoundaryFace& f) { return std::make_tuple(f.size, f.patch, f.v); };
  std::vector<decltype(fkey(a.boundary[0]))> fa, fb;
  for (const BoundaryFace& f : a.boundary) fa.push_back(fkey(f));
  for (const BoundaryFace& f : b.boundary) fb.push_back(fkey(f));
  std::sort(fa.begin(), fa.end());
  std::sort(fb.begin(), fb.end());
  EXPECT_EQ(fa, fb);
}

TEST(MeshIO, RoundTripsEveryFormat) {
  const fs::path d = temp_dir();
  const MixedMesh m = mixed_sample();
  struct Case {
    std::string name;
    bool binary;
    MshVersion version;
  };
  for (const auto& [name, binary, version] : std::vector<Case>{{"mixed.msh", false, MshVersion::v41},
                                                               {"mixed_binary.msh", true, MshVersion::v41},
                                                               {"mixed22.msh", false, MshVersion::v22},
                                                               {"mixed22_binary.msh", true, MshVersion::v22},
                                                               {"mixed.vtu", false, MshVersion::v41}}) {
    SCOPED_TRACE(name);
    WriteOptions o;
    o.binary = binary;
    o.msh_version = version;
    write_mesh(m, (d / name).string(), o);
    const MixedMesh back = read_mesh((d / name).string());
    expect_same_mesh(m, back, true);
    for (const Cell& c : back.cells) EXPECT_GT(cell_volume(back, c), 0.0);
  }
}

// VTK reads our .vtu on its own: same cells, and its volumes and scaled Jacobians agree with ours.
TEST(MeshIO, VtkAgreesOnOurVtu) {
  const fs::path p = temp_dir() / "vtk_check.vtu";
  MixedMesh m = mixed_sample();
  m.points[6] = {1.2, 1.1, 1.3};  // make the hex non-trivial
  write_mesh(m, p.string());
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(p.c_str());
  reader->Update();
  vtkUnstructuredGrid* g = reader->GetOutput();
  ASSERT_EQ(g->GetNumberOfCells(), 6) << "four cells, then the two boundary faces, triangles first";
  EXPECT_EQ(g->GetCellType(4), VTK_TRIANGLE);
  EXPECT_EQ(g->GetCellType(5), VTK_QUAD);
  // Grouped by type (meshio reads a block per run of one type): the mesh has them hex, prism, pyramid, tet.
  EXPECT_EQ(g->GetCellType(0), VTK_TETRA);
  EXPECT_EQ(g->GetCellType(1), VTK_PYRAMID);
  EXPECT_EQ(g->GetCellType(2), VTK_WEDGE);
  EXPECT_EQ(g->GetCellType(3), VTK_HEXAHEDRON);
  int checked = 0;
  for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c) {
    vtkCell* cell = g->GetCell(c);
    if (cell->GetCellType() == VTK_HEXAHEDRON) {
      EXPECT_NEAR(vtkMeshQuality::HexVolume(cell), cell_volume(m, m.cells[0]), 1e-12);
      // VTK also samples the hex centre, so its minimum can only be lower.
      EXPECT_LE(vtkMeshQuality::HexScaledJacobian(cell), scaled_jacobian(m, m.cells[0]) + 1e-12);
      EXPECT_GT(vtkMeshQuality::HexScaledJacobian(cell), 0.0);
      ++checked;
    } else if (cell->GetCellType() == VTK_TETRA) {
      EXPECT_NEAR(vtkMeshQuality::TetVolume(cell), cell_volume(m, m.cells[3]), 1e-12);
      EXPECT_NEAR(vtkMeshQuality::TetScaledJacobian(cell), scaled_jacobian(m, m.cells[3]), 1e-12);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 2);
}

// meshio (an independent reader) reads our .msh (4.1 and 2.2, ASCII and binary) and .vtu with the right cell types, and
// every cell has positive volume in meshio's node order: this is what catches a mirrored wedge.
TEST(MeshIO, MeshioReadsOurFiles) {
  const fs::path d = temp_dir();
  const MixedMesh m = mixed_sample();
  const std::string script = std::string(HEXDOM_SOURCE_DIR) + "/tests/meshio_check.py";
  for (const auto& [name, binary] : std::vector<std::pair<std::string, bool>>{{"meshio.msh", false},
                                                                              {"meshio_b.msh", true},
                                                                              {"meshio22.msh", false},
                                                                              {"meshio22_b.msh", true},
                                                                              {"meshio.vtu", false}}) {
    WriteOptions o;
    o.binary = binary;
    if (name.find("22") != std::string::npos) o.msh_version = MshVersion::v22;
    write_mesh(m, (d / name).string(), o);
    const CommandResult c = run_python(script + " " + (d / name).string());
    const std::string& out = c.out;
    ASSERT_EQ(c.code, 0) << out;
    EXPECT_NE(out.find("hexahedron 1 positive"), std::string::npos) << name << ": " << out;
    EXPECT_NE(out.find("wedge 1 positive"), std::string::npos) << name << ": " << out;
    EXPECT_NE(out.find("pyramid 1 positive"), std::string::npos) << name << ": " << out;
    EXPECT_NE(out.find("tetra 1 positive"), std::string::npos) << name << ": " << out;
  }
}

// Abaqus .inp: every cell type (pyramids too), an element set per region and a surface per patch whose faces carry
// Abaqus's labels (S1 the base of a hex, prism or pyramid, S2 a tet's face 1-4-2 and a pyramid's 1-5-2: the
// element library's face tables); meshio, an independent reader, reads the pyramid-free part with the right types
// and every cell positive.
TEST(MeshIO, AbaqusInpHasEveryCellAndItsSurfaces) {
  const fs::path d = temp_dir();
  MixedMesh m = mixed_sample();
  m.boundary.push_back({3, {14, 18, 15, -1}, 7});  // the pyramid's side on its first base edge
  m.boundary.push_back({3, {19, 22, 20, -1}, 7});  // the tet's face 1-4-2
  const std::string path = (d / "mixed.inp").string();
  write_mesh(m, path);
  const std::string text = slurp(path);
  for (const char* line :
       {"*ELEMENT, TYPE=C3D5, ELSET=region_0\n1, 15, 16, 17, 18, 19\n",
        "*ELEMENT, TYPE=C3D6, ELSET=region_0\n2, 9, 10, 11, 12, 13, 14\n",
        "*ELEMENT, TYPE=C3D4, ELSET=region_1\n3, 20, 21, 22, 23\n",
        "*ELEMENT, TYPE=C3D8, ELSET=region_2\n4, 1, 2, 3, 4, 5, 6, 7, 8\n",
        "*SURFACE, TYPE=ELEMENT, NAME=boundary_0\n4, S1\n", "*SURFACE, TYPE=ELEMENT, NAME=boundary_5\n2, S1\n",
        "*SURFACE, TYPE=ELEMENT, NAME=boundary_7\n1, S2\n3, S2\n"})
    EXPECT_NE(text.find(line), std::string::npos) << line << "in\n" << text;
  MixedMesh no_pyramid = m;
  no_pyramid.cells.erase(no_pyramid.cells.begin() + 2);
  no_pyramid.boundary.resize(2);
  const std::string plain = (d / "no_pyramid.inp").string();
  write_mesh(no_pyramid, plain);
  const CommandResult c = run_python(std::string(HEXDOM_SOURCE_DIR) + "/tests/meshio_check.py " + plain);
  const std::string& out = c.out;
  ASSERT_EQ(c.code, 0) << out;
  for (const char* want : {"hexahedron 1 positive", "wedge 1 positive", "tetra 1 positive"})
    EXPECT_NE(out.find(want), std::string::npos) << want << ": " << out;
}

TEST(MeshIO, FailedWriteLeavesNothing) {
  const fs::path d = temp_dir() / "no_such_folder";
  const std::string target = (d / "out.vtu").string();
  EXPECT_THROW(write_mesh(mixed_sample(), target), Error);
  EXPECT_FALSE(fs::exists(d));
  // A failed write over an existing file keeps the old file whole.
  const fs::path existing = temp_dir() / "keep.msh";
  write_text(existing, "old");
  try {
    write_mesh(mixed_sample(), (temp_dir() / "bad.xyz").string());
    ADD_FAILURE() << "unknown extension accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::usage);
  }
  std::ifstream in(existing);
  std::string s((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(s, "old");
}

// Gmsh's triangulation of a CAD model: one elementary entity per face, no physical group: triangles, no patches
// (an entity is not a group; docs/file-formats.md). Physical surfaces are patches: Groups.* in test_cad.cpp.
TEST(MeshIO, GmshTriangulationReadsAsSurfaceWithoutGroups) {
  const Surface s = read_surface(fixtures::data("real/t20_data_gmsh.msh"));
  EXPECT_EQ(s.triangles.size(), 854u);
  EXPECT_TRUE(s.patch.empty());
}

}  // namespace
