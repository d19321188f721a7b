// `hexdom mesh` once its options are parsed, for the tool and the Python module alike.
#include <filesystem>

#include "cli/checks.hpp"
#include "cli/command_line.hpp"
#include "hexdom/atomic_file.hpp"
#include "hexdom/pipeline_files.hpp"

namespace hexdom::cli {

void write_text(const std::string& path, const std::string& text) {
  write_atomically(path, [&](const std::string& tmp) { return write_bytes(tmp, text); });
}

std::string recorded_report(const std::string& report, RunRecord run, const std::string& input_file,
                            std::initializer_list<const std::string*> outputs) {
  if (!input_file.empty() && run.input_sha256.empty()) run.input_sha256 = file_sha256(input_file);
  for (const std::string* o : outputs)
    if (!o->empty()) run.outputs.push_back(*o);
  return with_run_record(report, run);
}

void write_report(const std::string& path, const std::string& report, const RunRecord& run,
                  const std::string& input_file, std::initializer_list<const std::string*> outputs) {
  write_text(path, recorded_report(report, run, input_file, outputs) + "\n");
}

namespace {

// The mesh made and written with its pictures and report, all of them or none.
MeshResult mesh_and_write(const Surface* surface, const std::string& input, MeshArgs& a, const RunRecord& run,
                          const Progress& progress, std::string* report) {
  Outputs outputs{&a.output, &a.report, &a.picture.png, &a.picture.order_png};
  MeshResult r =
      surface ? mesh(*surface, a.options, progress, input) : mesh_file(input, a.output, a.options, a.write(), progress);
  if (surface && !a.output.empty()) write_mesh_result(r, a.output, a.write());
  const std::string title = std::filesystem::path(input).filename().string();
  if (!a.picture.png.empty())
    write_picture({a.picture.panel(r.mesh, title, cut_caption(r.stats))}, a.picture.options(), a.picture.png);
  if (!a.picture.order_png.empty())
    write_picture({{&r.mesh, title + ": insertion order", cut_caption(r.stats), "order", r.point_order}},
                  a.picture.options(), a.picture.order_png);
  if (!a.report.empty() || report) {
    const std::string text = recorded_report(to_json(r, input, a.options), run, surface ? "" : input,
                                             {&a.output, &a.report, &a.picture.png, &a.picture.order_png});
    if (!a.report.empty()) write_text(a.report, text + "\n");
    if (report) *report = text;
  }
  outputs.commit();
  return r;
}

}  // namespace

void with_failure_report(const std::string& command, const std::string& input, const std::string& input_file,
                         const std::string& report, const RunRecord& run, const std::function<void()>& work) {
  try {
    work();
  } catch (const Error& e) {
    if (report.empty() || (e.code() != ExitCode::meshing_failed && e.code() != ExitCode::internal)) throw;
    try {
      Outputs outputs{&report};
      write_report(report, failure_json(command, input, e.what(), static_cast<int>(e.code())), run, input_file,
                   {&report});
      outputs.commit();
    } catch (const Error&) {  // the run's own error is the one to tell
    }
    throw;
  }
}

MeshResult run_mesh_command(const Surface* surface, const std::string& input, MeshArgs& a, const RunRecord& run,
                            const Progress& progress, std::string* report) {
  a.prepare();
  MeshResult r;
  with_failure_report("mesh", input, surface ? "" : input, a.report, run,
                      [&] { r = mesh_and_write(surface, input, a, run, progress, report); });
  return r;
}

}  // namespace hexdom::cli
