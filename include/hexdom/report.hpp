// Machine-readable reports (JSON, schema in docs/report-schema.md) and the short human summaries the CLI prints.
#pragma once
#include <string>

#include <vector>

#include "hexdom/pipeline.hpp"
#include "hexdom/stats.hpp"
#include "hexdom/validate.hpp"

namespace hexdom {

constexpr int report_schema_version = 1;

std::string to_json(const SurfaceReport& report, const std::string& input);
std::string to_json(const MeshStats& stats, const std::string& input);

// `hexdom mesh --report`: input, options, counts, ratios, quality histograms, conformity, timings, peak memory.
std::string to_json(const MeshResult& result, const std::string& input, const MeshOptions& options);

// `hexdom field --report`: options, the features found, the frame field's figures, timings, peak memory.
std::string to_json(const FieldResult& result, const std::string& input, const FieldOptions& options);

// `hexdom surface --report`: options, whether and why not resampled, counts, distances, quad pairing, timings.
std::string to_json(const SurfaceRun& run, const std::string& input);

// `hexdom compare`: the paper's Table 1, one row per run.
struct ComparisonRow {
  std::string input;
  MeshOptions options;
  MeshResult result;
};
enum class TableFormat { text, markdown, csv, json };
std::string comparison_table(const std::vector<ComparisonRow>& rows, TableFormat format);

// Peak resident memory of this process so far, in bytes.
std::size_t peak_memory();

std::string summary(const SurfaceReport& report);
std::string summary(const MeshStats& stats);

}  // namespace hexdom
