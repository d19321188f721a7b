#include "hexdom/pipeline.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>

#include "hexdom/error.hpp"
#include "hexdom/heap.hpp"
#include "hexdom/inside.hpp"
#include "hexdom/point_insertion.hpp"
#include "hexdom/recombine.hpp"
#include "hexdom/regions.hpp"
#include "hexdom/stats.hpp"
#include "hexdom/tet_mesh.hpp"
#include "hexdom/tetrahedralize.hpp"
#include "pipeline_run.hpp"

namespace hexdom {

BoundaryOutcome boundary_outcome(const ResampledBoundary& b) {
  if (b.remeshed) return b.resampled ? BoundaryOutcome::partly_remeshed : BoundaryOutcome::remeshed;
  if (!b.resampled) return BoundaryOutcome::kept;
  return b.kept_patches ? BoundaryOutcome::partly_resampled : BoundaryOutcome::resampled;
}

namespace {

class Stopwatch {
 public:
  explicit Stopwatch(Timings& log) : log_(log), start_(std::chrono::steady_clock::now()) {}
  void lap(Stage stage) {
    const auto now = std::chrono::steady_clock::now();
    log_.push_back({stage, std::chrono::duration<double>(now - start_).count()});
    start_ = now;
  }
  // For a stage that timed itself: the clock goes on from now.
  void restart() { start_ = std::chrono::steady_clock::now(); }

