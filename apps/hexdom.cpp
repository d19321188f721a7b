// The hexdom command line: parses, calls the library, prints. No algorithm lives here.
#include <tbb/global_control.h>

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>

#include "checks.hpp"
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

struct Global {
  bool quiet = false;
  bool verbose = false;
  int threads = 0;
};

int run_check(const Global& g, const std::string& input, bool json, double feature_angle) {
  hexdom::Surface surface = hexdom::read_surface(input);
  hexdom::CheckOptions options;
  options.feature_angle = feature_angle;
  const hexdom::SurfaceReport report = hexdom::check_surface(surface, options);
  if (json)
    std::cout << hexdom::to_json(report, input) << "\n";
  else if (!g.quiet)
    std::cout << hexdom::summary(report);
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
// percentage, redrawn at most ten times a second, closed when the next stage begins or the printer goes away.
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
        std::cerr << "hexdom: " << message << std::flush, open_ = true, message_ = message;
      else
        std::cerr << "hexdom: " << message << "\n";
      return;
    }
    if (!tty_ || message != message_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const int filled = static_cast<int>(20 * std::clamp(fraction, 0.0, 1.0));
    std::cerr << "\r\033[Khexdom: " << message << " [" << std::string(filled, '#') << std::string(20 - filled, ' ')
              << "] " << static_cast<int>(100 * std::clamp(fraction, 0.0, 1.0)) << " %" << std::flush;
  }
  void close_line() {
    if (open_) std::cerr << "\n";
    open_ = false;
  }

  bool quiet_, tty_;
  bool open_ = false;
  std::string message_;
  std::chrono::steady_clock::time_point last_{};
};

// `--picture FILE.png [--cut x|y|z|nx,ny,nz] [--picture-size WxH]`, shared by mesh, compare and field.
struct PictureArgs {
  std::string png, order_png;
  std::string cut = "x";
  std::string size =
      std::to_string(hexdom::defaults::picture_width) + "x" + std::to_string(hexdom::defaults::picture_height);

  // Parsed before the pipeline runs, so that a typo fails in a second, not after the mesh.
  hexdom::PictureOptions options() const {
    for (const std::string* f : {&png, &order_png})
      if (!f->empty() && std::filesystem::path(*f).extension() != ".png")
        throw Error(ExitCode::usage, *f + ": pictures are written as .png");
    hexdom::PictureOptions o;
    o.cut = hexdom::parse_cut(cut);
    char x = 0;
    std::istringstream in(size);
    if (!(in >> o.width >> x >> o.height) || x != 'x' || !(in >> std::ws).eof())
      throw Error(ExitCode::usage, "--picture-size '" + size + "': expected WIDTHxHEIGHT, e.g. 1200x900");
    return o;
  }
};

// The notes of a result on stderr, each naming the input.
void print_notes(const std::string& input, const std::vector<std::string>& notes) {
  for (const std::string& n : notes) std::cerr << "hexdom: " << input << ": " << n << "\n";
}

