#include "hexdom/pipeline.hpp"

#include <chrono>
#include <filesystem>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "hexdom/error.hpp"
#include "hexdom/heap.hpp"
#include "hexdom/inside.hpp"
#include "hexdom/io.hpp"
#include "hexdom/point_insertion.hpp"
#include "hexdom/recombine.hpp"
#include "hexdom/tet_mesh.hpp"
#include "hexdom/tetrahedralize.hpp"

namespace hexdom {

namespace {


class Stopwatch {
 public:
  explicit Stopwatch(std::vector<StageTime>& log) : log_(log), start_(std::chrono::steady_clock::now()) {}
  void lap(const std::string& stage) {
    const auto now = std::chrono::steady_clock::now();
    log_.push_back({stage, std::chrono::duration<double>(now - start_).count()});
    start_ = now;
  }
  // For a stage that timed itself: the clock goes on from now.
  void restart() { start_ = std::chrono::steady_clock::now(); }

 private:
  std::vector<StageTime>& log_;
  std::chrono::steady_clock::time_point start_;
};

// The optimization after a recombination, held to the limits that recombination used.
OptimizeStats optimize_recombined(MixedMesh& mesh, OptimizeOptions optimize, const RecombineOptions& recombined) {
  optimize.max_warp_degrees = recombined.max_warp_degrees;
  optimize.min_quality = recombined.min_quality;
  return optimize_vertices(mesh, optimize);
}

// A stage's fractions, passed on with the stage's message.
StageProgress fraction_of(const Progress& progress, const std::string& message) {
  if (!progress) return {};
  return [progress, message](double f) { progress(message, f); };
}

// Labels every mesh point with its insertion order and smoothness. TetGen and the recombination copy coordinates
// exactly and may renumber, so points are matched by coordinates.
// `field_smoothness`: the frame field's smoothness at its boundary nodes, by coordinates.
void label_points(MeshResult& r, const Surface& boundary, const std::map<Point, double>& field_smoothness,
                  const InsertedPoints& inserted) {
  std::map<Point, std::pair<double, double>> label;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Point& p : boundary.points) {
    const auto it = field_smoothness.find(p);
    label.emplace(p, std::make_pair(0.0, it == field_smoothness.end() ? nan : it->second));
  }
  for (std::size_t k = 0; k < inserted.points.size(); ++k)
    label.emplace(inserted.points[k], std::make_pair(static_cast<double>(k + 1), inserted.smoothness[k]));
  r.point_order.assign(r.mesh.points.size(), nan);
  r.point_smoothness.assign(r.mesh.points.size(), nan);
  for (std::size_t v = 0; v < r.mesh.points.size(); ++v) {
    const auto it = label.find(r.mesh.points[v]);
    if (it == label.end()) continue;
    r.point_order[v] = it->second.first;
    r.point_smoothness[v] = it->second.second;
  }
}

}  // namespace