 private:
  Timings& log_;
  std::chrono::steady_clock::time_point start_;
};

// The surface checked and repaired; a refused one throws with its name.
Surface validated(const Surface& surface, SurfaceReport& report, double feature_angle, const std::string& name) {
  CheckOptions check;
  check.feature_angle = feature_angle;
  return checked_surface(surface, report, check, name);
}

// A CAD model's triangulation replaced by one remeshed isotropically at a share of h and put back on the model,
// when that is a valid solid (frame.step's thin walls cross: its BRepMesh triangles are kept). Measured on
// t20_data.step: 49.8 % of the volume in hexahedra from BRepMesh's triangles, 59.3 % from these.
void even_on_geometry(Surface& surface, FeatureGraph& features, MeshResult& r, const MeshOptions& o) {
  Surface even = remesh_on_geometry(surface, features, defaults::cad_remesh_share * r.size);
  const SurfaceReport report = check_surface(even, {});
  if (!report.valid()) {
    char share[32];
    std::snprintf(share, sizeof share, "%.2g", defaults::cad_remesh_share);
    r.cad_note = std::string("the model's triangulation kept: remeshed at ") + share + " h it is not a valid solid (" +
                 report.refusal + ")";
    return;
  }
  surface = std::move(even);
  features = detect_features(surface, o.feature_angle);
}

// The optimization after a recombination, held to the limits that recombination used.
OptimizeStats optimize_recombined(MixedMesh& mesh, OptimizeOptions optimize, const RecombineOptions& recombined,
                                  const Surface* onto = nullptr) {
  optimize.max_warp_degrees = recombined.max_warp_degrees;
  optimize.min_quality = recombined.min_quality;
  return optimize_mesh(mesh, optimize, onto);
}

// A stage's fractions, passed on with the stage's message.
StageProgress fraction_of(const Progress& progress, const std::string& message) {
  if (!progress) return {};
  return [progress, message](double f) { progress(message, f); };
}

// The frame field's two stages, each on its own line: TetGen's background mesh, then the smoothing sweeps.
void frame_field_progress(const Progress& progress, FrameFieldOptions& frames) {
  if (!progress) return;
  progress("background mesh", -1.0);
  frames.background_progress = fraction_of(progress, "background mesh");
  frames.smoothing_begins = [progress] { progress("frame field smoothing", -1.0); };
  frames.progress = fraction_of(progress, "frame field smoothing");
}

// The global size h (the estimate's, clipped as the size field clips it): one beyond the part's extent is the
// extent, one that would make more cells than asked for is refused before the work starts.
double checked_global_size(const MeshOptions& o, MeshResult& r, const std::string& name) {
  r.estimate = estimate_mesh(r.surface, o);
  const double size = r.estimate.size, asked = global_size(o.size, o.sizing.fraction, r.surface.box);
  if (asked > size) {
    char text[160];
    std::snprintf(text, sizeof text, "size %.6g clipped to the bounding-box diagonal %.6g", asked, size);
    r.size_note = text;
  }
  if (!(r.estimate.cubes <= o.max_cells)) {
    char text[280];
    std::snprintf(text, sizeof text,
                  "size %.6g would make about %.3g cells (volume / h^3; about %.3g GB), more than --max-cells %.3g: "
                  "give a larger --size, or a larger --max-cells",
                  size, r.estimate.cubes, r.estimate.memory_bytes / 1e9, o.max_cells);
    throw Error(ExitCode::usage, name + ": " + text);
  }
  return SizeField(size, o.sizing, r.surface.box, name, nullptr).global();
}

// The size field of a validated surface (the automatic sources measured on it when they are on), and its thinnest
// wall, said when under h: no room for a hexahedron there, and the size that would let them in.
std::unique_ptr<SizeField> size_field_of(const Surface& surface, const FeatureGraph& features, const MeshOptions& o,
                                         MeshResult& r, const std::string& name,
                                         const std::function<void(const std::string&)>& say) {
  checked_global_size(o, r, name);
  const double size = r.estimate.size;
  SurfaceMeasures m;
  m.thickness = InsideTest(surface).wall_thickness();
  const bool automatic = o.sizing.curvature_angle > 0 || o.sizing.cells_across > 0;
  if (automatic) m.points = surface.points;
  // The curvature source on the model's own surfaces where there is one (the triangulation's chords otherwise).
  if (o.sizing.curvature_angle > 0) m.curvature = model_curvature(surface, features);
  if (o.sizing.cells_across > 0) m.narrow = narrow_face_widths(surface, features, o.sizing.gradation);
  auto sizes = std::make_unique<SizeField>(size, o.sizing, r.surface.box, name, automatic ? &m : nullptr);
  r.size = sizes->global();
  const auto thinnest = std::min_element(m.thickness.begin(), m.thickness.end());
  if (thinnest == m.thickness.end() || !std::isfinite(*thinnest)) return sizes;
  const Point at = surface.points[static_cast<std::size_t>(thinnest - m.thickness.begin())];
  r.thinnest_wall = *thinnest / r.size;
  r.thinnest_wall_at = at;
  r.thinnest_wall_cells = *thinnest / sizes->at(at, true);
  if (r.thinnest_wall < 1) {
    char text[240];
    std::snprintf(text, sizeof text,
                  "the part is %.2f h thick near (%.6g, %.6g, %.6g): only tetrahedra, pyramids "
                  "and prisms fit there (--size %.3g or less would let hexahedra in)",
                  r.thinnest_wall, at[0], at[1], at[2], *thinnest / 2);
    say(text);
  }
  return sizes;
}

// The size field as the background meshes' nodes have it (every solid's): the range and, per source, the share of the
// nodes it sets.
struct SizeSummary {
  double min = HUGE_VAL, max = 0, sum = 0;
  std::size_t nodes = 0;
  std::array<std::size_t, size_source_count> by_source{};
  void add(const FrameField& field, const SizeField& sizes) {
    for (std::size_t v = 0; v < field.size.size(); ++v) {
      min = std::min(min, field.size[v]), max = std::max(max, field.size[v]), sum += field.size[v];
      by_source[static_cast<int>(sizes.source(field.mesh.points[v], field.boundary[v]))]++;
    }
    nodes += field.size.size();
  }
  void write(MeshResult& r) const {
    if (nodes == 0) return;
    r.size_min = min, r.size_max = max, r.size_mean = sum / static_cast<double>(nodes);
    for (int k = 0; k < size_source_count; ++k)
      r.size_share[k] = static_cast<double>(by_source[k]) / static_cast<double>(nodes);
  }
};

// What one solid's volume is built from: its closed boundary, with its features and cross field; and the surface of
// every solid it was taken from (whose patches say which faces solids share).
struct SolidInputs {
  const Surface& whole;
  const Surface& boundary;
  const FeatureGraph& features;
  const SurfaceCrossField& cross;
};

// One solid's tets: the frame field on a background mesh at the target size, the points along it (section 3.4), TetGen
// on them and the boundary. The points are added to `inserted`, the boundary nodes' smoothness to
// `boundary_smoothness`, the frame field's figures to r.frames.
TetgenResult solid_tets(const SolidInputs& solid, bool resampled, const SizeField& field_sizes,
                        const MeshOptions& options, MeshResult& r, const Progress& progress, Stopwatch& clock,
                        InsertedPoints& inserted, std::map<Point, double>& boundary_smoothness, SizeSummary& sizes) {
  auto say = [&](const std::string& s) {
    if (progress) progress(s, -1.0);
  };
  const Surface& boundary = solid.boundary;
  FrameFieldOptions frames = options.frames;
  frames.size = r.size;
  if (!field_sizes.uniform())
    frames.size_at = [&field_sizes](const Point& p, bool on_boundary) { return field_sizes.at(p, on_boundary); };
  frames.gradation = field_sizes.gradation();
  // The volume points follow the boundary where it is finer than h or than the size field asks (remeshed finer
  // where a wall is thin, an input kept with its own triangles): a lattice coarser than the triangles beside it
  // leaves TetGen only slivers between them.
  std::vector<double> spacing = resampled ? boundary_spacing(boundary, solid.features, r.size)
                                          : std::vector<double>(boundary.points.size(), r.size);
  follow_fine_edges(boundary, r.size, spacing);
  if (const double finest = *std::min_element(spacing.begin(), spacing.end()); finest < r.size) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "volume points at the boundary's spacing where it is finer than h (down to %.2g h)", finest / r.size);
    say(text);
  }
  if (resampled || std::any_of(spacing.begin(), spacing.end(), [&](double s) { return s < r.size; }))
    frames.boundary_size = std::move(spacing);
  InsertedPoints own;
  {
    frame_field_progress(progress, frames);
    const FrameField field = build_frame_field(boundary, solid.features, solid.cross, frames);
    // Several solids: the counts are all of theirs, the rest the last one's.
    const std::size_t nodes = r.frames.nodes, boundary_nodes = r.frames.boundary_nodes;
    r.frames = field.stats;
    r.frames.nodes += nodes, r.frames.boundary_nodes += boundary_nodes;
    sizes.add(field, field_sizes);
    r.timings.push_back({Stage::background_mesh, field.stats.seconds_background});
    r.timings.push_back({Stage::smoothing, field.stats.seconds_smoothing});
    clock.restart();
    const std::string inserting =
        std::string(options.insertion.mode == Insertion::smooth ? "smoothness-ordered" : "frontal") +
        " point insertion";
    say(inserting);
    InsertionOptions insertion = options.insertion;
    insertion.progress = fraction_of(progress, inserting);
    own = insert_points(field, boundary, insertion);
    for (std::size_t v = 0; v < field.mesh.points.size(); ++v)
      if (field.boundary[v]) boundary_smoothness.emplace(field.mesh.points[v], field.smoothness[v]);
  }  // the background mesh and its frames are not needed past here: freed before TetGen and the recombination
  give_back_freed_memory();
  clock.lap(Stage::point_insertion);