// A number as the help text quotes a default.
std::string shown(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

void add_frame_init_option(CLI::App* sub, hexdom::FrameFieldOptions& o) {
  const std::map<std::string, hexdom::FrameInit> inits{{"smoothest", hexdom::FrameInit::smoothest},
                                                       {"nearest", hexdom::FrameInit::nearest}};
  sub->add_option("--frame-init", o.init,
                  "Interior frames before smoothing: smoothest (grown from the smoothest boundary first, default) | "
                  "nearest (the nearest boundary node's, the paper)")
      ->transform(CLI::CheckedTransformer(inits));
}

std::string file_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

void add_picture_options(CLI::App* sub, PictureArgs& p, const std::string& what) {
  sub->add_option("--picture", p.png, "Write a PNG cut view: " + what);
  sub->add_option("--cut", p.cut, "Normal of the cut plane through the centre: x (default) | y | z | nx,ny,nz");
  sub->add_option("--picture-size", p.size, "Picture size in pixels, WIDTHxHEIGHT (default " + p.size + ")");
}

struct MeshArgs {
  std::string output;
  std::string report;
  bool binary = false;
  std::string msh_version = "4.1";
  hexdom::MeshOptions options;
  hexdom::WriteOptions write() const {
    hexdom::WriteOptions w;
    w.binary = binary;
    w.msh_version = msh_version == "2.2" ? hexdom::MshVersion::v22 : hexdom::MshVersion::v41;
    return w;
  }
  PictureArgs picture;
  std::string size_field;  // --size-field FILE, read before the run
};

// `--size H` (absolute) or `--size P%` (P % of the bounding-box diagonal).
void set_size(const std::string& text, hexdom::MeshOptions& o) {
  std::istringstream in(text);
  double v = 0;
  char percent = 0;
  if (!(in >> v) || ((in >> percent) && percent != '%') || !(in >> std::ws).eof() || !(v > 0) || !std::isfinite(v))
    throw CLI::ValidationError("--size", "'" + text + "': expected a positive length, or a percentage such as 2%");
  if (percent == '%')
    o.size = 0, o.sizing.fraction = v / 100;
  else
    o.size = v;
}

// `--group NAME=ID,ID,...`: the boundary groups with these ids merged into one named NAME.
void add_group(const std::string& text, hexdom::MeshOptions& o) {
  const auto refuse = [&] {
    throw CLI::ValidationError("--group", "'" + text + "': expected NAME=ID,ID,... (ids as the output names them)");
  };
  const std::size_t eq = text.find('=');
  if (eq == 0 || eq == std::string::npos || eq + 1 == text.size()) refuse();
  hexdom::GroupMerge m;
  m.name = text.substr(0, eq);
  std::istringstream in(text.substr(eq + 1));
  for (std::string id; std::getline(in, id, ',');) {
    if (id.empty() || id.size() > 9 || id.find_first_not_of("0123456789") != std::string::npos) refuse();
    m.ids.push_back(std::stoi(id));
  }
  o.groups.push_back(m);
}

void write_report(const std::string& path, const std::string& text) {
  hexdom::write_atomically(path, [&](const std::string& tmp) { return hexdom::write_bytes(tmp, text + "\n"); });
}

// The recombination options, shared by `mesh` and `recombine`.
void add_recombine_options(CLI::App* sub, hexdom::RecombineOptions& o) {
  const std::map<std::string, hexdom::RecombineLevel> levels{
      {"hex", hexdom::RecombineLevel::hex},
      {"hex-prism", hexdom::RecombineLevel::hex_prism},
      {"hex-prism-pyramid", hexdom::RecombineLevel::hex_prism_pyramid}};
  const std::map<std::string, hexdom::Conformity> conformity{{"conforming", hexdom::Conformity::conforming},
                                                             {"none", hexdom::Conformity::none}};
  const std::map<std::string, hexdom::SelectionWeight> weights{{"quality", hexdom::SelectionWeight::quality},
                                                               {"count", hexdom::SelectionWeight::count},
                                                               {"volume", hexdom::SelectionWeight::volume}};
  sub->add_option("--level", o.level, "Cells to make: hex | hex-prism | hex-prism-pyramid (default)")
      ->transform(CLI::CheckedTransformer(levels));
  sub->add_option("--conformity", o.conformity, "conforming (default): no quad against triangles; none: as Gmsh")
      ->transform(CLI::CheckedTransformer(conformity));
  sub->add_option("--weight", o.weight, "Selection weight: quality (default) | count | volume")
      ->transform(CLI::CheckedTransformer(weights));
  sub->add_option("--min-quality", o.min_quality,
                  "Smallest scaled Jacobian of a candidate cell (default " + shown(hexdom::defaults::min_quality) + ")")
      ->check(range(0.0, 1.0));
  sub->add_option(
         "--max-warp", o.max_warp_degrees,
         "Largest fold of a candidate's quad face in degrees, between the normals of its two triangles (default " +
             shown(hexdom::defaults::max_warp_degrees) + ")")
      ->check(range(0.0, 90.0));
  sub->add_option("--local-search", o.local_search_passes,
                  "Passes of swap search after greedy (default " + shown(hexdom::defaults::local_search_passes) + ")")
      ->check(CLI::NonNegativeNumber);
}

// The optimization after the recombination, on `mesh`, `recombine` and `compare`.
void add_optimize_option(CLI::App* sub, hexdom::OptimizeOptions& o) {
  sub->add_option("--optimize", o.sweeps,
                  "Sweeps moving the inside vertices near poor cells to raise their scaled Jacobian (default " +
                      shown(hexdom::defaults::optimize_sweeps) + "; 0: none)")
      ->check(CLI::NonNegativeNumber);
}

int run_recombine(const Global& g, const std::string& input, const MeshArgs& a) {
  require_extension(a.output, {".vtu", ".msh", ".inp"});
  Outputs outputs{&a.output, &a.report};
  ProgressPrinter printer(g);
  hexdom::RecombineRunOptions options{a.options.recombine, a.options.optimize};
  const hexdom::RecombineResult r = hexdom::recombine_file(input, a.output, options, a.write(), printer.callback());
  printer.finish();
  if (!a.report.empty()) write_report(a.report, hexdom::to_json(r, input, options));
  outputs.commit();
  if (!g.quiet) std::cout << hexdom::summary(r, a.output, g.verbose);
  return 0;
}

struct FieldArgs {
  std::string output;
  std::string report;
  hexdom::FieldOptions options;
  PictureArgs picture;
};

int run_field(const Global& g, const std::string& input, const FieldArgs& a) {
  ProgressPrinter printer(g);
  const hexdom::Progress progress = printer.callback();
  if (std::filesystem::path(a.output).extension() != ".vtu")
    throw Error(ExitCode::usage, a.output + ": the field is written as .vtu");
  a.picture.options();
  Outputs outputs{&a.output, &a.report, &a.picture.png};
  const hexdom::FieldResult r = hexdom::field_file(input, a.options, progress);
  printer.finish();
  const std::string surface_file = hexdom::write_field(r, a.output);
  if (!a.report.empty()) write_report(a.report, hexdom::to_json(r, input, a.options));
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

struct SurfaceArgs {
  std::string output;
  std::string report;
  hexdom::SurfaceOptions options;
};

int run_surface(const Global& g, const std::string& input, const SurfaceArgs& a) {
  require_extension(a.output, {".vtu", ".msh", ".stl", ".obj", ".off", ".ply"});
  Outputs outputs{&a.output, &a.report};
  const hexdom::SurfaceResult run = hexdom::surface_file(input, a.output, a.options);
  // The report is written either way: a batch job wants to know why a boundary was not resampled.
  if (!a.report.empty()) write_report(a.report, hexdom::to_json(run, input));
  outputs.commit();
  if (!run.result.resampled && !run.result.remeshed)
    throw Error(ExitCode::meshing_failed, input + ": cannot resample the boundary: " + run.result.why_not);
  print_notes(input, hexdom::notes(run));
  if (!g.quiet) std::cout << hexdom::summary(run, a.output);
  return 0;
}

int run_mesh(const Global& g, const std::string& input, MeshArgs& a) {
  a.picture.options();
  const hexdom::SizeOptions& s = a.options.sizing;
  if (s.size_min > 0 && s.size_max > 0 && s.size_min > s.size_max)
    throw Error(ExitCode::usage, "--size-min is larger than --size-max");
  require_extension(a.output, {".vtu", ".msh", ".inp"});
  Outputs outputs{&a.output, &a.report, &a.picture.png, &a.picture.order_png};
  if (!a.size_field.empty()) a.options.sizing.user = hexdom::read_size_field(a.size_field);
  ProgressPrinter printer(g);
  const hexdom::MeshResult r = hexdom::mesh_file(input, a.output, a.options, a.write(), printer.callback());
  printer.finish();
  if (!a.picture.png.empty())
    hexdom::write_picture({{&r.mesh, file_name(input), hexdom::cut_caption(r.stats), {}, {}}}, a.picture.options(),
                          a.picture.png);
  if (!a.picture.order_png.empty())
    hexdom::write_picture(
        {{&r.mesh, file_name(input) + ": insertion order", hexdom::cut_caption(r.stats), "order", r.point_order}},
        a.picture.options(), a.picture.order_png);
  print_notes(input, hexdom::notes(r));
  if (!a.report.empty()) write_report(a.report, hexdom::to_json(r, input, a.options));
  outputs.commit();
  if (!g.quiet) std::cout << hexdom::summary(r, a.output, g.verbose);
  return 0;
}

struct CompareArgs {
  std::vector<std::string> inputs;
  std::vector<double> sizes;
  hexdom::TableFormat format = hexdom::TableFormat::text;
  std::string report;
  hexdom::MeshOptions options;
  PictureArgs picture;
};

int run_compare(const Global& g, const CompareArgs& a) {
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
      panels.push_back({&row.result.mesh, title.str(), hexdom::cut_caption(row.result.stats), {}, {}});
    }
    hexdom::PictureOptions o = a.picture.options();
    o.width *= static_cast<int>(panels.size()) / 2;  // the given width per frontal/smooth pair
    hexdom::write_picture(panels, o, a.picture.png);
  }
  std::cout << hexdom::comparison_table(rows, a.format);
  if (!a.report.empty()) write_report(a.report, hexdom::comparison_table(rows, hexdom::TableFormat::json));
  outputs.commit();
  if (!g.quiet && a.format == hexdom::TableFormat::text) std::cout << hexdom::comparison_verdicts(rows);
  return 0;
}

