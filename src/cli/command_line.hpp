// The command line's subcommands and options: their names, defaults, help and checks, defined once here for the
// `hexdom` tool, for `hexdom batch` (which passes them on to each part) and for the Python module (whose keyword
// arguments are these options).
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

#include "hexdom/io.hpp"
#include "hexdom/picture.hpp"
#include "hexdom/pipeline.hpp"
#include "hexdom/report.hpp"

namespace hexdom::cli {

struct Global {
  bool quiet = false;
  bool verbose = false;
  int threads = 0;
};

// `--picture FILE.png [--cut x|y|z|nx,ny,nz] [--picture-size WxH]`, shared by mesh, compare and field.
struct PictureArgs {
  std::string png, order_png;
  std::string cut = "x";
  std::string size;            // WIDTHxHEIGHT; empty: the defaults
  std::string color = "type";  // mesh and compare: the cells coloured by type or by quality
  // The panel of `mesh` as --picture-color asks: by type (the paper's colours) or by scaled Jacobian.
  PicturePanel panel(const MixedMesh& mesh, const std::string& title, const std::string& caption) const;
  // Parsed before the pipeline runs, so that a typo fails in a second, not after the mesh.
  PictureOptions options() const;
};

struct MeshArgs {
  std::string output;
  std::string report;
  bool binary = false;
  std::string msh_version = "4.1";
  MeshOptions options;
  WriteOptions write() const;
  PictureArgs picture;
  std::string size_field;  // --size-field FILE, read by `prepare`
  // What can be checked before any work (size bounds, the picture's options, the output's extension), and the
  // size field read. Throws Error(usage) or the reader's error.
  void prepare();
};

struct FieldArgs {
  std::string output;
  std::string report;
  FieldOptions options;
  PictureArgs picture;
};

struct SurfaceArgs {
  std::string output;
  std::string report;
  SurfaceOptions options;
};

struct CompareArgs {
  std::vector<std::string> inputs;
  std::vector<double> sizes;
  TableFormat format = TableFormat::text;
  std::string report;
  MeshOptions options;
  PictureArgs picture;
};

// `hexdom batch`: parts from the command line or a manifest, meshed into a folder with the mesh options given.
struct BatchArgs {
  std::vector<std::string> parts;
  std::string manifest;
  std::string output_dir;
  std::string format = "vtu";
  int jobs = 1;
  MeshArgs mesh;  // parsed to check them; each part is given them as they were written (given_arguments)
};

// `hexdom summary`: the batch summary table of mesh reports.
struct SummaryArgs {
  std::vector<std::string> reports;
  std::string output;
};

// Every subcommand's options, and which one was given. With `library` set, no input or output is required (the
// Python module passes its data in memory and writes only when asked).
struct Commands {
  bool library = false;
  Global global;
  std::string input;
  bool json = false;
  double feature_angle = defaults::feature_angle;
  bool estimate = false;  // check --size: estimate the mesh (mesh_args.options holds the size)
  MeshArgs mesh_args;     // mesh and recombine
  SurfaceArgs surface_args;
  CompareArgs compare_args;
  FieldArgs field_args;
  BatchArgs batch_args;
  SummaryArgs summary_args;
  CLI::App *check = nullptr, *stats = nullptr, *mesh = nullptr, *surface_cmd = nullptr, *compare = nullptr,
           *field = nullptr, *recombine = nullptr, *batch = nullptr, *summary = nullptr;
};

// Registers the global flags and every subcommand on `app`, storing into `c` (which must outlive the parse).
void add_commands(CLI::App& app, Commands& c);

// The arguments of a run as given, for its report and for `hexdom batch` to tell whether a part is up to date:
// everything after the program's name but the global options (-q, -v, --threads), whose mesh is the same.
std::vector<std::string> command_arguments(const std::vector<std::string>& args);

// Parses `args` as the options of `command` (mesh, surface, field, recombine) in library mode; a bad option throws
// Error(usage) with CLI11's message. `c` must not move afterwards (the parser held pointers into it).
void parse_command_options(Commands& c, const std::string& command, const std::vector<std::string>& args);

// Writes `text` to `path`, whole or not at all.
void write_text(const std::string& path, const std::string& text);
// A run's report with how it was asked for (with_run_record): `run`'s arguments, its input_sha256 (or, when that is
// empty, the SHA-256 of `input_file`; none when both are: data given in memory), the outputs that are not empty.
std::string recorded_report(const std::string& report, RunRecord run, const std::string& input_file,
                            std::initializer_list<const std::string*> outputs);
// recorded_report written to `path`.
void write_report(const std::string& path, const std::string& report, const RunRecord& run,
                  const std::string& input_file, std::initializer_list<const std::string*> outputs);

// Runs `work`; when it fails after the input was found good (meshing failed, an internal error) and a report was
// asked for, writes a failure report there (failure_json on `input`, with the run's record and the SHA-256 of
// `input_file` when not empty) before the error goes on. Bad usage, bad input and unwritable outputs write nothing;
// nor does `work`, whose outputs are dropped with it.
void with_failure_report(const std::string& command, const std::string& input, const std::string& input_file,
                         const std::string& report, const RunRecord& run, const std::function<void()>& work);

// `hexdom mesh` after parsing: meshes `surface` (or, when null, the file `input`), then writes the mesh, its
// pictures and its report as `a` asks, all of them or none. `input` names the data in messages and the report;
// `report`, when given, receives the recorded report (written or not).
MeshResult run_mesh_command(const Surface* surface, const std::string& input, MeshArgs& a, const RunRecord& run,
                            const Progress& progress, std::string* report = nullptr);

}  // namespace hexdom::cli
