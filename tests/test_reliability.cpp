// Bad input, as an attacker or a careless user gives it: every file of data/bad/fuzz/ (README.md there says what
// each must get) and every out-of-range option gets one line naming the file or the option, its documented exit
// code, and nothing written; the valid ones among them are read.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_runner.hpp"
#include "fixtures.hpp"
#include "hexdom/io.hpp"
#include "hexdom/pipeline.hpp"
#include "hexdom/stats.hpp"
#include "invariants.hpp"

namespace {

namespace fs = std::filesystem;

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

struct FuzzCase {
  const char* file;
  const char* command;  // check, stats, mesh or recombine
  int code;
};

// The environment of a case's run. Under AddressSanitizer the reader child's address-space limit (RLIMIT_AS) does
// not bound ASan's allocator, which would fill the 8 GB a bad header asks for (40 s) before failing: ASan's own
// bound takes its place, and the child's report of hitting it goes to a log, as the crash of a contained reader
// is an answer here (the parent's own reports still end it with exit 99).
std::string case_env() {
#if defined(__SANITIZE_ADDRESS__)
  const fs::path log = fs::temp_directory_path() / ("hexdom_fuzz_asan_" + std::to_string(::getpid()));
  return "ASAN_OPTIONS=\"$ASAN_OPTIONS:max_allocation_size_mb=1024:log_path=" + log.string() + "\"";
#else
  return "";
#endif
}

// Runs `command` on the case; a failure must say one line that starts with the file's name, and write nothing.
void expect_answer(const FuzzCase& c) {
  const std::string path = fixtures::data(std::string("bad/fuzz/") + c.file);
  const fs::path out = fs::temp_directory_path() / ("hexdom_fuzz_" + std::to_string(::getpid()) + ".vtu");
  fs::remove(out);
  const std::string command = c.command;
  const bool writes = command == "mesh" || command == "recombine";
  const CommandResult r = run_hexdom(command + " -q " + path + (writes ? " -o " + out.string() : ""), case_env());
  EXPECT_EQ(r.code, c.code) << c.file << ": " << r.err;
  if (r.code == 0) return;
  EXPECT_EQ(lines(r.err), 1) << c.file << ": " << r.err;
  EXPECT_EQ(r.err.rfind("hexdom: " + path + ": ", 0), 0u) << c.file << ": " << r.err;
  if (!writes) return;  // check and stats have no output to leave behind
  EXPECT_FALSE(fs::exists(out)) << c.file;
  // No temporary left beside the output either.
  for (const auto& e : fs::directory_iterator(out.parent_path()))
    EXPECT_EQ(e.path().filename().string().rfind(".~hexdom_fuzz_" + std::to_string(::getpid()), 0), std::string::npos)
        << e.path();
}

TEST(Reliability, MalformedReadersInputIsRefusedInOneLine) {
  const FuzzCase cases[] = {
      {"crash_check_ply_ascii_vt.ply", "check", 3},
      {"crash_check_ply_bin_space.ply", "check", 3},
      {"crash_check_ply_bitflip.ply", "check", 3},
      {"crash_check_ply_property_before_element.ply", "check", 3},
      {"crash_stats_vtu_ascii_npoints_0.vtu", "stats", 3},
      {"crash_stats_vtu_ncells_-1.vtu", "stats", 3},
      {"crash_stats_vtu_npoints_-1.vtu", "stats", 3},
      {"crash_stats_vtu_npoints_0_zlib.vtu", "stats", 3},
      {"wrong_accept_stats_vtu_connectivity_8.vtu", "stats", 3},
      {"wrong_accept_stats_vtu_npoints_9.vtu", "stats", 3},
      {"wrong_accept_stats_vtu_celltype_99.vtu", "stats", 3},
      {"wrong_accept_stats_vtu_celltype12_4nodes.vtu", "stats", 3},
      {"unclear_stats_vtu_bitflip_xml_exit4.vtu", "stats", 3},
      {"hang_msh41bin_bitflip.msh", "check", 3},
      {"hang_stats_vtu_ncells_2147483647.vtu", "stats", 3},
      {"slow_check_off_nfaces_300M.off", "check", 3},
      {"internal_error_off_nv_2147483647.off", "check", 3},
      {"internal_error_off_face_-3.off", "check", 3},
      {"internal_error_msh41bin_nodes_huge.msh", "check", 3},
      {"wrong_accept_stats_msh41_nan_coord.msh", "stats", 3},
      {"wrong_accept_stats_msh22_1Mdigit_coord.msh", "stats", 3},
      {"wrong_accept_check_binstl_nan_merged.stl", "check", 3},
      {"ok_rejected_binstl_nan_first_vertex.stl", "check", 3},
      {"recombine_nan_coord_exit4.msh", "recombine", 3},
      {"crash_vtk_reader_compressed_block.vtu", "stats", 3},
      {"crash_vtk_reader_compressed_block.vtu", "recombine", 3},
      {"oom_vtk_reader_block_size.vtu", "stats", 3},
  };
  for (const FuzzCase& c : cases) expect_answer(c);
}

TEST(Reliability, WrongGeometryIsRefusedNotMeshed) {
  const FuzzCase cases[] = {
      {"wrong_accept_check_coord_1e308.off", "check", 4},
      {"wrong_accept_check_coord_1e308.off", "mesh", 4},
      {"wrong_accept_recombine_overlapping_tets.msh", "recombine", 4},
  };
  for (const FuzzCase& c : cases) expect_answer(c);
}

TEST(Reliability, ValidFilesWithTabsAreRead) {
  for (const char* file : {"false_reject_obj_tabs.obj", "false_reject_stl_tabs.stl", "cube_4x4.stl"}) {
    const CommandResult r = run_hexdom("check " + fixtures::data(std::string("bad/fuzz/") + file));
    EXPECT_EQ(r.code, 0) << file << ": " << r.err;
    EXPECT_NE(r.out.find("1 component"), std::string::npos) << r.out;
  }
}

// Two cubes 1e-9 apart: a valid surface on which TetGen once crashed. Meshed, or refused naming the file.
TEST(Reliability, NearlyTouchingCubesAreMeshedOrRefusedByName) {
  const std::string path = fixtures::data("bad/fuzz/tetgen_crash_gap_1e-9.stl");
  const fs::path out = fs::temp_directory_path() / ("hexdom_gap_" + std::to_string(::getpid()) + ".vtu");
  const CommandResult r = run_hexdom("mesh -q " + path + " -o " + out.string());
  if (r.code == 0) {
    // Meshed: a mesh a solver takes, filling both cubes (not one of them, not the gap twice).
    hexdom::SurfaceReport input;
    hexdom::read_valid_surface(path, &input);
    const hexdom::MeshStats s = hexdom::compute_stats(hexdom::read_mesh(out.string()));
    EXPECT_TRUE(s.valid());
    EXPECT_TRUE(s.conforming());
    EXPECT_NEAR(s.volume, input.volume, 5e-3 * input.volume);
    fs::remove(out);
    return;
  }
  EXPECT_TRUE(r.code == 4 || r.code == 5) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("hexdom: " + path + ": ", 0), 0u) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

// Out-of-range numbers are usage errors in one line, before any work: NaN and infinities (which range checks let
// through), subnormal numbers, sizes that would make more vertices than any machine holds.
TEST(Reliability, NonFiniteAndAbsurdOptionsAreUsageErrors) {
  const std::string cube = fixtures::data("bad/fuzz/cube_4x4.stl");
  const fs::path out = fs::temp_directory_path() / ("hexdom_opt_" + std::to_string(::getpid()) + ".vtu");
  for (const char* option : {"--min-quality nan", "--size nan", "--size inf", "--size 0", "--size -1", "--size 1e-300",
                             "--size 0.002", "--gradation inf", "--size-min 1e-310", "--max-warp nan",
                             "--curvature-angle nan", "--cells-across inf", "--exclusion nan"}) {
    const CommandResult r = run_hexdom("mesh -q " + cube + " -o " + out.string() + " " + option);
    EXPECT_EQ(r.code, 2) << option << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << option << ": " << r.err;
    // One short line whatever the folder the part is in: its path is not counted.
    EXPECT_LT(r.err.size(), 200u + cube.size()) << option << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << option;
  }
  // The limit on the estimated cells: a size that asks for more is refused with the estimate and how to lift it.
  const CommandResult capped = run_hexdom("mesh -q " + cube + " -o " + out.string() + " --size 0.05 --max-cells 1000");
  EXPECT_EQ(capped.code, 2) << capped.err;
  EXPECT_NE(capped.err.find("about 8e+03 cells"), std::string::npos) << capped.err;
  EXPECT_NE(capped.err.find("--max-cells"), std::string::npos) << capped.err;
  EXPECT_EQ(run_hexdom("mesh -q " + cube + " -o " + out.string() + " --size 0.1 --max-cells 2000").code, 0);
  fs::remove(out);
  // A size beyond the part is its extent, said in a note; the mesh is made.
  const CommandResult big = run_hexdom("mesh " + cube + " -o " + out.string() + " --size 1e300");
  EXPECT_EQ(big.code, 0) << big.err;
  EXPECT_NE(big.err.find("clipped to the bounding-box diagonal"), std::string::npos) << big.err;
  fs::remove(out);
}

}  // namespace

