// The hexdom executable as a user runs it: exit codes, one-line errors, JSON output.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <cmath>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.hpp"
#include "fixtures.hpp"

namespace fs = std::filesystem;

namespace {

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

TEST(Cli, VersionAndHelp) {
  const CommandResult version = run_hexdom("--version");
  EXPECT_EQ(version.code, 0);
  // The libraries it was built with, each with a version number.
  for (const char* library :
       {"CGAL 5.", "TetGen 1.5", "Eigen 3.", "oneTBB 20", "VTK 9.", "OpenCASCADE 7.", "nlohmann_json 3.", "CLI11 2."})
    EXPECT_NE(version.out.find(library), std::string::npos) << library << " in " << version.out;
  const CommandResult help = run_hexdom("--help");
  EXPECT_EQ(help.code, 0);
  for (const char* sub : {"check", "stats", "mesh", "surface", "field", "recombine", "compare"})
    EXPECT_NE(help.out.find(sub), std::string::npos) << sub;
  EXPECT_EQ(run_hexdom("check --help").code, 0);
}

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(run_hexdom("").code, 2);
  EXPECT_EQ(run_hexdom("check").code, 2);
  EXPECT_EQ(run_hexdom("frobnicate").code, 2);
  EXPECT_EQ(run_hexdom("check x.stl --feature-angle 500").code, 2);
}

TEST(Cli, CheckValidAndJson) {
  const CommandResult r = run_hexdom("check " + fixtures::data("real/joint.off"));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("genus 2"), std::string::npos) << r.out;
  const CommandResult j = run_hexdom("check --json " + fixtures::data("real/pinion.off"));
  ASSERT_EQ(j.code, 0) << j.err;
  const auto doc = nlohmann::json::parse(j.out);
  EXPECT_EQ(doc["valid"], true);
  EXPECT_EQ(doc["triangles"], 1300);
  EXPECT_EQ(doc["genus"], 1);
  EXPECT_NEAR(doc["volume"].get<double>(), 0.821014, 1e-5);
}

// Every broken file in data/bad gets the answer its SOURCES.md expects, with a one-line message naming it.
TEST(Cli, BadFilesGetTheirAnswer) {
  const std::pair<const char*, int> cases[] = {{"man.off", 4},
                                               {"elk.off", 4},
                                               {"bad-stl-wing.stl", 4},
                                               {"bad-stl-tardis.stl", 4},
                                               {"mech-holes-shark.off", 4},
                                               {"cow.off", 4},
                                               {"boeing.off", 0},
                                               {"cube-shuffled.off", 0}};
  for (const auto& [file, code] : cases) {
    const std::string path = fixtures::data(std::string("bad/") + file);
    const CommandResult r = run_hexdom("check -q " + path);
    EXPECT_EQ(r.code, code) << file << ": " << r.err;
    if (code != 0) {
      EXPECT_EQ(lines(r.err), 1) << r.err;
      EXPECT_EQ(r.err.rfind("hexdom: " + path + ": ", 0), 0u) << r.err;
    } else {
      EXPECT_NE(r.err.find("repaired: reoriented"), std::string::npos) << r.err;
    }
  }
}

// A wrong output extension is found before the work: one line, exit 2, nothing written.
TEST(Cli, UnknownOutputExtensionFailsBeforeTheWork) {
  const CommandResult r = run_hexdom("mesh " + fixtures::data("paper/cube_h0.1.stl") + " -o part.vtk");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "hexdom: part.vtk: unknown output format '.vtk' (use .vtu, .msh, .inp, .cgns)\n");
  EXPECT_EQ(r.err.find("reading"), std::string::npos) << "the work started: " << r.err;
  const CommandResult s = run_hexdom("surface " + fixtures::data("paper/cube_h0.1.stl") + " -o part.step");
  EXPECT_EQ(s.code, 2);
  EXPECT_NE(s.err.find(".stl, .obj, .off, .ply"), std::string::npos) << s.err;
}