  const std::string tetrahedralizing =
      "tetrahedralizing " + std::to_string(boundary.points.size() + own.points.size()) + " points";
  say(tetrahedralizing);
  if (options.before_tetgen) options.before_tetgen(boundary, own.points);
  TetgenOptions tetgen;
  tetgen.refine = false;  // the points are the method's: no quality refinement that would add more
  tetgen.interior_points = own.points;
  tetgen.progress = fraction_of(progress, tetrahedralizing);
  for (int p : boundary.patch)  // the faces solids share stay as the other solid has them
    if (shared_patch(solid.whole, p)) {
      if (tetgen.kept_patches.size() <= static_cast<std::size_t>(p)) tetgen.kept_patches.resize(p + 1, 0);
      tetgen.kept_patches[p] = 1;
    }
  std::size_t dropped = 0;
  TetgenResult tets = tetrahedralize_near_boundary_dropped(boundary, tetgen, r.size, &dropped);
  if (dropped > 0)
    say("TetGen failed on the points; tetrahedralized again without the " + std::to_string(dropped) +
        " nearest the boundary");
  clock.lap(Stage::tetrahedralize);
  inserted.points.insert(inserted.points.end(), own.points.begin(), own.points.end());
  inserted.smoothness.insert(inserted.smoothness.end(), own.smoothness.begin(), own.smoothness.end());
  inserted.popped += own.popped, inserted.outside += own.outside;
  inserted.near_boundary += own.near_boundary, inserted.too_close += own.too_close;
  return tets;
}