// Every subcommand's options, and which one was given.
struct Commands {
  std::string input;
  bool json = false;
  double feature_angle = hexdom::defaults::feature_angle;
  MeshArgs mesh_args;  // mesh and recombine
  SurfaceArgs surface_args;
  CompareArgs compare_args;
  FieldArgs field_args;
  CLI::App *check = nullptr, *stats = nullptr, *mesh = nullptr, *surface_cmd = nullptr, *compare = nullptr,
           *field = nullptr, *recombine = nullptr;
};

std::string size_help() {
  return "(default: the bounding-box diagonal / " + shown(hexdom::defaults::size_divisor) + ")";
}
std::string angle_help() {
  return "Dihedral angle (degrees) above which an edge is sharp (default " + shown(hexdom::defaults::feature_angle) +
         ")";
}

void add_check_and_stats(CLI::App& app, Commands& c) {
  c.check = app.add_subcommand("check", "Read and validate a closed surface; print what was found");
  c.check->add_option("input", c.input, "Surface file (STL, OBJ, OFF, PLY, Gmsh .msh)")->required();
  c.check->add_flag("--json", c.json, "Print a JSON report instead of the summary");
  c.check->add_option("--feature-angle", c.feature_angle, angle_help())->check(range(0.0, 180.0));

  c.stats = app.add_subcommand("stats", "Hex ratio, validity, quality and conformity of a mixed mesh");
  c.stats->add_option("mesh", c.input, "Mesh file (.msh 2.2/4.1, .vtu)")->required();
  c.stats->add_flag("--json", c.json, "Print a JSON report instead of the summary");
}

