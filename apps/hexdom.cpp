// The hexdom command line: parses, calls the library, prints. No algorithm lives here.
#include <tbb/global_control.h>

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "batch.hpp"
#include "cli/checks.hpp"
#include "cli/command_line.hpp"
#include "hexdom/atomic_file.hpp"
#include "hexdom/defaults.hpp"
#include "hexdom/error.hpp"
#include "hexdom/heap.hpp"
#include "hexdom/io.hpp"
#include "hexdom/picture.hpp"
#include "hexdom/pipeline_files.hpp"
#include "hexdom/report.hpp"

namespace {

using hexdom::Error;
using hexdom::ExitCode;
using hexdom::RunRecord;
using hexdom::cli::CompareArgs;
using hexdom::cli::FieldArgs;
using hexdom::cli::Global;
using hexdom::cli::MeshArgs;
using hexdom::cli::SurfaceArgs;

int run_check(const Global& g, const std::string& input, const hexdom::cli::Commands& c) {
  hexdom::Surface surface = hexdom::read_surface(input);
  hexdom::CheckOptions options;
  options.feature_angle = c.feature_angle;
  const hexdom::SurfaceReport report = hexdom::check_surface(surface, options);
  hexdom::MeshEstimate estimate;
  if (c.estimate && report.valid()) estimate = hexdom::estimate_mesh(report, c.mesh_args.options);
  const hexdom::MeshEstimate* e = c.estimate && report.valid() ? &estimate : nullptr;
  if (c.json)
    std::cout << hexdom::to_json(report, input, e) << "\n";
  else if (!g.quiet)
    std::cout << hexdom::summary(report, e);
  if (!report.valid()) throw Error(ExitCode::invalid_geometry, input + ": " + report.refusal);
  for (const std::string& repair : report.repairs) std::cerr << "hexdom: " << input << ": repaired: " << repair << "\n";
  return 0;
}

int run_stats(const Global& g, const std::string& input, bool json) {
  hexdom::MeshReadInfo info;
  const hexdom::MixedMesh mesh = hexdom::read_mesh(input, &info);
  if (mesh.cells.empty()) throw Error(ExitCode::invalid_geometry, input + ": holds no 3D cells");
  const hexdom::MeshStats stats = hexdom::compute_stats(mesh);
  if (!std::isfinite(stats.volume) || !std::isfinite(stats.boundary_volume))
    throw Error(ExitCode::invalid_geometry,
                input + ": coordinates too large to measure (the volume overflows a double)");
  if (json)
    std::cout << hexdom::to_json(stats, input) << "\n";
  else if (!g.quiet)
    std::cout << hexdom::summary(stats);
  if (info.trihedra > 0 && !g.quiet)
    std::cerr << "hexdom: " << input << ": ignored " << info.trihedra
              << " zero-volume trihedra (Gmsh's patches over hanging quads)\n";
  return 0;
}

// Progress on stderr, nothing with -q: one line per stage; on a terminal the line of a long stage carries a bar and a
// percentage, redrawn at most ten times a second, and every line its stage's elapsed time when it closes (the next
// stage begins or the printer goes away), a bar then drawn full.
class ProgressPrinter {
 public:
  explicit ProgressPrinter(const Global& g) : quiet_(g.quiet), tty_(isatty(STDERR_FILENO) != 0) {}
  ~ProgressPrinter() { close_line(); }
  void finish() { close_line(); }  // before the results go to stdout
  ProgressPrinter(const ProgressPrinter&) = delete;
  ProgressPrinter& operator=(const ProgressPrinter&) = delete;

  hexdom::Progress callback() {
    if (quiet_) return {};
    return [this](const std::string& message, double fraction) { show(message, fraction); };
  }

