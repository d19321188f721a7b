// Every result turned into text: the machine-readable reports (JSON, schema in docs/report-schema.md) and the short
// human summaries the CLI prints. The one place that formats a result.
#pragma once
#include <string>
#include <vector>

#include "hexdom/pipeline.hpp"
#include "hexdom/stats.hpp"
#include "hexdom/validate.hpp"

namespace hexdom {

constexpr int report_schema_version = 2;

// The libraries hexdom was built with and their versions, one line ("CGAL 5.5.1, TetGen 1.5, ..."): `--version`
// prints it, every report has it as `built_with`.
std::string built_with();

// `hexdom check --json`; with `estimate`, what meshing it at that size takes (`--size`).
std::string to_json(const SurfaceReport& report, const std::string& input, const MeshEstimate* estimate = nullptr);
std::string to_json(const MeshStats& stats, const std::string& input);

// `hexdom mesh --report`: input, options, counts, ratios, quality histograms, conformity, timings, peak memory.
std::string to_json(const MeshResult& result, const std::string& input, const MeshOptions& options);

// `hexdom recombine --report`: options, counts, ratios, conformity, the recombination's figures, timings.
std::string to_json(const RecombineResult& result, const std::string& input, const RecombineRunOptions& options);

// `hexdom field --report`: options, the features found, the frame field's figures, timings, peak memory.
std::string to_json(const FieldResult& result, const std::string& input, const FieldOptions& options);

// `hexdom surface --report`: options, whether and why not resampled, counts, distances, quad pairing, timings.
std::string to_json(const SurfaceResult& run, const std::string& input);

// The report of a `command` (mesh, recombine) that failed after its input was found good: schema hexdom.failure,
// status "failed", the error's line and its exit code.
std::string failure_json(const std::string& command, const std::string& input, const std::string& error, int exit_code);

// How a report's run was asked for: its arguments as given (hexdom::cli::command_arguments, or the Python module's),
// the input file's SHA-256 (empty for data given in memory), the files it wrote.
struct RunRecord {
  std::vector<std::string> arguments;
  std::string input_sha256;
  std::vector<std::string> outputs;
};
// `report`, one of the texts above, with `run` after its "input": "input_sha256" (null when empty), "arguments",
// "outputs".
std::string with_run_record(const std::string& report, const RunRecord& run);

// `hexdom compare`: the paper's Table 1, one row per run.
struct ComparisonRow {
  std::string input;
  MeshOptions options;
  MeshResult result;
};
enum class TableFormat { text, markdown, csv, json };
std::string comparison_table(const std::vector<ComparisonRow>& rows, TableFormat format);
// One line per (frontal, smooth) pair of rows: which wins by volume.
std::string comparison_verdicts(const std::vector<ComparisonRow>& rows);

// `hexdom batch` and `hexdom summary`: a row per part, from its mesh report or from why it failed.
struct BatchRow {
  std::string part;    // the input's file name without its extension
  std::string status;  // "meshed", "up to date" or "failed"
  std::string error;   // a failed part's one line
  int exit_code = 0;
  std::size_t cells = 0;
  double hex_ratio_number = 0, hex_ratio_volume = 0;
  double worst_quality = 0;  // the smallest scaled Jacobian of any cell
  double seconds = 0;        // the run's total (a failed part: its wall time)
  std::size_t peak_memory = 0;
};
// The row of a mesh report's text; throws Error(unreadable_input) naming `path` when it is not one.
BatchRow batch_row(const std::string& path, const std::string& report, const std::string& status = "meshed");
// The summary in `format`: text and markdown tables, CSV with a header line, JSON a list of objects.
std::string batch_summary(const std::vector<BatchRow>& rows, TableFormat format);

// Peak resident memory of this process so far, in bytes.
std::size_t peak_memory();

// Summaries, several lines each. `verbose` adds each stage's figures (boundary, frame field, TetGen, memory).
std::string summary(const SurfaceReport& report, const MeshEstimate* estimate = nullptr);
std::string summary(const MeshStats& stats);
std::string summary(const MeshResult& result, const std::string& output, bool verbose = false);
std::string summary(const RecombineResult& result, const std::string& output, bool verbose = false);
std::string summary(const FieldResult& result, const std::string& output, const std::string& surface_output);
std::string summary(const SurfaceResult& run, const std::string& output);

// What the user should know beyond the summary (repairs made, input kept and why), one line each, for stderr.
std::vector<std::string> notes(const MeshResult& result);
std::vector<std::string> notes(const SurfaceResult& run);

}  // namespace hexdom