void add_mesh(CLI::App& app, Commands& c) {
  c.mesh = app.add_subcommand("mesh", "Surface in, volume mesh out (the whole pipeline)");
  c.mesh->add_option("input", c.input, "Surface file (STL, OBJ, OFF, PLY, Gmsh .msh)")->required();
  c.mesh->add_option("-o,--output", c.mesh_args.output, "Output mesh (.vtu, .msh or Abaqus .inp)")->required();
  c.mesh
      ->add_option_function<std::string>(
          "--size", [&c](const std::string& text) { set_size(text, c.mesh_args.options); },
          "Target edge length h, or a percentage of the bounding-box diagonal (2%) " + size_help())
      ->type_name("H|P%");
  c.mesh->add_option("--size-min", c.mesh_args.options.sizing.size_min, "Every size at least this (default: none)")
      ->check(positive());
  c.mesh->add_option("--size-max", c.mesh_args.options.sizing.size_max, "Every size at most this (default: none)")
      ->check(positive());
  c.mesh
      ->add_option("--gradation", c.mesh_args.options.sizing.gradation,
                   "Neighbouring sizes differ by at most (g - 1) times their distance (default " +
                       shown(hexdom::defaults::gradation) + ")")
      ->check(range(1.0, 100.0));
  c.mesh
      ->add_option(
          "--curvature-angle", c.mesh_args.options.sizing.curvature_angle,
          "On curved surface regions h <= R * this angle (degrees; R the radius of curvature; 0: off; default " +
              shown(hexdom::defaults::curvature_angle) + ")")
      ->check(range(0.0, 90.0));
  c.mesh
      ->add_option("--cells-across", c.mesh_args.options.sizing.cells_across,
                   "h <= the wall thickness / this, inside walls too (0: off; default " +
                       shown(hexdom::defaults::cells_across) + ")")
      ->check(range(0.0, 100.0));
  c.mesh->add_option("--size-field", c.mesh_args.size_field,
                     "Sizes from a .msh ($NodeData \"size\") or .vtu (point array \"size\") file, on any mesh or "
                     "points; the smaller of it and --size applies");
  c.mesh->add_option("--feature-angle", c.mesh_args.options.feature_angle, angle_help())->check(range(0.0, 180.0));
  c.mesh->add_option_function<std::vector<std::string>>(
      "--group",
      [&c](const std::vector<std::string>& v) {
        for (const std::string& g : v) add_group(g, c.mesh_args.options);
      },
      "NAME=ID,ID,...: these boundary groups (CAD faces, the input's physical surfaces, or else the smooth patches; "
      "ids as the output names them) become one group called NAME; repeatable");
  c.mesh
      ->add_option("--max-cells", c.mesh_args.options.max_cells,
                   "Refuse, before any work, a size estimated to make more cells (volume / h^3; default " +
                       shown(hexdom::defaults::max_cells) + ")")
      ->check(range(1.0, 1e12));
  c.mesh->add_flag("--binary", c.mesh_args.binary, "Binary .msh instead of ASCII");
  c.mesh->add_option("--msh-version", c.mesh_args.msh_version, "Gmsh format of a .msh output: 4.1 (default) | 2.2")
      ->check(CLI::IsMember({"4.1", "2.2"}));
  c.mesh->add_option("--report", c.mesh_args.report, "Write a JSON report (docs/report-schema.md)");
  add_recombine_options(c.mesh, c.mesh_args.options.recombine);
  add_optimize_option(c.mesh, c.mesh_args.options.optimize);
  add_picture_options(c.mesh, c.mesh_args.picture, "cells coloured by type, as the paper's Figs. 6, 8, 9");
  c.mesh->add_option("--picture-order", c.mesh_args.picture.order_png,
                     "Write a PNG cut view coloured by insertion order (the paper's Fig. 5(d))");
  const std::map<std::string, hexdom::Insertion> insertions{{"smooth", hexdom::Insertion::smooth},
                                                            {"frontal", hexdom::Insertion::frontal}};
  c.mesh
      ->add_option("--insertion", c.mesh_args.options.insertion.mode,
                   "Point insertion queue: smooth (by frame-field smoothness, default) | frontal (FIFO, the baseline)")
      ->transform(CLI::CheckedTransformer(insertions));
  c.mesh->add_option("--seed", c.mesh_args.options.insertion.seed,
                     "Ties in the insertion queues (boundary and volume) broken by a hash of this seed instead of by "
                     "age (0, the default); each seed gives its own mesh, the same one every time");
  c.mesh
      ->add_option("--exclusion", c.mesh_args.options.insertion.exclusion,
                   "Kept points at least this * h apart (default " + shown(hexdom::defaults::exclusion_smooth) +
                       " smooth, " + shown(hexdom::defaults::exclusion_frontal) + " frontal)")
      ->check(range(0.1, 1.5));
  c.mesh
      ->add_option("--smooth-iterations", c.mesh_args.options.frames.iterations,
                   "Frame smoothing sweeps (default " + shown(hexdom::defaults::smooth_iterations) + ")")
      ->check(CLI::NonNegativeNumber);
  add_frame_init_option(c.mesh, c.mesh_args.options.frames);
  const std::map<std::string, hexdom::BoundaryMode> boundary_modes{{"resample", hexdom::BoundaryMode::resample},
                                                                   {"remesh", hexdom::BoundaryMode::remesh},
                                                                   {"keep", hexdom::BoundaryMode::keep}};
  c.mesh
      ->add_option("--surface", c.mesh_args.options.boundary,
                   "remesh (default): new boundary points along the cross field, patch by patch, and what cannot be "
                   "resampled remeshed isotropically at h (CGAL), saying why; what cannot be remeshed either keeps "
                   "its input triangles; resample: no remeshing (a patch that cannot be resampled keeps its input "
                   "triangles, and past half the area the whole input is kept); keep: the input triangles are the "
                   "boundary")
      ->transform(CLI::CheckedTransformer(boundary_modes));
}