namespace {

// No output of a command is left when one of them cannot be written, nor any temporary: a missing folder is found
// before the work, a file-size limit (SIGXFSZ) and a full disk (ENOSPC) when writing.
TEST(Reliability, FailedWritesLeaveNothing) {
  const std::string cube = fixtures::data("paper/cube_h0.1.stl");
  const fs::path dir = fs::temp_directory_path() / ("hexdom_writes_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path mesh = dir / "m.vtu";
  CommandResult r = run_hexdom("mesh -q " + cube + " --size 0.1 -o " + mesh.string() + " --report /nonexistent/r.json");
  EXPECT_EQ(r.code, 6) << r.err;
  EXPECT_EQ(r.err, "hexdom: /nonexistent/r.json: cannot write (folder does not exist)\n");
  r = run_hexdom("mesh -q " + cube + " --size 0.05 -o " + mesh.string() + " --report " + (dir / "r.json").string(),
                 "ulimit -f 16;");
  EXPECT_EQ(r.code, 6) << r.err;
  EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(dir)) << "left behind in " << dir;
  fs::remove_all(dir);
}

TEST(Reliability, FullDiskKeepsTheOldFile) {
  if (::geteuid() != 0) GTEST_SKIP() << "mounting a small tmpfs needs root";
  const fs::path dir = fs::temp_directory_path() / ("hexdom_full_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  if (std::system(("mount -t tmpfs -o size=64k tmpfs " + dir.string() + " 2>/dev/null").c_str()) != 0) {
    fs::remove(dir);
    GTEST_SKIP() << "cannot mount a tmpfs here";
  }
  const fs::path out = dir / "x.vtu";
  { std::ofstream(out) << "old\n"; }
  const CommandResult r =
      run_hexdom("mesh -q " + fixtures::data("paper/cube_h0.1.stl") + " --size 0.05 -o " + out.string());
  EXPECT_EQ(r.code, 6) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(out), "old\n");
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1u);
  EXPECT_EQ(std::system(("umount " + dir.string()).c_str()), 0);
  fs::remove_all(dir);
}

}  // namespace

namespace {

// Far from the origin, the volumes are taken about the part's centre: a unit cube moved by 1e9 is resampled and
// meshed as it is at the origin (before, the volume check lost it to cancellation and kept the input boundary).
TEST(Reliability, APartFarFromTheOriginMeshesAsAtTheOrigin) {
  hexdom::Surface cube = hexdom::read_surface(fixtures::data("paper/cube_h0.1.stl"));
  for (hexdom::Point& p : cube.points)
    for (double& x : p) x += 1e9;
  hexdom::MeshOptions o;
  o.size = 0.1;
  const hexdom::MeshResult r = hexdom::mesh(cube, o);
  EXPECT_EQ(r.boundary, hexdom::BoundaryOutcome::resampled) << r.resample_note;
  EXPECT_NEAR(r.stats.volume, 1.0, 1e-6);
  lattice::expect_solver_ready(r.mesh);
  EXPECT_GT(r.stats.hex_ratio_volume, 0.95);
}

}  // namespace
