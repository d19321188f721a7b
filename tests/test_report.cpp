// Reports: every result turned into JSON and text in one place (src/report), on results computed in memory.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "cli_runner.hpp"
#include "fixtures.hpp"
#include "hexdom/pipeline.hpp"
#include "hexdom/report.hpp"
#include "lattice.hpp"

using namespace hexdom;

namespace {

// A jittered 4 x 4 x 4 lattice recombined: the report's figures are the result's, its stages in pipeline order.
TEST(Report, RecombineReportAndSummary) {
  const TetMesh tets = lattice::jittered(4, 0.05, 1);
  RecombineRunOptions options;
  const RecombineResult r = recombine_tets(tets, options);
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(to_json(r, "lattice", options));
  EXPECT_EQ(j["schema"], "hexdom.recombine");
  EXPECT_EQ(j["schema_version"], report_schema_version);
  EXPECT_EQ(j["stats"]["cells"].get<std::size_t>(), r.stats.cells);
  EXPECT_DOUBLE_EQ(j["stats"]["hex_ratio"]["volume"].get<double>(), r.stats.hex_ratio_volume);
  EXPECT_EQ(j["recombination"]["hex_candidates"].get<std::size_t>(), r.recombination.hex_candidates);
  EXPECT_EQ(j["options"]["min_quality"].get<double>(), defaults::min_quality);
  std::vector<std::string> stages;
  for (const auto& [name, seconds] : j["timings"].items()) stages.push_back(name);
  EXPECT_EQ(stages, (std::vector<std::string>{"recombine", "optimization", "statistics"}));
  EXPECT_NEAR(j["total_seconds"].get<double>(), total_seconds(r.timings), 1e-12);

  const std::string text = summary(r, "x.vtu"), verbose = summary(r, "x.vtu", true);
  EXPECT_NE(text.find("wrote x.vtu"), std::string::npos);
  EXPECT_NE(text.find("hex ratio:"), std::string::npos);
  EXPECT_NE(text.find("recombination:"), std::string::npos);
  EXPECT_EQ(text.find("peak memory"), std::string::npos);
  EXPECT_NE(verbose.find("peak memory"), std::string::npos);
}

// Every timed stage has its own name, and the names are looked up by the enum, not by text.
TEST(Report, StageNamesAreDistinct) {
  std::set<std::string> names;
  const Stage all[] = {Stage::read,
                       Stage::validate,
                       Stage::features_and_cross_field,
                       Stage::size_field,
                       Stage::features,
                       Stage::cross_field,
                       Stage::boundary_resampling,
                       Stage::background_mesh,
                       Stage::smoothing,
                       Stage::point_insertion,
                       Stage::tetrahedralize,
                       Stage::recombine,
                       Stage::optimization,
                       Stage::statistics,
                       Stage::measures};
  for (Stage s : all) EXPECT_TRUE(names.insert(stage_name(s)).second) << stage_name(s);
  const Timings t{{Stage::smoothing, 1.5}, {Stage::recombine, 2.0}, {Stage::smoothing, 0.5}};
  EXPECT_DOUBLE_EQ(seconds_of(t, Stage::smoothing), 2.0);
  EXPECT_DOUBLE_EQ(seconds_of(t, Stage::read), 0.0);
  EXPECT_DOUBLE_EQ(total_seconds(t), 4.0);
}

// The boundary outcome's names are the report's words.
TEST(Report, BoundaryOutcomeNames) {
  EXPECT_STREQ(boundary_outcome_name(BoundaryOutcome::resampled), "resampled");
  EXPECT_STREQ(boundary_outcome_name(BoundaryOutcome::partly_remeshed), "partly remeshed");
  EXPECT_STREQ(boundary_outcome_name(BoundaryOutcome::remeshed), "remeshed");
  EXPECT_STREQ(boundary_outcome_name(BoundaryOutcome::partly_resampled), "partly resampled");
  EXPECT_STREQ(boundary_outcome_name(BoundaryOutcome::kept), "kept");
}

}  // namespace

namespace {

// Every report each command writes validates against its JSON Schema (docs/schemas/), read by an independent
// validator (Debian's python3-jsonschema); and a report with a field of the wrong type does not.
TEST(Report, EveryReportMatchesItsSchema) {
  namespace fs = std::filesystem;
  const fs::path d = fs::temp_directory_path() / ("hexdom_schema_" + std::to_string(::getpid()));
  fs::create_directories(d);
  const std::string cube = fixtures::data("paper/cube_h0.1.stl"), step = fixtures::data("real/t20_data.step");
  const std::string tets = fixtures::data("gmsh/cube_hemisphere_tets.msh"), bad = fixtures::data("bad/man.off");
  const std::string fails = fixtures::data("bad/fuzz/tetgen_crash_gap_1e-9.stl");  // valid, TetGen fails on it
  const auto to = [&](const std::string& name) { return (d / name).string(); };
  const std::vector<std::pair<std::string, std::string>> runs{
      {"check --json " + cube, "check.json"},
      {"check --json " + step, "check_step.json"},
      {"check --json " + bad, "check_bad.json"},
      {"mesh " + cube + " -o " + to("m.msh") + " --report " + to("mesh.json"), ""},
      {"mesh " + step + " -o " + to("s.msh") + " --report " + to("mesh_step.json"), ""},
      {"stats --json " + to("m.msh"), "stats.json"},
      {"recombine " + tets + " -o " + to("r.msh") + " --report " + to("recombine.json"), ""},
      {"field " + cube + " -o " + to("f.vtu") + " --report " + to("field.json"), ""},
      {"surface " + cube + " -o " + to("s.vtu") + " --report " + to("surface.json"), ""},
      {"compare " + cube + " --format json", "compare.json"},
      {"mesh " + fails + " -o " + to("fails.vtu") + " --report " + to("failure.json"), ""}};
  std::string files;
  for (const auto& [args, stdout_file] : runs) {
    const CommandResult r = run_hexdom("-q " + args);
    // The self-intersecting surface is refused (4), with its report; the one TetGen fails on fails (5), with its
    // failure report; every other run succeeds.
    const int expected = stdout_file == "check_bad.json" ? 4 : args.find(fails) != std::string::npos ? 5 : 0;
    EXPECT_EQ(r.code, expected) << args << ": " << r.err;
    if (!stdout_file.empty()) std::ofstream(d / stdout_file) << r.out;
  }
  for (const auto& entry : fs::directory_iterator(d))
    if (entry.path().extension() == ".json") files += " " + entry.path().string();
  const std::string validate =
      std::string(HEXDOM_SOURCE_DIR) + "/tests/validate_report.py " + HEXDOM_SOURCE_DIR + "/docs/schemas";
  const CommandResult v = run_python(validate + files);
  EXPECT_EQ(v.code, 0) << v.out;
  EXPECT_EQ(std::count(v.out.begin(), v.out.end(), '\n'), 12) << v.out;  // compare's two runs, each validated

  nlohmann::json broken = nlohmann::json::parse(slurp(d / "mesh.json"));
  broken["stats"]["cells"] = "many";
  std::ofstream(d / "broken.json") << broken.dump();
  const CommandResult b = run_python(validate + " " + to("broken.json"));
  EXPECT_EQ(b.code, 1) << b.out;
  EXPECT_NE(b.out.find("stats/cells"), std::string::npos) << b.out;
}

}  // namespace