void add_surface(CLI::App& app, Commands& c) {
  c.surface_cmd = app.add_subcommand("surface", "Resample the boundary along the cross field");
  c.surface_cmd->add_option("input", c.input, "Surface file")->required();
  c.surface_cmd->add_option("-o,--output", c.surface_args.output, "Output surface (.vtu, .msh, .stl, .obj, .off, .ply)")
      ->required();
  c.surface_cmd->add_option("--size", c.surface_args.options.resample.size, "Spacing h " + size_help())
      ->check(positive());
  c.surface_cmd->add_option("--feature-angle", c.surface_args.options.feature_angle, angle_help())
      ->check(range(0.0, 180.0));
  c.surface_cmd->add_option("--report", c.surface_args.report, "Write a JSON report (docs/report-schema.md)");
  c.surface_cmd->add_flag("--remesh", c.surface_args.options.resample.remesh_kept,
                          "Remesh isotropically at h (CGAL) what cannot be resampled, instead of keeping it");
  c.surface_cmd->add_option(
      "--seed", c.surface_args.options.resample.seed,
      "Ties in the insertion queue broken by a hash of this seed instead of by age (0, the default)");
  c.surface_cmd->add_option("--insertion", c.surface_args.options.resample.mode, "smooth (default) | frontal")
      ->transform(CLI::CheckedTransformer(std::map<std::string, hexdom::Insertion>{
          {"smooth", hexdom::Insertion::smooth}, {"frontal", hexdom::Insertion::frontal}}));
}

