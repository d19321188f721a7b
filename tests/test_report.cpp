// Reports: every result turned into JSON and text in one place (src/report), on results computed in memory.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <string>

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