// Stages that ran once per solid summed into one entry each, where each first ran.
void merge_stage_times(Timings& timings) {
  Timings merged;
  for (const StageTime& t : timings) {
    const auto it = std::find_if(merged.begin(), merged.end(), [&](const StageTime& m) { return m.stage == t.stage; });
    if (it == merged.end())
      merged.push_back(t);
    else
      it->seconds += t.seconds;
  }
  timings = std::move(merged);
}

// Every solid's tets in one mesh, each tet in its solid's region (one solid, but for a CAD model whose solids share
// faces: each filled inside its own closed surface in turn), the points inserted and the boundary nodes' smoothness.
struct VolumeTets {
  TetMesh tets;
  InsertedPoints inserted;
  std::map<Point, double> boundary_smoothness;
  std::map<std::array<int, 3>, int> shared_triangles;  // of the faces solids share, inside the mesh
};
VolumeTets every_solid_tets(const SolidInputs& all, bool resampled, const SizeField& field_sizes,
                            const MeshOptions& options, MeshResult& r, const Progress& progress, Stopwatch& clock) {
  VolumeTets v;
  SizeSummary sizes;
  const int regions = region_count(all.whole);
  for (int region = 0; region < regions; ++region) {
    TetgenResult tets;
    if (regions == 1) {
      tets = solid_tets(all, resampled, field_sizes, options, r, progress, clock, v.inserted, v.boundary_smoothness,
                        sizes);
    } else {
      const Surface own = region_surface(all.whole, region);
      const FeatureGraph own_features = detect_features(own, options.feature_angle);
      const SurfaceCrossField own_cross = solve_cross_field(own, own_features);
      tets = solid_tets({all.whole, own, own_features, own_cross}, resampled, field_sizes, options, r, progress, clock,
                        v.inserted, v.boundary_smoothness, sizes);
    }
    r.steiner_points += tets.steiner_points;
    if (regions == 1)
      v.tets = std::move(tets.mesh);
    else
      append_region(v.tets, tets.mesh, region);
    give_back_freed_memory();
  }
  if (regions > 1) v.shared_triangles = drop_shared_faces(all.whole, v.tets), merge_stage_times(r.timings);
  sizes.write(r);
  r.inserted_points = v.inserted.points.size();
  return v;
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

// The points the optimization removed (collapsed edges) dropped from the labels and the shared faces' keys too.
void follow_point_map(const std::vector<int>& map, MeshResult& r, std::map<std::array<int, 3>, int>& shared) {
  if (map.empty()) return;
  for (std::vector<double>* label : {&r.point_order, &r.point_smoothness}) {
    std::vector<double> kept(r.mesh.points.size());
    for (std::size_t v = 0; v < map.size(); ++v)
      if (map[v] >= 0) kept[static_cast<std::size_t>(map[v])] = (*label)[v];
    *label = std::move(kept);
  }
  std::map<std::array<int, 3>, int> renumbered;
  for (const auto& [key, patch] : shared) {
    std::array<int, 3> k{map[key[0]], map[key[1]], map[key[2]]};
    std::sort(k.begin(), k.end());
    renumbered.emplace(k, patch);
  }
  shared = std::move(renumbered);
}

}  // namespace