TEST(Cli, UnreadableInputExitsThree) {
  const CommandResult r = run_hexdom("check /nonexistent/part.stl");
  EXPECT_EQ(r.code, 3);
  EXPECT_EQ(lines(r.err), 1);
  EXPECT_EQ(run_hexdom("stats " + fixtures::data("real/joint.off")).code, 3);
}

TEST(Cli, SurfaceResamplesTheBoundary) {
  const fs::path out = fs::temp_directory_path() / ("hexdom_cli_surface_" + std::to_string(::getpid()) + ".vtu");
  const CommandResult r =
      run_hexdom("surface " + fixtures::data("paper/cube_h0.1.stl") + " -o " + out.string() + " --size 0.1");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("116 points on feature curves"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("genus 0"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(out));
}

TEST(Cli, StatsJson) {
  const fs::path p = fs::temp_directory_path() / ("hexdom_cli_stats_" + std::to_string(::getpid()) + ".msh");
  {
    std::ofstream out(p);
    // A unit cube and, apart from it, a flat tetrahedron 0.01 high (a sliver: scaled Jacobian under 0.1).
    out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n12\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n"
           "5 0 0 1\n6 1 0 1\n7 1 1 1\n8 0 1 1\n9 0 0 2\n10 1 0 2\n11 0 1 2\n12 0.3 0.3 2.01\n$EndNodes\n"
           "$Elements\n2\n1 5 2 1 1 1 2 3 4 5 6 7 8\n2 4 2 1 1 9 10 11 12\n$EndElements\n";
  }
  const CommandResult r = run_hexdom("stats --json " + p.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["cells_by_type"]["hexahedron"]["count"], 1);
  EXPECT_DOUBLE_EQ(doc["hex_ratio"]["number"].get<double>(), 0.5);
  EXPECT_EQ(doc["conformity"]["conforming"], true);
  EXPECT_NEAR(doc["boundary"]["enclosed_volume"].get<double>(), 1.0 + 0.01 / 6, 1e-12);
  // The quality histograms: the cube in the top bin, the sliver in the first, counted as the one cell below 0.1.
  EXPECT_EQ(doc["cells_by_type"]["hexahedron"]["quality_histogram"][9], 1);
  EXPECT_EQ(doc["cells_by_type"]["tetrahedron"]["quality_histogram"][0], 1);
  EXPECT_EQ(doc["cells_below_0_1"], 1);
  const CommandResult text = run_hexdom("stats " + p.string());
  EXPECT_NE(text.out.find("quality: 1 cells below 0.1 (50.00 %), worst 0.0"), std::string::npos) << text.out;
}

}  // namespace