MeshResult mesh_file(const std::string& input, const MeshOptions& options, const Progress& progress) {
  auto say = [&](const std::string& s) {
    if (progress) progress(s, -1.0);
  };
  start_tetgen_worker();  // before the program grows (tetrahedralize.hpp)
  MeshResult r;
  Stopwatch clock(r.timings);

  say("reading " + input);
  CheckOptions check;
  check.feature_angle = options.feature_angle;
  const Surface surface = read_valid_surface(input, &r.surface, check);
  clock.lap("read and validate");

  r.size = options.size > 0 ? options.size : r.surface.box.diagonal() / default_size_divisor;
  if (!(r.size > 0) || !std::isfinite(r.size)) throw Error(ExitCode::usage, "mesh size must be positive");

  // A wall thinner than h has no room for a hexahedron: say where, and what size would let them in.
  {
    const InsideTest::Wall wall = InsideTest(surface).thinnest_wall();
    r.thinnest_wall = wall.thickness / r.size;
    r.thinnest_wall_at = wall.at;
    if (r.thinnest_wall < 1) {
      char text[240];
      std::snprintf(text, sizeof text, "the part is %.2f h thick near (%.6g, %.6g, %.6g): only tetrahedra, pyramids "
                    "and prisms fit there (--size %.3g or less would let hexahedra in)", r.thinnest_wall, wall.at[0],
                    wall.at[1], wall.at[2], wall.thickness / 2);
      say(text);
    }
  }

  // The frame field on a background mesh at the target size, then the points along it (section 3.4), the boundary
  // resampled first.
  FeatureGraph features = detect_features(surface, options.feature_angle);
  SurfaceCrossField cross = solve_cross_field(surface, features);
  clock.lap("features and cross field");
  Surface resampled;
  const Surface* boundary = &surface;
  if (options.resample_surface) {
    say("resampling the boundary");
    ResampleOptions ro;
    ro.size = r.size;
    ro.mode = options.insertion.mode;
    ResampledBoundary b = resample_boundary(surface, features, cross, ro);
    r.boundary = b.resampled ? (b.kept_patches ? "partly resampled" : "resampled") : "kept";
    r.resample_note = b.why_not;
    if (b.resampled) {
      if (b.kept_patches) say("boundary partly resampled: " + b.why_not);
      if (b.min_step < 0.99) say(spacing_note(b));
      resampled = std::move(b.surface);
      boundary = &resampled;
      features = detect_features(resampled, options.feature_angle);
      cross = solve_cross_field(resampled, features);
    } else {
      say("boundary kept as it is: " + b.why_not);
    }
    clock.lap("boundary resampling");
  }
  say("frame field");
  FrameFieldOptions frames = options.frames;
  frames.size = r.size;
  frames.progress = fraction_of(progress, "frame field");
  if (boundary == &resampled) frames.boundary_size = boundary_spacing(resampled, features, r.size);
  InsertedPoints inserted;
  std::map<Point, double> boundary_smoothness;
  {
    const FrameField field = build_frame_field(*boundary, features, cross, frames);
    r.frames = field.stats;
    r.timings.push_back({"background mesh", field.stats.seconds_background});
    r.timings.push_back({"smoothing", field.stats.seconds_smoothing});
    clock.restart();
    const std::string inserting =
        std::string(options.insertion.mode == Insertion::smooth ? "smoothness-ordered" : "frontal") + " point insertion";
    say(inserting);
    InsertionOptions insertion = options.insertion;
    insertion.progress = fraction_of(progress, inserting);
    inserted = insert_points(field, *boundary, insertion);
    for (std::size_t v = 0; v < field.mesh.points.size(); ++v)
      if (field.boundary[v]) boundary_smoothness.emplace(field.mesh.points[v], field.smoothness[v]);
  }  // the background mesh and its frames are not needed past here: freed before TetGen and the recombination
  give_back_freed_memory();
  r.inserted_points = inserted.points.size();
  clock.lap("point insertion");

  say("tetrahedralizing " + std::to_string(boundary->points.size() + inserted.points.size()) + " points");
  if (options.before_tetgen) options.before_tetgen(*boundary, inserted.points);
  TetgenOptions tetgen;
  tetgen.refine = false;  // the points are the method's: no quality refinement that would add more
  tetgen.interior_points = inserted.points;
  TetgenResult tets = tetrahedralize(*boundary, tetgen);
  r.steiner_points = tets.steiner_points;
  give_back_freed_memory();
  clock.lap("tetrahedralize");

  const std::string recombining = "recombining " + std::to_string(tets.mesh.tets.size()) + " tetrahedra";
  say(recombining);
  RecombineOptions recombine_options = options.recombine;
  recombine_options.progress = fraction_of(progress, recombining);
  r.mesh = recombine(tets.mesh, recombine_options, &r.recombination);
  tets.mesh = TetMesh{};
  give_back_freed_memory();  // the recombination's candidates and lists, before the statistics and the writer
  clock.lap("recombine");
  // Labelled before the optimization moves points: labels are found by coordinates, and kept by index after.
  label_points(r, *boundary, boundary_smoothness, inserted);
  r.optimization = optimize_recombined(r.mesh, options.optimize, options.recombine);
  clock.lap("optimization");
  r.stats = compute_stats(r.mesh);
  clock.lap("statistics");
  return r;
}