MeshEstimate estimate_mesh(const SurfaceReport& surface, const MeshOptions& o) {
  MeshEstimate e;
  e.size = std::min(global_size(o.size, o.sizing.fraction, surface.box), surface.box.diagonal());
  e.cubes = surface.volume / (e.size * e.size * e.size);
  e.cells = defaults::estimate_cells_per_cube * e.cubes +
            defaults::estimate_cells_per_triangle * static_cast<double>(surface.triangles);
  e.memory_bytes = defaults::estimate_base_bytes + (surface.cad.format.empty() ? 0 : defaults::estimate_cad_bytes) +
                   defaults::estimate_bytes_per_cell * e.cells;
  return e;
}

namespace {

// A mesh about to be given as a result: one a solver takes, or Error(meshing_failed) saying why not.
void require_solver_ready(const MeshStats& s, const RecombineOptions& o) {
  const std::string why = mesh_defects(s, o.conformity == Conformity::conforming);
  if (!why.empty()) throw Error(ExitCode::meshing_failed, "the mesh made is not one a solver takes (" + why + ")");
}

// A boundary remeshed whole at a size finer than h, to keep its volume or its thin parts, meets the volume's points
// at h in tetrahedra. With --size-from-boundary on, and the part holding at most so many cubes of that size, the
// volume is meshed at it instead, on that same boundary: the size field again at the finer size, and a note saying
// so. Null when the part stays at h.
std::unique_ptr<SizeField> at_boundary_size(const Surface& surface, const FeatureGraph& features, Surface& boundary,
                                            const ResampleOptions& resampled, const MeshOptions& options, MeshResult& r,
                                            const std::string& name,
                                            const std::function<void(const std::string&)>& say) {
  const double finer = size_from_boundary(options.sizing, r.size, r.estimate.cubes, r.boundary_size);
  if (!(finer > 0)) return nullptr;
  // The boundary was held within the resampling's deviation of h; at the finer size it is held to that of the finer
  // where it can be (a tighter target costs femur its finer mesh: its spikes' cells come out poorer than at h).
  const int rounds =
      fit_remeshing(boundary, surface, features.patch, finer, resampled.max_deviation, resampled.max_volume_change);
  char text[300];
  std::snprintf(text, sizeof text,
                "the part meshed at h = %.6g, the size its boundary was remeshed at%s (at h = %.6g the volume's "
                "points would meet it in tetrahedra; --size-from-boundary off keeps h)",
                finer, rounds == 0 ? "" : ", finer where it strayed from the input", r.size);
  MeshOptions at_finer = options;
  at_finer.size = finer;
  std::unique_ptr<SizeField> sizes = size_field_of(surface, features, at_finer, r, name, say);
  r.size_note = r.size_note.empty() ? text : r.size_note + "; " + text;
  r.at_boundary_size = true;
  return sizes;
}

}  // namespace