namespace {

TEST(Cli, MeshWritesAValidMesh) {
  const fs::path dir = fs::temp_directory_path() / ("hexdom_cli_mesh_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const char* name : {"cube.vtu", "cube.msh"}) {
    const fs::path out = dir / name;
    const CommandResult r =
        run_hexdom("mesh -q " + fixtures::data("paper/cube_h0.1.stl") + " -o " + out.string() + " --size 0.2");
    ASSERT_EQ(r.code, 0) << r.err;
    ASSERT_TRUE(fs::exists(out));
    const CommandResult s = run_hexdom("stats --json " + out.string());
    ASSERT_EQ(s.code, 0) << s.err;
    const auto doc = nlohmann::json::parse(s.out);
    EXPECT_EQ(doc["validity"]["valid"], true);
    EXPECT_EQ(doc["conformity"]["conforming"], true);
    EXPECT_NEAR(doc["volume"].get<double>(), 1.0, 1e-12);
  }
  // Only the outputs: no temporary file is left behind.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 2);
}

TEST(Cli, MeshOfBadInputWritesNothing) {
  const fs::path out = fs::temp_directory_path() / ("hexdom_cli_bad_" + std::to_string(::getpid()) + ".vtu");
  for (const char* f : {"bad/man.off", "bad/mech-holes-shark.off", "bad/cow.off"}) {
    const CommandResult r = run_hexdom("mesh -q " + fixtures::data(f) + " -o " + out.string());
    EXPECT_EQ(r.code, 4) << f << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  const CommandResult w = run_hexdom("mesh -q " + fixtures::data("real/joint.off") + " -o /nonexistent/dir/x.vtu");
  EXPECT_EQ(w.code, 6) << w.err;
}

}  // namespace

namespace {

TEST(Cli, RecombineATetMeshFile) {
  const fs::path dir = fs::temp_directory_path() / ("hexdom_cli_rec_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // A tet mesh made by TetGen through `mesh --level hex` is not what we want here: write an all-tet one by
  // recombining with no candidates allowed (min quality 1 keeps every tet), then recombine that file for real.
  const fs::path tets = dir / "tets.msh", out = dir / "out.vtu";
  CommandResult r =
      run_hexdom("mesh -q " + fixtures::data("real/t20_data_gmsh.msh") + " -o " + tets.string() + " --min-quality 1");
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_hexdom("stats --json " + tets.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["cells"],
            nlohmann::json::parse(r.out)["cells_by_type"]["tetrahedron"]["count"]);
  const fs::path report = dir / "recombine.json";
  r = run_hexdom("-v recombine " + tets.string() + " -o " + out.string() + " --report " + report.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("peak memory"), std::string::npos) << r.out;  // -v: each stage's figures
  const auto rep = nlohmann::json::parse(slurp(report));
  EXPECT_EQ(rep["schema"], "hexdom.recombine");
  r = run_hexdom("stats --json " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(rep["stats"]["cells"], doc["cells"]);
  EXPECT_EQ(doc["conformity"]["conforming"], true);
  EXPECT_EQ(doc["validity"]["valid"], true);
  EXPECT_GT(doc["cells_by_type"]["hexahedron"]["count"].get<int>(), 0);
  // A mixed mesh is not a tet mesh: refused, nothing written.
  const fs::path again = dir / "again.vtu";
  r = run_hexdom("recombine -q " + out.string() + " -o " + again.string());
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_EQ(lines(r.err), 1);
  EXPECT_FALSE(fs::exists(again));
  EXPECT_EQ(run_hexdom("recombine " + tets.string() + " -o x.vtu --level cubes").code, 2);
}

}  // namespace

namespace {

TEST(Cli, FieldWritesTheFrameFieldAndTheCrossField) {
  const fs::path dir = fs::temp_directory_path() / ("hexdom_cli_field_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path out = dir / "field.vtu";
  const CommandResult r =
      run_hexdom("field " + fixtures::data("paper/cube_h0.1.stl") + " -o " + out.string() + " --size 0.25");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("smoothness: min 1"), std::string::npos) << r.out;  // the cube's field is smooth everywhere
  EXPECT_NE(r.out.find("energy"), std::string::npos);
  ASSERT_TRUE(fs::exists(out));
  ASSERT_TRUE(fs::exists(dir / "field_surface.vtu"));
  // An independent reader sees the arrays.
  const std::string cmd = "/usr/bin/python3 -c \"import meshio; m = meshio.read('" + out.string() +
                          "'); s = meshio.read('" + (dir / "field_surface.vtu").string() +
                          "'); print(sorted(m.point_data), sorted(s.point_data))\"";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  char buffer[512] = {};
  const std::string got = std::fgets(buffer, sizeof buffer, pipe) ? buffer : "";
  ::pclose(pipe);
  EXPECT_NE(got.find("'u', 'v', 'w'"), std::string::npos) << got;
  EXPECT_NE(got.find("'cross_d1', 'cross_d2'"), std::string::npos) << got;
  EXPECT_EQ(run_hexdom("field " + fixtures::data("paper/cube_h0.1.stl") + " -o " + (dir / "f.msh").string()).code, 2);
  EXPECT_EQ(run_hexdom("field " + fixtures::data("bad/man.off") + " -o " + (dir / "bad.vtu").string()).code, 4);
  EXPECT_FALSE(fs::exists(dir / "bad.vtu"));
}

}  // namespace

namespace {

// The same input and options give the same file, bit for bit, with 1 and 2 threads.
TEST(Cli, MeshIsTheSameWhateverTheThreads) {
  const fs::path dir = fs::temp_directory_path() / ("hexdom_cli_det_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (int t : {1, 2}) {
    const CommandResult r =
        run_hexdom("mesh -q --threads " + std::to_string(t) + " " + fixtures::data("paper/cube_hemisphere_h0.05.stl") +
                   " -o " + (dir / ("t" + std::to_string(t) + ".msh")).string() + " --size 0.12");
    ASSERT_EQ(r.code, 0) << r.err;
  }
  EXPECT_EQ(slurp(dir / "t1.msh"), slurp(dir / "t2.msh"));
  EXPECT_GT(slurp(dir / "t1.msh").size(), 10000u);
}

}  // namespace

namespace {

TEST(Cli, CompareGivesTheTableInEveryFormat) {
  const std::string cube = fixtures::data("paper/cube_h0.1.stl");
  const CommandResult csv = run_hexdom("compare -q " + cube + " --sizes 0.2,0.15 --format csv");
  ASSERT_EQ(csv.code, 0) << csv.err;
  EXPECT_EQ(lines(csv.out), 5);  // header + (frontal, smooth) x 2 sizes
  EXPECT_EQ(csv.out.rfind("input,size,insertion,vertices,elements,s/iteration,hex #,hex vol", 0), 0u) << csv.out;
  EXPECT_NE(csv.out.find(",frontal,"), std::string::npos);
  EXPECT_NE(csv.out.find(",smooth,"), std::string::npos);
  const CommandResult md = run_hexdom("compare -q " + cube + " --size 0.2 --format markdown");
  ASSERT_EQ(md.code, 0) << md.err;
  EXPECT_EQ(md.out.rfind("| input | size |", 0), 0u);
  const CommandResult js = run_hexdom("compare -q " + cube + " --size 0.2 --format json");
  ASSERT_EQ(js.code, 0) << js.err;
  const auto doc = nlohmann::json::parse(js.out);
  ASSERT_EQ(doc.size(), 2u);
  EXPECT_EQ(doc[0]["options"]["insertion"], "frontal");
  EXPECT_EQ(doc[1]["options"]["insertion"], "smooth");
  EXPECT_EQ(doc[1]["schema"], "hexdom.mesh");
  EXPECT_EQ(doc[1]["stats"]["conformity"]["conforming"], true);
  EXPECT_EQ(run_hexdom("compare -q " + fixtures::data("bad/man.off")).code, 4);
}

TEST(Cli, MeshReportFollowsTheSchema) {
  const fs::path dir = fs::temp_directory_path() / ("hexdom_cli_report_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const CommandResult r = run_hexdom("mesh -q " + fixtures::data("paper/cube_h0.1.stl") + " -o " +
                                     (dir / "m.vtu").string() + " --size 0.2 --report " + (dir / "m.json").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = nlohmann::json::parse(slurp(dir / "m.json"));
  EXPECT_EQ(doc["schema"], "hexdom.mesh");
  EXPECT_EQ(doc["schema_version"], 2);
  EXPECT_EQ(doc["hexdom_version"], HEXDOM_VERSION);
  EXPECT_GT(doc["peak_memory_bytes"].get<double>(), 1e6);
  std::size_t histogram = 0, cells = 0;
  for (const auto& [type, bins] : doc["quality_histograms"].items()) {
    for (const auto& b : bins) histogram += b.get<std::size_t>();
    cells += doc["stats"]["cells_by_type"][type]["count"].get<std::size_t>();
  }
  EXPECT_EQ(histogram, cells);
  EXPECT_EQ(cells, doc["stats"]["cells"].get<std::size_t>());
  EXPECT_TRUE(doc["timings"].contains("point_insertion"));
  EXPECT_EQ(doc["boundary"]["resampling"], "resampled");  // a cube: every face is a planar patch
  EXPECT_EQ(doc["boundary"]["note"], "");
  EXPECT_GT(doc["recombination"]["conflicting_candidates"].get<std::size_t>(), 0u);
  EXPECT_TRUE(doc["timings"].contains("optimization"));
  EXPECT_LE(doc["optimization"]["moved"].get<std::size_t>(), doc["optimization"]["vertices"].get<std::size_t>());
  EXPECT_GE(doc["optimization"]["worst_after"].get<double>(), doc["optimization"]["worst_before"].get<double>());
  for (const auto& [stage, seconds] : doc["timings"].items()) EXPECT_EQ(stage.find(' '), std::string::npos) << stage;

  // The report records what a run was asked, enough to run it again: these options differ from a default run's.
  const CommandResult o = run_hexdom(
      "mesh -q " + fixtures::data("paper/cube_h0.1.stl") + " -o " + (dir / "o.vtu").string() +
      " --size 0.2 --seed 7 --level hex --optimize 0 --frame-init nearest --report " + (dir / "o.json").string());
  ASSERT_EQ(o.code, 0) << o.err;
  const auto opt = nlohmann::json::parse(slurp(dir / "o.json"))["options"];
  EXPECT_EQ(opt["seed"], 7);
  EXPECT_EQ(opt["level"], "hex");
  EXPECT_EQ(opt["optimize_sweeps"], 0);
  EXPECT_EQ(opt["frame_init"], "nearest");
  EXPECT_EQ(opt["surface"], "remesh");
  EXPECT_EQ(doc["options"]["seed"], 0);
  EXPECT_EQ(doc["options"]["level"], "hex-prism-pyramid");
}

// A part of which only some patches resample says so on stderr and in the report (the others remeshed), and still
// meshes.
TEST(Cli, PartlyResampledBoundaryIsReported) {
  const fs::path dir = fs::temp_directory_path() / ("hexdom_cli_partly_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const CommandResult r = run_hexdom("mesh -q " + fixtures::data("real/joint.off") + " -o " + (dir / "m.vtu").string() +
                                     " --report " + (dir / "m.json").string() + " --surface remesh");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("boundary partly remeshed: "), std::string::npos) << r.err;
  const auto doc = nlohmann::json::parse(slurp(dir / "m.json"));
  EXPECT_EQ(doc["boundary"]["resampling"], "partly remeshed");
  EXPECT_NE(doc["boundary"]["note"].get<std::string>().find("are remeshed at"), std::string::npos);
  // The input's volume and the mesh's change from it (joint: within the resampling's 0.5 % bound, and not zero).
  const double change = doc["boundary"]["volume_change"].get<double>();
  EXPECT_LT(std::fabs(change), 0.005);
  EXPECT_NE(change, 0.0);
  EXPECT_NEAR(doc["stats"]["volume"].get<double>(), doc["boundary"]["input_volume"].get<double>() * (1 + change),
              1e-12);
  EXPECT_EQ(doc["stats"]["conformity"]["conforming"], true);
  EXPECT_EQ(doc["stats"]["validity"]["valid"], true);
  const CommandResult s = run_hexdom("surface " + fixtures::data("real/joint.off") + " -o " + (dir / "s.vtu").string() +
                                     " --report " + (dir / "s.json").string() + " --remesh");
  ASSERT_EQ(s.code, 0) << s.err;
  const auto surface = nlohmann::json::parse(slurp(dir / "s.json"));
  EXPECT_EQ(surface["resampled"], true);
  EXPECT_GT(surface["kept_patches"].get<int>(), 0);
  EXPECT_LE(surface["kept_area"].get<double>(), 0.5);
  EXPECT_EQ(surface["remeshed"], true);
  EXPECT_LT(surface["distance"]["new_to_input_h"].get<double>(), 1e-6);
  EXPECT_LT(surface["distance"]["input_to_new_h"].get<double>(), 0.2);
  fs::remove_all(dir);
}

// `--size P%` on `surface` and `field` as on `mesh`: P % of the bounding-box diagonal (the unit cube's is √3).
TEST(Cli, SurfaceAndFieldTakeTheSizeAsAPercentage) {
  const fs::path dir = fs::temp_directory_path() / ("hexdom_cli_percent_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string cube = fixtures::data("paper/cube_h0.1.stl");
  const CommandResult s = run_hexdom("-q surface " + cube + " --size 10% -o " + (dir / "s.vtu").string() +
                                     " --report " + (dir / "s.json").string());
  ASSERT_EQ(s.code, 0) << s.err;
  EXPECT_NEAR(nlohmann::json::parse(slurp(dir / "s.json"))["options"]["size"].get<double>(), 0.1 * std::sqrt(3.0),
              1e-9);
  const CommandResult f = run_hexdom("-q field " + cube + " --size 10% -o " + (dir / "f.vtu").string() + " --report " +
                                     (dir / "f.json").string());
  ASSERT_EQ(f.code, 0) << f.err;
  EXPECT_NEAR(nlohmann::json::parse(slurp(dir / "f.json"))["options"]["size"].get<double>(), 0.1 * std::sqrt(3.0),
              1e-9);
  const CommandResult bad = run_hexdom("-q surface " + cube + " --size 10%% -o " + (dir / "b.vtu").string());
  EXPECT_EQ(bad.code, 2) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "b.vtu"));
  fs::remove_all(dir);
}

// --seed: another tie-break order, so another mesh, the same one every time; both valid and conforming.
TEST(Cli, SeedGivesItsOwnMeshEveryTime) {
  const fs::path dir = fs::temp_directory_path() / ("hexdom_cli_seed_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string in = fixtures::data("paper/cube_hemisphere_h0.05.stl") + " --size 0.12 -o ";
  for (const char* name : {"a.msh", "b.msh", "c.msh"})
    ASSERT_EQ(run_hexdom("-q mesh " + in + (dir / name).string() + (name[0] == 'c' ? "" : " --seed 7")).code, 0);
  EXPECT_EQ(slurp(dir / "a.msh"), slurp(dir / "b.msh"));
  EXPECT_NE(slurp(dir / "a.msh"), slurp(dir / "c.msh"));
  for (const char* name : {"a.msh", "c.msh"}) {
    const auto doc = nlohmann::json::parse(run_hexdom("stats --json " + (dir / name).string()).out);
    EXPECT_EQ(doc["validity"]["valid"], true);
    EXPECT_EQ(doc["conformity"]["conforming"], true);
  }
}

// On a terminal the long stages draw a bar and a percentage; elsewhere, one plain line per stage.
TEST(Cli, ProgressBarOnATerminalOnly) {
  const std::string cmd =
      "-v mesh " + fixtures::data("paper/cube_hemisphere_h0.05.stl") + " --size 0.08 -o " +
      (fs::temp_directory_path() / ("hexdom_progress_" + std::to_string(::getpid()) + ".vtu")).string();
  const CommandResult plain = run_hexdom(cmd);
  ASSERT_EQ(plain.code, 0) << plain.err;
  EXPECT_EQ(plain.err.find('%'), std::string::npos) << plain.err;
  EXPECT_NE(plain.err.find("hexdom: background mesh\nhexdom: frame field smoothing\n"), std::string::npos) << plain.err;
  // util-linux's script (Debian's essential bsdutils) runs the command on a pseudo-terminal.
  ASSERT_EQ(std::system("command -v script > /dev/null 2>&1"), 0) << "no `script` (bsdutils) to fake a terminal";
  const fs::path log = fs::temp_directory_path() / ("hexdom_progress_" + std::to_string(::getpid()) + ".log");
  const int status = std::system(
      ("script -qec '" + std::string(HEXDOM_EXE) + " " + cmd + "' /dev/null > " + log.string() + " 2>&1 < /dev/null")
          .c_str());
  EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 0);
  const std::string seen = slurp(log);
  EXPECT_NE(seen.find("] "), std::string::npos) << seen;
  EXPECT_NE(seen.find(" %"), std::string::npos) << seen;
  // Every bar ends full, every stage's line with its elapsed time.
  EXPECT_NE(seen.find("] 100 %  ("), std::string::npos) << seen;
  EXPECT_NE(seen.find(" points [####################] 100 %"), std::string::npos) << "TetGen's bar: " << seen;
  EXPECT_NE(seen.find(" s)"), std::string::npos) << seen;
  EXPECT_EQ(run_hexdom("-q " + cmd).err, "");
}

// field and surface reports: their schema, their figures consistent with what was computed.
TEST(Cli, FieldAndSurfaceReports) {
  const fs::path dir = fs::temp_directory_path() / ("hexdom_cli_report_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  CommandResult r = run_hexdom("field -q " + fixtures::data("paper/cube_h0.1.stl") + " -o " + (dir / "f.vtu").string() +
                               " --size 0.2 --report " + (dir / "f.json").string());
  ASSERT_EQ(r.code, 0) << r.err;
  auto doc = nlohmann::json::parse(slurp(dir / "f.json"));
  EXPECT_EQ(doc["schema"], "hexdom.field");
  std::size_t nodes = 0;
  for (const auto& b : doc["frame_field"]["smoothness_histogram"]) nodes += b.get<std::size_t>();
  EXPECT_EQ(nodes, doc["frame_field"]["nodes"].get<std::size_t>());
  EXPECT_EQ(doc["surface"]["patches"], 6);
  EXPECT_LE(doc["frame_field"]["energy_after"].get<double>(), doc["frame_field"]["energy_before"].get<double>());

  r = run_hexdom("surface -q " + fixtures::data("paper/cube_h0.1.stl") + " -o " + (dir / "s.vtu").string() +
                 " --size 0.1 --report " + (dir / "s.json").string());
  ASSERT_EQ(r.code, 0) << r.err;
  doc = nlohmann::json::parse(slurp(dir / "s.json"));
  EXPECT_EQ(doc["schema"], "hexdom.surface");
  EXPECT_EQ(doc["resampled"], true);
  EXPECT_GE(doc["quad_pairing"]["resampled"].get<double>(), 0.99);
  EXPECT_LT(doc["distance"]["new_to_input_h"].get<double>(), 1e-9);

  // Not resampled: exit 5, and the report says why.
  fs::remove(dir / "k.vtu");
  r = run_hexdom("surface -q " + fixtures::data("real/knot1.off") + " -o " + (dir / "k.vtu").string() + " --report " +
                 (dir / "k.json").string());
  EXPECT_EQ(r.code, 5);
  EXPECT_FALSE(fs::exists(dir / "k.vtu"));
  doc = nlohmann::json::parse(slurp(dir / "k.json"));
  EXPECT_EQ(doc["resampled"], false);
  EXPECT_NE(doc["why_not"].get<std::string>().find("volume"), std::string::npos);
}

}  // namespace

namespace {

// An ASCII .msh 2.2 with the eight corners of [lo, hi]^3 and a $NodeData view `name` of `value` at each.
std::string size_field_msh(const fs::path& path, double lo, double hi, const std::string& name, double value) {
  std::ofstream out(path);
  out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n8\n";
  for (int i = 0; i < 8; ++i)
    out << i + 1 << " " << (i & 1 ? hi : lo) << " " << (i & 2 ? hi : lo) << " " << (i & 4 ? hi : lo) << "\n";
  out << "$EndNodes\n$NodeData\n1\n\"" << name << "\"\n1\n0.0\n3\n0\n1\n8\n";
  for (int i = 0; i < 8; ++i) out << i + 1 << " " << value << "\n";
  out << "$EndNodeData\n";
  return path.string();
}

// --size-field: a file without a `size` view, with a size that is not positive, or not covering the part, is refused
// in one line with its code, and nothing is written; a good one is used; --size P% and the clipping options are read.
TEST(Cli, SizeFieldAndSizeOptions) {
  const fs::path dir = fs::temp_directory_path() / ("hexdom_cli_size_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string cube = fixtures::data("paper/cube_h0.1.stl"), out = (dir / "x.msh").string();
  struct Bad {
    std::string file;
    int code;
  };
  const Bad bad[] = {{size_field_msh(dir / "named.msh", -1, 2, "density", 0.1), 3},
                     {size_field_msh(dir / "zero.msh", -1, 2, "size", 0.0), 3},
                     {size_field_msh(dir / "small.msh", 0.2, 0.8, "size", 0.1), 4}};
  for (const Bad& b : bad) {
    const CommandResult r = run_hexdom("-q mesh " + cube + " -o " + out + " --size-field " + b.file);
    EXPECT_EQ(r.code, b.code) << b.file << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(b.code == 4 ? "cube_h0.1.stl" : b.file), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  EXPECT_EQ(run_hexdom("mesh " + cube + " -o " + out + " --size-min 0.5 --size-max 0.1").code, 2);
  EXPECT_EQ(run_hexdom("mesh " + cube + " -o " + out + " --size 2x").code, 2);
  EXPECT_FALSE(fs::exists(out));
  const std::string report = (dir / "r.json").string();
  CommandResult r = run_hexdom("-q mesh " + cube + " -o " + out + " --size 12% --report " + report);
  ASSERT_EQ(r.code, 0) << r.err;
  auto doc = nlohmann::json::parse(slurp(report));
  EXPECT_NEAR(doc["options"]["size"].get<double>(), 0.12 * std::sqrt(3.0), 1e-12);
  r = run_hexdom("-q mesh " + cube + " -o " + out + " --size 0.2 --report " + report + " --size-field " +
                 size_field_msh(dir / "good.msh", -1, 2, "size", 0.125));
  ASSERT_EQ(r.code, 0) << r.err;
  doc = nlohmann::json::parse(slurp(report));
  EXPECT_NEAR(doc["size_field"]["max"].get<double>(), 0.125, 1e-12);
  EXPECT_EQ(doc["options"]["size_field"], true);
  fs::remove_all(dir);
}

// A run that fails after its input was found good (TetGen fails on two cubes 1e-9 apart) answers its --report with a
// failure report (the error's line, exit 5, the input's SHA-256) and writes no mesh; bad input (a self-intersecting
// surface, exit 4) writes nothing at all.
TEST(Cli, AFailedRunWritesAFailureReportOnly) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("hexdom_failure_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string fails = fixtures::data("bad/fuzz/tetgen_crash_gap_1e-9.stl");
  CommandResult r =
      run_hexdom("-q mesh " + fails + " -o " + (dir / "m.vtu").string() + " --report " + (dir / "m.json").string());
  EXPECT_EQ(r.code, 5) << r.err;
  EXPECT_FALSE(fs::exists(dir / "m.vtu"));
  ASSERT_TRUE(fs::exists(dir / "m.json"));
  const auto doc = nlohmann::json::parse(slurp(dir / "m.json"));
  EXPECT_EQ(doc["schema"], "hexdom.failure");
  EXPECT_EQ(doc["command"], "mesh");
  EXPECT_EQ(doc["status"], "failed");
  EXPECT_EQ(doc["exit_code"], 5);
  EXPECT_NE(doc["error"].get<std::string>().find("TetGen"), std::string::npos);
  EXPECT_NE(r.err.find(doc["error"].get<std::string>()), std::string::npos) << r.err;  // the line printed
  EXPECT_EQ(doc["input_sha256"].get<std::string>().size(), 64u);
  EXPECT_EQ(doc["outputs"], nlohmann::json::array({(dir / "m.json").string()}));

  r = run_hexdom("-q mesh " + fixtures::data("bad/man.off") + " -o " + (dir / "b.vtu").string() + " --report " +
                 (dir / "b.json").string());
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_FALSE(fs::exists(dir / "b.vtu"));
  EXPECT_FALSE(fs::exists(dir / "b.json"));
  fs::remove_all(dir);
}

}  // namespace