void add_compare(CLI::App& app, Commands& c) {
  c.compare = app.add_subcommand("compare", "Frontal against smoothness-ordered insertion: the paper's Table 1");
  c.compare->add_option("inputs", c.compare_args.inputs, "Surface files")->required();
  c.compare->add_option("--size", c.compare_args.sizes, "Target edge length " + size_help())
      ->check(positive())
      ->expected(1);
  c.compare->add_option("--sizes", c.compare_args.sizes, "Several sizes, comma separated")
      ->delimiter(',')
      ->check(positive());
  const std::map<std::string, hexdom::TableFormat> formats{{"text", hexdom::TableFormat::text},
                                                           {"markdown", hexdom::TableFormat::markdown},
                                                           {"csv", hexdom::TableFormat::csv},
                                                           {"json", hexdom::TableFormat::json}};
  c.compare->add_option("--format", c.compare_args.format, "text (default) | markdown | csv | json")
      ->transform(CLI::CheckedTransformer(formats));
  c.compare->add_option("--report", c.compare_args.report, "Write every run's JSON report to this file");
  c.compare->add_option("--smooth-iterations", c.compare_args.options.frames.iterations, "Frame smoothing sweeps")
      ->check(CLI::NonNegativeNumber);
  add_frame_init_option(c.compare, c.compare_args.options.frames);
  c.compare->add_option("--seed", c.compare_args.options.insertion.seed,
                        "Tie-break seed of the insertion queue (0: by age)");
  add_recombine_options(c.compare, c.compare_args.options.recombine);
  add_optimize_option(c.compare, c.compare_args.options.optimize);
  add_picture_options(c.compare, c.compare_args.picture, "frontal and smooth side by side");
}