namespace internal {

MeshResult run_mesh(const Surface& input, const MeshOptions& options, const Progress& progress,
                    const std::string& name) {
  auto say = [&](const std::string& s) {
    if (progress) progress(s, -1.0);
  };
  start_tetgen_worker();  // before the program grows (tetrahedralize.hpp)
  MeshResult r;
  Stopwatch clock(r.timings);

  say("validating " + name);
  Surface surface = validated(input, r.surface, options.feature_angle, name);
  clock.lap(Stage::validate);
  FeatureGraph features = detect_features(surface, options.feature_angle);
  // Several solids: the sizes from the part's outer surface (walls, curvature), and the model's triangulation
  // resampled as it is (the isotropic remeshing takes one closed surface).
  const bool solids = region_count(surface) > 1;
  const Surface outer = solids ? region_surface(surface, -1) : Surface{};
  // A CAD model's triangulation is remeshed at a share of h before its sizes are measured: the surface sources are
  // read at the nearest vertex, and BRepMesh's strips along a cylinder have none but at its ends (t20_data.step's
  // bore took its chamfers' narrow-face size all along).
  if (surface.exact && options.boundary != BoundaryMode::keep && !solids) {
    r.size = checked_global_size(options, r, name);
    even_on_geometry(surface, features, r, options);
  }
  std::unique_ptr<SizeField> sizes =
      solids ? size_field_of(outer, detect_features(outer, options.feature_angle), options, r, name, say)
             : size_field_of(surface, features, options, r, name, say);
  clock.lap(Stage::size_field);  // with the features, which the curvature source needs
  // The stages number the boundary by feature patch; the optimization and the output by the input's groups (a CAD
  // model's faces), the output merged as asked.
  GroupNames patch_names = surface.patch_names;
  const std::vector<int> group_of = patch_groups(surface, features);
  const std::vector<int> merged_of = merge_groups(group_of, options.groups, patch_names);
  if (solids) surface.patch_solids = renumbered_sides(surface, features.patch);
  surface.patch = features.patch;
  const std::function<double(const Point&)> size_at = sizes->uniform()
                                                          ? std::function<double(const Point&)>{}
                                                          : [&sizes](const Point& p) { return sizes->at(p, true); };

  // The frame field on a background mesh at the target size, then the points along it (section 3.4), the boundary
  // resampled first.
  SurfaceCrossField cross = solve_cross_field(surface, features);
  clock.lap(Stage::cross_field);
  Surface resampled;
  const Surface* boundary = &surface;
  if (options.boundary != BoundaryMode::keep) {
    say("resampling the boundary");
    ResampleOptions ro;
    ro.size = r.size;
    ro.mode = options.insertion.mode;
    ro.seed = options.insertion.seed;
    ro.size_at = size_at;
    ro.remesh_kept = options.boundary == BoundaryMode::remesh;
    ro.face_uv = options.face_uv;
    if (surface.exact && options.face_uv)
      for (int p : surface.patch) ro.model_face.push_back(group_of[static_cast<std::size_t>(p)]);
    ResampledBoundary b = resample_boundary(surface, features, cross, ro);
    r.boundary = boundary_outcome(b);
    r.resample_note = b.why_not;
    if (r.boundary == BoundaryOutcome::remeshed) r.boundary_size = b.remesh_size;
    if (b.resampled || b.remeshed) {
      if (b.kept_patches) say(std::string("boundary ") + boundary_outcome_name(r.boundary) + ": " + b.why_not);
      if (b.min_step < 0.99) say(spacing_note(b));
      if (b.caps_opened + b.needles_collapsed > 0)
        say("boundary slivers: " + std::to_string(b.needles_collapsed) + " needles collapsed, " +
            std::to_string(b.caps_opened) + " caps flipped open");
      if (!solids)
        if (std::unique_ptr<SizeField> finer =
                at_boundary_size(surface, features, b.surface, ro, options, r, name, say))
          sizes = std::move(finer);
      resampled = std::move(b.surface);
      if (surface.exact) r.snap_before = snap_to_geometry(resampled, *surface.exact, group_of);
      boundary = &resampled;
      features = detect_features(resampled, options.feature_angle);
      cross = solve_cross_field(resampled, features);
    } else {
      say("boundary kept as it is: " + b.why_not);
    }
    clock.lap(Stage::boundary_resampling);
  }
  const SizeField& field_sizes = *sizes;
  VolumeTets volume = every_solid_tets({*boundary, *boundary, features, cross}, boundary == &resampled, field_sizes,
                                       options, r, progress, clock);
  TetMesh& all_tets = volume.tets;
  const InsertedPoints& inserted = volume.inserted;
  const std::map<Point, double>& boundary_smoothness = volume.boundary_smoothness;

  const std::string recombining = "recombining " + std::to_string(all_tets.tets.size()) + " tetrahedra";
  say(recombining);
  RecombineOptions recombine_options = options.recombine;
  recombine_options.progress = fraction_of(progress, recombining);
  r.mesh = recombine(all_tets, recombine_options, &r.recombination);
  for (BoundaryFace& f : r.mesh.boundary) f.patch = group_of[static_cast<std::size_t>(f.patch)];
  all_tets = TetMesh{};
  give_back_freed_memory();  // the recombination's candidates and lists, before the statistics and the writer
  clock.lap(Stage::recombine);
  // Labelled before the optimization moves points: labels are found by coordinates, and kept by index after.
  label_points(r, *boundary, boundary_smoothness, inserted);
  OptimizeOptions optimize = options.optimize;
  optimize.size = r.size;
  optimize.feature_angle = options.feature_angle;
  r.optimization = optimize_recombined(r.mesh, optimize, options.recombine, solids ? &outer : &surface);
  follow_point_map(r.optimization.point_map, r, volume.shared_triangles);
  if (surface.exact) r.snap = snap_to_geometry(r.mesh, *surface.exact);
  // The faces two solids share, a group each as every other CAD face (after the moves: their vertices stay).
  for (BoundaryFace f : faces_between_solids(r.mesh, volume.shared_triangles)) {
    f.patch = group_of[static_cast<std::size_t>(f.patch)];
    r.mesh.boundary.push_back(f);
  }
  clock.lap(Stage::optimization);
  std::map<int, int> merged;
  for (std::size_t p = 0; p < group_of.size(); ++p) merged[group_of[p]] = merged_of[p];
  for (BoundaryFace& f : r.mesh.boundary) f.patch = merged.at(f.patch);
  r.mesh.patch_names = std::move(patch_names);
  r.mesh.region_names = surface.region_names;
  r.stats = compute_stats(r.mesh);
  clock.lap(Stage::statistics);
  require_solver_ready(r.stats, options.recombine);
  return r;
}

}  // namespace internal