 private:
  void show(const std::string& message, double fraction) {
    if (fraction < 0) {
      close_line();
      if (tty_)
        std::cerr << "hexdom: " << message << std::flush, open_ = true, barred_ = false, message_ = message,
                                                          started_ = std::chrono::steady_clock::now();
      else
        std::cerr << "hexdom: " << message << "\n";
      return;
    }
    if (!tty_ || message != message_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    draw(fraction);
  }
  void draw(double fraction) {
    const int filled = static_cast<int>(20 * std::clamp(fraction, 0.0, 1.0));
    std::cerr << "\r\033[Khexdom: " << message_ << " [" << std::string(filled, '#') << std::string(20 - filled, ' ')
              << "] " << static_cast<int>(100 * std::clamp(fraction, 0.0, 1.0)) << " %" << std::flush;
    barred_ = true;
  }
  void close_line() {
    if (!open_) return;
    if (barred_) draw(1.0);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    char elapsed[32];
    std::snprintf(elapsed, sizeof elapsed, "  (%.1f s)", seconds);
    std::cerr << elapsed << "\n";
    open_ = false;
  }

  bool quiet_, tty_;
  bool open_ = false, barred_ = false;
  std::string message_;
  std::chrono::steady_clock::time_point last_{}, started_{};
};

void print_notes(const std::string& input, const std::vector<std::string>& notes) {
  for (const std::string& n : notes) std::cerr << "hexdom: " << input << ": " << n << "\n";
}

std::string file_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

using hexdom::cli::write_report;
using hexdom::cli::write_text;

int run_recombine(const Global& g, const std::string& input, const MeshArgs& a, const RunRecord& run) {
  require_extension(a.output, hexdom::mesh_output_extensions());
  hexdom::RecombineResult r;
  hexdom::cli::with_failure_report("recombine", input, input, a.report, run, [&] {
    Outputs outputs{&a.output, &a.report};
    ProgressPrinter printer(g);
    hexdom::RecombineRunOptions options{a.options.recombine, a.options.optimize};
    r = hexdom::recombine_file(input, a.output, options, a.write(), printer.callback());
    printer.finish();
    if (!a.report.empty())
      write_report(a.report, hexdom::to_json(r, input, options), run, input, {&a.output, &a.report});
    outputs.commit();
  });
  if (!g.quiet) std::cout << hexdom::summary(r, a.output, g.verbose);
  return 0;
}

int run_field(const Global& g, const std::string& input, const FieldArgs& a, const RunRecord& run) {
  ProgressPrinter printer(g);
  const hexdom::Progress progress = printer.callback();
  if (std::filesystem::path(a.output).extension() != ".vtu")
    throw Error(ExitCode::usage, a.output + ": the field is written as .vtu");
  a.picture.options();
  Outputs outputs{&a.output, &a.report, &a.picture.png};
  const hexdom::FieldResult r = hexdom::field_file(input, a.options, progress);
  printer.finish();
  const std::string surface_file = hexdom::write_field(r, a.output);
  if (!a.report.empty())
    write_report(a.report, hexdom::to_json(r, input, a.options), run, input,
                 {&a.output, &surface_file, &a.report, &a.picture.png});
  if (!a.picture.png.empty()) {
    const hexdom::MixedMesh background = hexdom::to_mixed_mesh(r.field.mesh);
    std::ostringstream caption;
    caption << r.field.stats.nodes << " nodes   smoothness min " << r.field.stats.smoothness_min << ", mean "
            << r.field.stats.smoothness_mean;
    hexdom::write_picture(
        {{&background, file_name(input) + ": frame-field smoothness", caption.str(), "smoothness", r.field.smoothness}},
        a.picture.options(), a.picture.png);
  }
  outputs.commit();
  if (!g.quiet) std::cout << hexdom::summary(r, a.output, surface_file);
  return 0;
}

int run_surface(const Global& g, const std::string& input, const SurfaceArgs& a, const RunRecord& record) {
  require_extension(a.output, {".vtu", ".msh", ".stl", ".obj", ".off", ".ply"});
  Outputs outputs{&a.output, &a.report};
  const hexdom::SurfaceResult run = hexdom::surface_file(input, a.output, a.options);
  // The report is written either way: a batch job wants to know why a boundary was not resampled.
  const std::string written = run.result.resampled || run.result.remeshed ? a.output : "";
  if (!a.report.empty()) write_report(a.report, hexdom::to_json(run, input), record, input, {&written, &a.report});
  outputs.commit();
  if (!run.result.resampled && !run.result.remeshed)
    throw Error(ExitCode::meshing_failed, input + ": cannot resample the boundary: " + run.result.why_not);
  print_notes(input, hexdom::notes(run));
  if (!g.quiet) std::cout << hexdom::summary(run, a.output);
  return 0;
}

int run_mesh(const Global& g, const std::string& input, MeshArgs& a, const RunRecord& run) {
  ProgressPrinter printer(g);
  const hexdom::MeshResult r = hexdom::cli::run_mesh_command(nullptr, input, a, run, printer.callback());
  printer.finish();
  print_notes(input, hexdom::notes(r));
  if (!g.quiet) std::cout << hexdom::summary(r, a.output, g.verbose);
  return 0;
}

int run_compare(const Global& g, const CompareArgs& a, const RunRecord& run) {
  a.picture.options();
  Outputs outputs{&a.report, &a.picture.png};
  std::vector<hexdom::ComparisonRow> rows;
  const std::vector<double> sizes = a.sizes.empty() ? std::vector<double>{0.0} : a.sizes;
  for (const std::string& input : a.inputs)
    for (double size : sizes)
      for (hexdom::Insertion mode : {hexdom::Insertion::frontal, hexdom::Insertion::smooth}) {
        hexdom::ComparisonRow row{input, a.options, {}};
        row.options.size = size;
        row.options.insertion.mode = mode;
        if (!g.quiet)
          std::cerr << "hexdom: " << input << ", " << (mode == hexdom::Insertion::smooth ? "smooth" : "frontal")
                    << " insertion\n";
        row.result = hexdom::mesh(hexdom::read_surface(input), row.options, {}, input);
        if (a.picture.png.empty()) row.result.mesh = {};  // only the figures are kept
        rows.push_back(std::move(row));
      }
  if (!a.picture.png.empty()) {
    std::vector<hexdom::PicturePanel> panels;
    for (const hexdom::ComparisonRow& row : rows) {
      std::ostringstream title;
      title << file_name(row.input) << ", "
            << (row.options.insertion.mode == hexdom::Insertion::smooth ? "smooth" : "frontal")
            << ", h = " << row.result.size;
      panels.push_back(a.picture.panel(row.result.mesh, title.str(), hexdom::cut_caption(row.result.stats)));
    }
    hexdom::PictureOptions o = a.picture.options();
    o.width *= static_cast<int>(panels.size()) / 2;  // the given width per frontal/smooth pair
    hexdom::write_picture(panels, o, a.picture.png);
  }
  // As JSON, each run's report with the compare run's arguments, its input's SHA-256 and the report file.
  std::string recorded;
  if (a.format == hexdom::TableFormat::json || !a.report.empty()) {
    auto list = nlohmann::ordered_json::parse(hexdom::comparison_table(rows, hexdom::TableFormat::json));
    for (auto& item : list) {
      const std::string input = item["input"].get<std::string>();
      const RunRecord record{run.arguments, hexdom::file_sha256(input), {}};
      item = nlohmann::ordered_json::parse(hexdom::with_run_record(item.dump(), record));
      if (!a.report.empty()) item["outputs"].push_back(a.report);
    }
    recorded = list.dump(2) + "\n";
  }
  std::cout << (a.format == hexdom::TableFormat::json ? recorded : hexdom::comparison_table(rows, a.format));
  if (!a.report.empty()) write_text(a.report, recorded);
  outputs.commit();
  if (!g.quiet && a.format == hexdom::TableFormat::text) std::cout << hexdom::comparison_verdicts(rows);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  hexdom::map_large_buffers_separately();  // peak memory: docs/benchmarks.md
  CLI::App app{"hexdom: hex-dominant volume meshes from closed surfaces and CAD models"};
  app.set_version_flag("--version", std::string("hexdom ") + HEXDOM_VERSION + "\nbuilt with " + hexdom::built_with());
  app.require_subcommand(1);
  app.fallthrough();
  hexdom::cli::Commands c;
  hexdom::cli::add_commands(app, c);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::cerr << "hexdom: " << e.what() << " (see hexdom --help)\n";
    return static_cast<int>(ExitCode::usage);
  }