void add_field(CLI::App& app, Commands& c) {
  c.field = app.add_subcommand("field", "Cross field, 3D frame field and smoothness, for inspection");
  c.field->add_option("input", c.input, "Surface file")->required();
  c.field->add_option("-o,--output", c.field_args.output, "Output .vtu (the surface goes to <stem>_surface.vtu)")
      ->required();
  c.field->add_option("--size", c.field_args.options.frames.size, "Background edge length h " + size_help())
      ->check(positive());
  c.field
      ->add_option("--smooth-iterations", c.field_args.options.frames.iterations,
                   "Smoothing sweeps at most (default " + shown(hexdom::defaults::smooth_iterations) + ")")
      ->check(CLI::NonNegativeNumber);
  add_frame_init_option(c.field, c.field_args.options.frames);
  c.field->add_option("--feature-angle", c.field_args.options.feature_angle, angle_help())->check(range(0.0, 180.0));
  const std::map<std::string, hexdom::SmoothnessEstimator> estimators{
      {"minimal-rotation", hexdom::SmoothnessEstimator::minimal_rotation},
      {"paper", hexdom::SmoothnessEstimator::paper}};
  c.field
      ->add_option("--estimator", c.field_args.options.frames.estimator,
                   "Smoothness estimator: minimal-rotation (default) | paper")
      ->transform(CLI::CheckedTransformer(estimators));
  add_picture_options(c.field, c.field_args.picture, "the smoothness on the background mesh (the paper's Fig. 7)");
  c.field->add_option("--report", c.field_args.report, "Write a JSON report (docs/report-schema.md)");
}

void add_recombine(CLI::App& app, Commands& c) {
  c.recombine = app.add_subcommand("recombine", "Recombine a tetrahedral mesh into a hex-dominant one");
  c.recombine->add_option("input", c.input, "Tetrahedral mesh (.msh 2.2/4.1, .vtu), made by anyone")->required();
  c.recombine->add_option("-o,--output", c.mesh_args.output, "Output mesh (.vtu, .msh or Abaqus .inp)")->required();
  c.recombine->add_flag("--binary", c.mesh_args.binary, "Binary .msh instead of ASCII");
  c.recombine->add_option("--msh-version", c.mesh_args.msh_version, "Gmsh format of a .msh output: 4.1 (default) | 2.2")
      ->check(CLI::IsMember({"4.1", "2.2"}));
  c.recombine->add_option("--report", c.mesh_args.report, "Write a JSON report (docs/report-schema.md)");
  add_recombine_options(c.recombine, c.mesh_args.options.recombine);
  add_optimize_option(c.recombine, c.mesh_args.options.optimize);
}

}  // namespace

int main(int argc, char** argv) {
  hexdom::map_large_buffers_separately();  // peak memory: docs/benchmarks.md
  CLI::App app{"hexdom: hex-dominant volume meshes from closed surfaces and CAD models"};
  app.set_version_flag("--version", std::string("hexdom ") + HEXDOM_VERSION + "\nbuilt with " + hexdom::built_with());
  app.require_subcommand(1);
  app.fallthrough();
  Global g;
  app.add_flag("-q,--quiet", g.quiet, "Print nothing but errors");
  app.add_flag("-v,--verbose", g.verbose, "Print each stage's figures too (mesh, recombine)");
  app.add_option("--threads", g.threads, "Worker threads (0: all cores)")->check(CLI::NonNegativeNumber);
  Commands c;
  add_check_and_stats(app, c);
  add_mesh(app, c);
  add_surface(app, c);
  add_compare(app, c);
  add_field(app, c);
  add_recombine(app, c);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::cerr << "hexdom: " << e.what() << " (see hexdom --help)\n";
    return static_cast<int>(ExitCode::usage);
  }

  std::unique_ptr<tbb::global_control> threads;
  if (g.threads > 0)
    threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                    static_cast<std::size_t>(g.threads));
  try {
    if (c.check->parsed()) return run_check(g, c.input, c.json, c.feature_angle);
    if (c.stats->parsed()) return run_stats(g, c.input, c.json);
    if (c.mesh->parsed()) return run_mesh(g, c.input, c.mesh_args);
    if (c.recombine->parsed()) return run_recombine(g, c.input, c.mesh_args);
    if (c.field->parsed()) return run_field(g, c.input, c.field_args);
    if (c.compare->parsed()) return run_compare(g, c.compare_args);
    if (c.surface_cmd->parsed()) return run_surface(g, c.input, c.surface_args);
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