FieldResult field(const Surface& input, const FieldOptions& options, const Progress& progress,
                  const std::string& name) {
  auto say = [&](const std::string& s) {
    if (progress) progress(s, -1.0);
  };
  start_tetgen_worker();  // before the program grows (tetrahedralize.hpp)
  FieldResult r;
  Stopwatch clock(r.timings);
  say("validating " + name);
  r.surface = validated(input, r.report, options.feature_angle, name);
  clock.lap(Stage::validate);
  r.features = detect_features(r.surface, options.feature_angle);
  clock.lap(Stage::features);
  say("cross field on " + std::to_string(r.surface.points.size()) + " surface vertices");
  r.cross = solve_cross_field(r.surface, r.features);
  clock.lap(Stage::cross_field);
  FrameFieldOptions frames = options.frames;
  frame_field_progress(progress, frames);
  frames.size = global_size(frames.size, options.size_fraction, r.report.box);
  r.field = build_frame_field(r.surface, r.features, r.cross, frames);
  r.timings.push_back({Stage::background_mesh, r.field.stats.seconds_background});
  r.timings.push_back({Stage::smoothing, r.field.stats.seconds_smoothing});
  clock.restart();
  return r;
}

SurfaceResult resample(const Surface& input, const SurfaceOptions& options, const std::string& name) {
  SurfaceResult run;
  Stopwatch clock(run.timings);
  SurfaceReport report;
  const Surface in = validated(input, report, options.feature_angle, name);
  clock.lap(Stage::validate);
  const FeatureGraph f = detect_features(in, options.feature_angle);
  const SurfaceCrossField c = solve_cross_field(in, f);
  clock.lap(Stage::features_and_cross_field);
  run.options = options.resample;
  run.options.size = global_size(run.options.size, options.size_fraction, report.box);
  if (in.exact && run.options.face_uv) run.options.model_face = in.patch;
  run.result = resample_boundary(in, f, c, run.options);
  clock.lap(Stage::boundary_resampling);
  // Measured either way: when the input is kept, these are the input's (what `hexdom mesh` would use), distances 0.
  run.measures = measure_resampling(in, run.result, run.options.size);
  clock.lap(Stage::measures);
  return run;
}

RecombineResult recombine_tets(const TetMesh& tets, const RecombineRunOptions& options, const Progress& progress) {
  RecombineResult r;
  Stopwatch clock(r.timings);
  const std::string message = "recombining " + std::to_string(tets.tets.size()) + " tetrahedra";
  if (progress) progress(message, -1.0);
  RecombineOptions with_progress = options.recombine;
  with_progress.progress = fraction_of(progress, message);
  r.mesh = recombine(tets, with_progress, &r.recombination);
  clock.lap(Stage::recombine);
  r.optimization = optimize_recombined(r.mesh, options.optimize, options.recombine);
  clock.lap(Stage::optimization);
  r.stats = compute_stats(r.mesh);
  clock.lap(Stage::statistics);
  require_solver_ready(r.stats, options.recombine);
  return r;
}

}  // namespace hexdom
