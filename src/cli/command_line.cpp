#include "cli/command_line.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "cli/checks.hpp"
#include "hexdom/defaults.hpp"
#include "hexdom/error.hpp"

namespace hexdom::cli {

namespace {

// A number as the help text quotes a default.
std::string shown(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

// An input or an output every subcommand has: required on the command line, not in library mode.
template <class Value>
void add_required(CLI::App* sub, const Commands& c, const std::string& name, Value& value, const std::string& help) {
  sub->add_option(name, value, help)->required(!c.library);
}

void add_report_option(CLI::App* sub, std::string& path) {
  sub->add_option("--report", path, "Write a JSON report (docs/report-schema.md)");
}

constexpr const char* mesh_output_help = "Output mesh (.vtu, .msh, Abaqus .inp or CGNS .cgns)";
constexpr const char* face_uv_help =
    "A CAD model's faces resampled each in its own (u, v) parameter plane, the points on the face itself (the "
    "paper's way), instead of in CGAL's maps of their triangles (the default, which gives more hexahedra on the "
    "STEP parts measured)";
constexpr const char* surface_input_help =
    "Surface file (STL, OBJ, OFF, PLY, Gmsh .msh) or CAD model (STEP, IGES, BREP)";

// How a .msh output is written, on `mesh`, `batch` and `recombine`.
void add_msh_options(CLI::App* sub, MeshArgs& a) {
  sub->add_flag("--binary", a.binary, "Binary .msh instead of ASCII");
  sub->add_option("--msh-version", a.msh_version, "Gmsh format of a .msh output: 4.1 (default) | 2.2")
      ->check(CLI::IsMember({"4.1", "2.2"}));
}

void add_frame_init_option(CLI::App* sub, hexdom::FrameFieldOptions& o) {
  const std::map<std::string, hexdom::FrameInit> inits{{"flat", hexdom::FrameInit::flat},
                                                       {"smoothest", hexdom::FrameInit::smoothest},
                                                       {"nearest", hexdom::FrameInit::nearest}};
  sub->add_option("--frame-init", o.init,
                  "Interior frames before smoothing: flat (grown from the flat boundary regions, the smoothest first; "
                  "the solid's principal axes if none; default) | smoothest (grown from the whole boundary, the "
                  "smoothest first) | nearest (the nearest boundary node's, the paper)")
      ->transform(CLI::CheckedTransformer(inits));
}

void add_picture_options(CLI::App* sub, PictureArgs& p, const std::string& what, bool colours = false) {
  sub->add_option("--picture", p.png, "Write a PNG cut view: " + what);
  sub->add_option("--cut", p.cut, "Normal of the cut plane through the centre: x (default) | y | z | nx,ny,nz");
  sub->add_option("--picture-size", p.size,
                  "Picture size in pixels, WIDTHxHEIGHT (default " + std::to_string(defaults::picture_width) + "x" +
                      std::to_string(defaults::picture_height) + ")");
  if (colours)
    sub->add_option("--picture-color", p.color,
                    "The cells coloured by type (default: the paper's colours, with a legend) or by quality (scaled "
                    "Jacobian, a perceptually uniform map with a colour bar)")
        ->check(CLI::IsMember({"type", "quality"}));
}

// `--size H` (absolute: `size`) or `--size P%` (P % of the bounding-box diagonal: `fraction`, `size` 0).
void set_size(const std::string& text, double& size, double& fraction) {
  std::istringstream in(text);
  double v = 0;
  char percent = 0;
  if (!(in >> v) || ((in >> percent) && percent != '%') || !(in >> std::ws).eof() || !(v > 0) || !std::isfinite(v))
    throw CLI::ValidationError("--size", "'" + text + "': expected a positive length, or a percentage such as 2%");
  if (percent == '%')
    size = 0, fraction = v / 100;
  else
    size = v, fraction = 0;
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
  sub->add_option("--closing-quality", o.closing_quality,
                  "Scaled Jacobian the cells closing a quad face must reach, unless the tets they replace were worse "
                  "(default " +
                      shown(hexdom::defaults::closing_quality) + "; never below 0.02)")
      ->check(range(0.0, 1.0));
  sub->add_option("--iterated-search", o.iterated_search_rounds,
                  "Rounds of iterated local search after the swaps, per hex candidate (default " +
                      shown(hexdom::defaults::iterated_search_rounds) + "; 0: none)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--reselect", o.reselections,
                  "Selections again without the hexahedra the conformity gave back (default " +
                      shown(hexdom::defaults::reselections) + "; 0: none)")
      ->check(CLI::Range(0, 8));
}

// The optimization after the recombination, on `mesh`, `recombine` and `compare`.
void add_optimize_option(CLI::App* sub, hexdom::OptimizeOptions& o) {
  sub->add_option("--optimize", o.sweeps,
                  "Sweeps moving the inside vertices near poor cells to raise their scaled Jacobian (default " +
                      shown(hexdom::defaults::optimize_sweeps) + "; 0: none)")
      ->check(CLI::NonNegativeNumber);
}

std::string size_help() {
  return "(default: the bounding-box diagonal / " + shown(hexdom::defaults::size_divisor) + ")";
}

// `--size H|P%` on a subcommand whose size is `size`, or `fraction` of the diagonal; `what` names it.
void add_size_option(CLI::App* sub, double& size, double& fraction, const std::string& what) {
  sub->add_option_function<std::string>(
         "--size", [&size, &fraction](const std::string& text) { set_size(text, size, fraction); },
         what + ", or a percentage of the bounding-box diagonal (2%) " + size_help())
      ->type_name("H|P%");
}

std::string angle_help() {
  return "Dihedral angle (degrees) above which an edge is sharp (default " + shown(hexdom::defaults::feature_angle) +
         ")";
}

void add_check_and_stats(CLI::App& app, Commands& c) {
  c.check = app.add_subcommand("check", "Read and validate a closed surface; print what was found");
  add_required(c.check, c, "input", c.input, surface_input_help);
  c.check->add_flag("--json", c.json, "Print a JSON report instead of the summary");
  c.check->add_option("--feature-angle", c.feature_angle, angle_help())->check(range(0.0, 180.0));
  c.check
      ->add_option_function<std::string>(
          "--size",
          [&c](const std::string& text) {
            set_size(text, c.mesh_args.options.size, c.mesh_args.options.sizing.fraction), c.estimate = true;
          },
          "Also estimate the cells and the peak memory of meshing it at this h (or a percentage of the diagonal)")
      ->type_name("H|P%");

  c.stats = app.add_subcommand("stats", "Hex ratio, validity, quality and conformity of a mixed mesh");
  add_required(c.stats, c, "mesh", c.input, "Mesh file (.msh 2.2/4.1, .vtu)");
  c.stats->add_flag("--json", c.json, "Print a JSON report instead of the summary");
}

// The options of one mesh run, on `mesh` and on `batch`: everything but the input, the output, the report and the
// pictures, which name one part's files.
void add_mesh_options(CLI::App* sub, MeshArgs& a) {
  add_size_option(sub, a.options.size, a.options.sizing.fraction, "Target edge length h");
  sub->add_option("--size-min", a.options.sizing.size_min, "Every size at least this (default: none)")
      ->check(positive());
  sub->add_option("--size-max", a.options.sizing.size_max, "Every size at most this (default: none)")
      ->check(positive());
  sub->add_option("--gradation", a.options.sizing.gradation,
                  "Neighbouring sizes differ by at most (g - 1) times their distance (default " +
                      shown(hexdom::defaults::gradation) + ")")
      ->check(range(1.0, 100.0));
  sub->add_option(
         "--curvature-angle", a.options.sizing.curvature_angle,
         "On curved surface regions h <= R * this angle (degrees; R the radius of curvature; 0: off; default " +
             shown(hexdom::defaults::curvature_angle) + ")")
      ->check(range(0.0, 90.0));
  sub->add_option("--cells-across", a.options.sizing.cells_across,
                  "h <= the wall thickness / this, inside walls too (0: off; default " +
                      shown(hexdom::defaults::cells_across) + ")")
      ->check(range(0.0, 100.0));
  const std::map<std::string, bool> on_off{{"on", true}, {"off", false}};
  sub->add_option("--size-from-boundary", a.options.sizing.from_boundary,
                  "on (default): when the boundary is remeshed whole at a finer size than h to keep its volume, the "
                  "volume is meshed at that size on that boundary (if it would hold at most " +
                      shown(hexdom::defaults::size_from_boundary_max_cubes) +
                      " cubes of it), unless short of the quality floor and poorer than at h; off: at h")
      ->transform(CLI::CheckedTransformer(on_off));
  sub->add_option("--min-cubes", a.options.sizing.min_cubes,
                  "With no --size: a part holding fewer cubes of the default h than this, and not meshed at its "
                  "boundary's size, is meshed at the size that makes this many too, kept unless poorer (0: off; "
                  "default " +
                      shown(hexdom::defaults::min_cubes) + ")")
      ->check(range(0.0, 1e7));
  sub->add_option("--size-field", a.size_field,
                  "Sizes from a .msh ($NodeData \"size\") or .vtu (point array \"size\") file, on any mesh or "
                  "points; the smaller of it and --size applies");
  sub->add_option("--feature-angle", a.options.feature_angle, angle_help())->check(range(0.0, 180.0));
  sub->add_option_function<std::vector<std::string>>(
      "--group",
      [&a](const std::vector<std::string>& v) {
        for (const std::string& g : v) add_group(g, a.options);
      },
      "NAME=ID,ID,...: these boundary groups (CAD faces, the input's physical surfaces, or else the smooth patches; "
      "ids as the output names them) become one group called NAME; repeatable");
  sub->add_option("--max-cells", a.options.max_cells,
                  "Refuse, before any work, a size estimated to make more cells (volume / h^3; default " +
                      shown(hexdom::defaults::max_cells) + ")")
      ->check(range(1.0, 1e12));
  add_msh_options(sub, a);
  add_recombine_options(sub, a.options.recombine);
  add_optimize_option(sub, a.options.optimize);
  const std::map<std::string, hexdom::Insertion> insertions{{"smooth", hexdom::Insertion::smooth},
                                                            {"frontal", hexdom::Insertion::frontal}};
  sub->add_option("--insertion", a.options.insertion.mode,
                  "Point insertion queue: smooth (by frame-field smoothness, default) | frontal (FIFO, the baseline)")
      ->transform(CLI::CheckedTransformer(insertions));
  sub->add_option("--seed", a.options.insertion.seed,
                  "Ties in the insertion queues (boundary and volume) broken by a hash of this seed instead of by "
                  "age (0, the default); each seed gives its own mesh, the same one every time");
  sub->add_option("--exclusion", a.options.insertion.exclusion,
                  "Kept points at least this * h apart (default " + shown(hexdom::defaults::exclusion_smooth) +
                      " smooth, " + shown(hexdom::defaults::exclusion_frontal) + " frontal)")
      ->check(range(0.1, 1.5));
  sub->add_option("--smooth-iterations", a.options.frames.iterations,
                  "Frame smoothing sweeps (default " + shown(hexdom::defaults::smooth_iterations) + ")")
      ->check(CLI::NonNegativeNumber);
  add_frame_init_option(sub, a.options.frames);
  const std::map<std::string, hexdom::BoundaryMode> boundary_modes{{"resample", hexdom::BoundaryMode::resample},
                                                                   {"remesh", hexdom::BoundaryMode::remesh},
                                                                   {"keep", hexdom::BoundaryMode::keep}};
  sub->add_option("--surface", a.options.boundary,
                  "remesh (default): new boundary points along the cross field, patch by patch, and what cannot be "
                  "resampled remeshed isotropically at h (CGAL), saying why; what cannot be remeshed either keeps "
                  "its input triangles; resample: no remeshing (a patch that cannot be resampled keeps its input "
                  "triangles, and past half the area the whole input is kept); keep: the input triangles are the "
                  "boundary")
      ->transform(CLI::CheckedTransformer(boundary_modes));
  sub->add_flag("--face-uv", a.options.face_uv, face_uv_help);
}

void add_mesh(CLI::App& app, Commands& c) {
  c.mesh = app.add_subcommand("mesh", "Surface in, volume mesh out (the whole pipeline)");
  add_required(c.mesh, c, "input", c.input, surface_input_help);
  add_required(c.mesh, c, "-o,--output", c.mesh_args.output, mesh_output_help);
  add_report_option(c.mesh, c.mesh_args.report);
  add_mesh_options(c.mesh, c.mesh_args);
  add_picture_options(c.mesh, c.mesh_args.picture, "cells coloured by type, as the paper's Figs. 6, 8, 9", true);
  c.mesh->add_option("--picture-order", c.mesh_args.picture.order_png,
                     "Write a PNG cut view coloured by insertion order (the paper's Fig. 5(d))");
}

void add_surface(CLI::App& app, Commands& c) {
  c.surface_cmd = app.add_subcommand("surface", "Resample the boundary along the cross field");
  add_required(c.surface_cmd, c, "input", c.input, "Surface file");
  add_required(c.surface_cmd, c, "-o,--output", c.surface_args.output,
               "Output surface (.vtu, .msh, .stl, .obj, .off, .ply)");
  add_size_option(c.surface_cmd, c.surface_args.options.resample.size, c.surface_args.options.size_fraction,
                  "Spacing h");
  c.surface_cmd->add_option("--feature-angle", c.surface_args.options.feature_angle, angle_help())
      ->check(range(0.0, 180.0));
  add_report_option(c.surface_cmd, c.surface_args.report);
  c.surface_cmd->add_flag("--remesh", c.surface_args.options.resample.remesh_kept,
                          "Remesh isotropically at h (CGAL) what cannot be resampled, instead of keeping it");
  c.surface_cmd->add_flag("--face-uv", c.surface_args.options.resample.face_uv, face_uv_help);
  c.surface_cmd->add_option(
      "--seed", c.surface_args.options.resample.seed,
      "Ties in the insertion queue broken by a hash of this seed instead of by age (0, the default)");
  c.surface_cmd->add_option("--insertion", c.surface_args.options.resample.mode, "smooth (default) | frontal")
      ->transform(CLI::CheckedTransformer(std::map<std::string, hexdom::Insertion>{
          {"smooth", hexdom::Insertion::smooth}, {"frontal", hexdom::Insertion::frontal}}));
}

void add_compare(CLI::App& app, Commands& c) {
  c.compare = app.add_subcommand("compare", "Frontal against smoothness-ordered insertion: the paper's Table 1");
  add_required(c.compare, c, "inputs", c.compare_args.inputs, "Surface files");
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
  add_picture_options(c.compare, c.compare_args.picture, "frontal and smooth side by side", true);
}

void add_field(CLI::App& app, Commands& c) {
  c.field = app.add_subcommand("field", "Cross field, 3D frame field and smoothness, for inspection");
  add_required(c.field, c, "input", c.input, "Surface file");
  add_required(c.field, c, "-o,--output", c.field_args.output, "Output .vtu (the surface goes to <stem>_surface.vtu)");
  add_size_option(c.field, c.field_args.options.frames.size, c.field_args.options.size_fraction,
                  "Background edge length h");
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
  add_report_option(c.field, c.field_args.report);
}

void add_recombine(CLI::App& app, Commands& c) {
  c.recombine = app.add_subcommand("recombine", "Recombine a tetrahedral mesh into a hex-dominant one");
  add_required(c.recombine, c, "input", c.input, "Tetrahedral mesh (.msh 2.2/4.1, .vtu), made by anyone");
  add_required(c.recombine, c, "-o,--output", c.mesh_args.output, mesh_output_help);
  add_msh_options(c.recombine, c.mesh_args);
  add_report_option(c.recombine, c.mesh_args.report);
  add_recombine_options(c.recombine, c.mesh_args.options.recombine);
  add_optimize_option(c.recombine, c.mesh_args.options.optimize);
}

void add_batch(CLI::App& app, Commands& c) {
  BatchArgs& b = c.batch_args;
  c.batch = app.add_subcommand("batch", "Mesh many parts into a folder: a mesh and a report each, and a summary");
  c.batch->add_option("parts", b.parts, "Surface or CAD files (or give --manifest)");
  c.batch->add_option("--manifest", b.manifest,
                      "A .csv (columns part, size, format, groups, options) or .json (a list of objects with those "
                      "keys) naming the parts and their own options; paths relative to the manifest");
  add_required(c.batch, c, "-o,--output-dir", b.output_dir,
               "Folder for the meshes, reports and summaries (made if missing)");
  c.batch->add_option("--format", b.format, "Mesh format of every part without its own: vtu (default) | msh | inp")
      ->check(CLI::IsMember({"vtu", "msh", "inp"}));
  c.batch->add_option("--jobs", b.jobs, "Parts meshed at once (default 1); the cores are shared out between them")
      ->check(CLI::Range(1, 1024));
  add_mesh_options(c.batch, b.mesh);
}

void add_summary(CLI::App& app, Commands& c) {
  c.summary = app.add_subcommand("summary", "The batch summary table of mesh reports (hexdom mesh --report)");
  add_required(c.summary, c, "reports", c.summary_args.reports, "Mesh reports (.json)");
  c.summary->add_option("-o,--output", c.summary_args.output,
                        "Write the table here: .csv, .md or .json (default: text on standard output)");
}

// The global options: on the command line before or after the subcommand, never part of a run's arguments.
struct GlobalOption {
  const char* name;
  bool takes_value;
};
constexpr GlobalOption global_options[] = {
    {"-q", false}, {"--quiet", false}, {"-v", false}, {"--verbose", false}, {"--threads", true}};

}  // namespace

PicturePanel PictureArgs::panel(const MixedMesh& mesh, const std::string& title, const std::string& caption) const {
  if (color == "quality") return {&mesh, title, caption, "quality", cell_qualities(mesh), true};
  return {&mesh, title, caption, {}, {}};
}

PictureOptions PictureArgs::options() const {
  for (const std::string* f : {&png, &order_png})
    if (!f->empty() && std::filesystem::path(*f).extension() != ".png")
      throw Error(ExitCode::usage, *f + ": pictures are written as .png");
  PictureOptions o;
  o.cut = parse_cut(cut);
  if (size.empty()) return o;
  char x = 0;
  std::istringstream in(size);
  if (!(in >> o.width >> x >> o.height) || x != 'x' || !(in >> std::ws).eof())
    throw Error(ExitCode::usage, "--picture-size '" + size + "': expected WIDTHxHEIGHT, e.g. 1200x900");
  return o;
}

WriteOptions MeshArgs::write() const {
  WriteOptions w;
  w.binary = binary;
  w.msh_version = msh_version == "2.2" ? MshVersion::v22 : MshVersion::v41;
  return w;
}

void MeshArgs::prepare() {
  picture.options();
  const SizeOptions& s = options.sizing;
  if (s.size_min > 0 && s.size_max > 0 && s.size_min > s.size_max)
    throw Error(ExitCode::usage, "--size-min is larger than --size-max");
  if (!output.empty()) require_extension(output, mesh_output_extensions());
  if (!size_field.empty()) options.sizing.user = read_size_field(size_field);
}

void add_commands(CLI::App& app, Commands& c) {
  app.add_flag("-q,--quiet", c.global.quiet, "Print nothing but errors");
  app.add_flag("-v,--verbose", c.global.verbose, "Print each stage's figures too (mesh, recombine)");
  app.add_option("--threads", c.global.threads, "Worker threads (0: all cores)")->check(CLI::NonNegativeNumber);
  add_check_and_stats(app, c);
  add_mesh(app, c);
  add_surface(app, c);
  add_compare(app, c);
  add_field(app, c);
  add_recombine(app, c);
  add_batch(app, c);
  add_summary(app, c);
}

std::vector<std::string> command_arguments(const std::vector<std::string>& args) {
  std::vector<std::string> kept;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    bool global = false;
    for (const GlobalOption& g : global_options) {
      if (a == g.name) {
        global = true;
        k += g.takes_value ? 1 : 0;
      } else if (g.takes_value && a.rfind(std::string(g.name) + "=", 0) == 0) {
        global = true;
      }
    }
    if (!global) kept.push_back(a);
  }
  return kept;
}

void parse_command_options(Commands& c, const std::string& command, const std::vector<std::string>& args) {
  c.library = true;
  CLI::App app;
  add_commands(app, c);
  std::vector<std::string> reversed{args.rbegin(), args.rend()};  // CLI11 parses a vector from its back
  reversed.push_back(command);
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    throw Error(ExitCode::usage, e.what());
  }
  c.check = c.stats = c.mesh = c.surface_cmd = c.compare = c.field = c.recombine = c.batch = c.summary = nullptr;
}

}  // namespace hexdom::cli