FieldResult field_file(const std::string& input, const FieldOptions& options, const Progress& progress) {
  auto say = [&](const std::string& s) {
    if (progress) progress(s, -1.0);
  };
  start_tetgen_worker();  // before the program grows (tetrahedralize.hpp)
  FieldResult r;
  Stopwatch clock(r.timings);
  say("reading " + input);
  CheckOptions check;
  check.feature_angle = options.feature_angle;
  r.surface = read_valid_surface(input, &r.report, check);
  clock.lap("read and validate");
  r.features = detect_features(r.surface, options.feature_angle);
  clock.lap("features");
  say("cross field on " + std::to_string(r.surface.points.size()) + " surface vertices");
  r.cross = solve_cross_field(r.surface, r.features);
  clock.lap("cross field");
  say("frame field");
  FrameFieldOptions frames = options.frames;
  frames.progress = fraction_of(progress, "frame field");
  if (!(frames.size > 0)) frames.size = r.report.box.diagonal() / default_size_divisor;
  r.field = build_frame_field(r.surface, r.features, r.cross, frames);
  r.timings.push_back({"background mesh", r.field.stats.seconds_background});
  r.timings.push_back({"smoothing", r.field.stats.seconds_smoothing});
  clock.restart();
  return r;
}

std::string write_field(const FieldResult& r, const std::string& path) {
  const FrameField& f = r.field;
  const std::size_t n = f.frame.size();
  std::vector<PointArray> arrays{{"u", 3, {}}, {"v", 3, {}}, {"w", 3, {}}, {"smoothness", 1, f.smoothness},
                                 {"size", 1, f.size}, {"boundary", 1, {}}};
  for (std::size_t v = 0; v < n; ++v) {
    const auto a = axes(f.frame[v]);
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) arrays[k].values.push_back(a[k][c]);
    arrays[5].values.push_back(f.boundary[v]);
  }
  WriteOptions w;
  w.point_data = std::move(arrays);
  write_mesh(to_mixed_mesh(f.mesh), path, w);

  const std::size_t m = r.surface.points.size();
  std::vector<PointArray> sp{{"cross_d1", 3, {}}, {"cross_d2", 3, {}}, {"normal", 3, {}},
                             {"smoothness", 1, r.cross.smoothness}, {"feature", 1, {}}};
  for (std::size_t v = 0; v < m; ++v) {
    for (int c = 0; c < 3; ++c) sp[0].values.push_back(r.cross.d1[v][c]);
    for (int c = 0; c < 3; ++c) sp[1].values.push_back(r.cross.d2[v][c]);
    for (int c = 0; c < 3; ++c) sp[2].values.push_back(r.cross.normal[v][c]);
    sp[4].values.push_back(r.features.is_corner[v] ? 2 : r.features.on_feature[v] ? 1 : 0);
  }
  std::vector<CellArray> cells{{"patch", {}}};
  for (int p : r.features.patch) cells[0].values.push_back(p);
  std::filesystem::path sfile(path);
  sfile.replace_filename(sfile.stem().string() + "_surface.vtu");
  write_surface(r.surface, sfile.string(), sp, cells);
  return sfile.string();
}

SurfaceRun surface_file(const std::string& input, const ResampleOptions& options) {
  SurfaceRun run;
  Stopwatch clock(run.timings);
  SurfaceReport report;
  const Surface in = read_valid_surface(input, &report);
  clock.lap("read and validate");
  const FeatureGraph f = detect_features(in);
  const SurfaceCrossField c = solve_cross_field(in, f);
  clock.lap("features and cross field");
  run.options = options;
  if (!(run.options.size > 0)) run.options.size = report.box.diagonal() / default_size_divisor;
  run.result = resample_boundary(in, f, c, run.options);
  clock.lap("boundary resampling");
  // Measured either way: when the input is kept, these are the input's (what `hexdom mesh` would use), distances 0.
  run.measures = measure_resampling(in, run.result, run.options.size);
  clock.lap("measures");
  return run;
}

MeshResult recombine_file(const std::string& input, const RecombineOptions& options, const OptimizeOptions& optimize,
                          const Progress& progress) {
  MeshResult r;
  Stopwatch clock(r.timings);
  if (progress) progress("reading " + input, -1.0);
  const TetMesh tets = tet_mesh_of(read_mesh(input), input);
  clock.lap("read");
  const std::string message = "recombining " + std::to_string(tets.tets.size()) + " tetrahedra";
  if (progress) progress(message, -1.0);
  RecombineOptions with_progress = options;
  with_progress.progress = fraction_of(progress, message);
  r.mesh = recombine(tets, with_progress, &r.recombination);
  clock.lap("recombine");
  r.optimization = optimize_recombined(r.mesh, optimize, options);
  clock.lap("optimization");
  r.stats = compute_stats(r.mesh);
  clock.lap("statistics");
  return r;
}

}  // namespace hexdom