  const Global& g = c.global;
  const RunRecord run{hexdom::cli::command_arguments({argv + 1, argv + argc}), {}, {}};
  std::unique_ptr<tbb::global_control> threads;
  if (g.threads > 0)
    threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                    static_cast<std::size_t>(g.threads));
  try {
    if (c.check->parsed()) return run_check(g, c.input, c);
    if (c.stats->parsed()) return run_stats(g, c.input, c.json);
    if (c.mesh->parsed()) return run_mesh(g, c.input, c.mesh_args, run);
    if (c.recombine->parsed()) return run_recombine(g, c.input, c.mesh_args, run);
    if (c.field->parsed()) return run_field(g, c.input, c.field_args, run);
    if (c.compare->parsed()) return run_compare(g, c.compare_args, run);
    if (c.surface_cmd->parsed()) return run_surface(g, c.input, c.surface_args, run);
    if (c.batch->parsed()) return run_batch(g, c, {argv + 1, argv + argc});
    if (c.summary->parsed()) return run_summary(c.summary_args);
  } catch (const Error& e) {
    std::cerr << "hexdom: " << e.what() << "\n";
    return static_cast<int>(e.code());
  } catch (const std::bad_alloc&) {
    std::cerr << "hexdom: out of memory\n";
    return static_cast<int>(ExitCode::internal);
  } catch (const std::exception& e) {
    std::cerr << "hexdom: internal error: " << e.what() << "\n";
    return static_cast<int>(ExitCode::internal);
  }
  return static_cast<int>(ExitCode::internal);
}
