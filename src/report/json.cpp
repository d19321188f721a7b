// The JSON reports (schemas in docs/report-schema.md) and the comparison table.
#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hexdom/quality.hpp"
#include "hexdom/report.hpp"
#include "report/internal.hpp"

namespace hexdom {

namespace {

using report_detail::format;
using report_detail::frame_init_name;
using report_detail::insertion_name;
using report_detail::render_table;

using nlohmann::ordered_json;

ordered_json box_json(const BoundingBox& b) {
  return {{"min", {b.min[0], b.min[1], b.min[2]}}, {"max", {b.max[0], b.max[1], b.max[2]}}};
}

ordered_json stats_json(const MeshStats& s) {
  ordered_json j;
  j["vertices"] = s.vertices;
  j["cells"] = s.cells;
  ordered_json types = ordered_json::object();
  for (int t = 0; t < cell_type_count; ++t) {
    const CellTypeStats& c = s.by_type[t];
    types[std::string(cell_type_name(static_cast<CellType>(t)))] = {{"count", c.count},
                                                                    {"volume", c.volume},
                                                                    {"min_quality", c.min_quality},
                                                                    {"mean_quality", c.mean_quality},
                                                                    {"inverted", c.inverted},
                                                                    {"quality_histogram", c.quality_bins}};
  }
  j["cells_by_type"] = types;
  j["volume"] = s.volume;
  j["hex_ratio"] = {{"number", s.hex_ratio_number}, {"volume", s.hex_ratio_volume}};
  j["boundary"] = {
      {"triangles", s.boundary_triangles}, {"quads", s.boundary_quads}, {"enclosed_volume", s.boundary_volume}};
  j["conformity"] = {{"conforming", s.conforming()},
                     {"interior_faces", s.interior_faces},
                     {"non_manifold_faces", s.non_manifold_faces},
                     {"hanging_quads", s.hanging_quads}};
  j["validity"] = {
      {"valid", s.valid()}, {"inverted_cells", s.inverted_cells}, {"zero_volume_cells", s.zero_volume_cells}};
  j["cells_below_0_1"] = s.cells_below_0_1();
  return j;
}

ordered_json timings_json(const Timings& timings) {
  ordered_json j = ordered_json::object();
  for (const auto& t : timings) {
    std::string key = stage_name(t.stage);  // snake_case, as every other key
    std::replace(key.begin(), key.end(), ' ', '_');
    j[key] = t.seconds;
  }
  return j;
}

// The closing fields of every report with timings: per stage, their total and the peak memory; then the text.
std::string with_timings(ordered_json& j, const Timings& timings) {
  j["timings"] = timings_json(timings);
  j["total_seconds"] = total_seconds(timings);
  j["peak_memory_bytes"] = peak_memory();
  return j.dump(2);
}

ordered_json estimate_json(const MeshEstimate& e) {
  return {{"size", e.size}, {"cubes", e.cubes}, {"cells", e.cells}, {"memory_bytes", e.memory_bytes}};
}

double seconds_per_sweep(const MeshResult& r) {
  return r.frames.sweeps ? seconds_of(r.timings, Stage::smoothing) / r.frames.sweeps : 0.0;
}

ordered_json recombination_json(const RecombineStats& rs) {
  return ordered_json{{"hex_candidates", rs.hex_candidates},
                      {"prism_candidates", rs.prism_candidates},
                      {"conflicting_candidates", rs.conflicting_candidates},
                      {"greedy_hexes", rs.greedy_hexes},
                      {"hexes_from_local_search", rs.hexes_from_local_search},
                      {"hexes_from_iterated_search", rs.hexes_from_iterated_search},
                      {"given_back", rs.dropped_for_conformity},
                      {"closing_pyramids", rs.closing_pyramids},
                      {"closing_vertex_stars", rs.closing_vertex_stars},
                      {"closing_stars", rs.closing_stars},
                      {"remeshed_cavities", rs.remeshed_cavities},
                      {"boundary_pyramids", rs.boundary_pyramids},
                      {"octahedron_pyramids", rs.octahedron_pyramids}};
}

ordered_json optimization_json(const OptimizeStats& os) {
  return ordered_json{{"vertices", os.vertices},
                      {"moved", os.moved},
                      {"flips", os.flips},
                      {"peeled", os.peeled},
                      {"collapsed", os.collapsed},
                      {"pyramids_split", os.pyramids_split},
                      {"worst_before", os.worst_before},
                      {"worst_after", os.worst_after}};
}

// The recombination's and the optimization's options, as `mesh` and `recombine` were given them.
ordered_json recombine_options_json(const RecombineOptions& r, const OptimizeOptions& o) {
  constexpr const char* levels[] = {"hex", "hex-prism", "hex-prism-pyramid"};
  constexpr const char* weights[] = {"quality", "count", "volume"};
  return {{"level", levels[static_cast<int>(r.level)]},
          {"weight", weights[static_cast<int>(r.weight)]},
          {"min_quality", r.min_quality},
          {"max_warp_degrees", r.max_warp_degrees},
          {"conformity", r.conformity == Conformity::conforming ? "conforming" : "none"},
          {"local_search_passes", r.local_search_passes},
          {"iterated_search_rounds", r.iterated_search_rounds},
          {"reselections", r.reselections},
          {"closing_quality", r.closing_quality},
          {"optimize_sweeps", o.sweeps}};
}

// A CAD input's model: format, unit, counts, healing, volume; null for a triangulated input.
ordered_json cad_json(const CadInfo& c) {
  if (c.format.empty()) return nullptr;
  return {{"format", c.format},     {"unit", c.unit},       {"solids", c.solids},
          {"shells", c.shells},     {"faces", c.faces},     {"edges", c.edges},
          {"vertices", c.vertices}, {"healing", c.healing}, {"volume", c.volume}};
}

// The boundary and volume groups as written: id (a .msh physical tag is id + 1), name, how many faces or cells (and
// the cells' volume, a solid's own when the part has several).
ordered_json groups_json(const MixedMesh& mesh) {
  std::map<int, std::size_t> faces, cells;
  std::map<int, double> cell_volume_of;
  for (const BoundaryFace& f : mesh.boundary) faces[f.patch]++;
  for (const Cell& c : mesh.cells) cells[c.region]++, cell_volume_of[c.region] += cell_volume(mesh, c);
  ordered_json boundary = ordered_json::array(), volume = ordered_json::array();
  for (const auto& [id, n] : faces)
    boundary.push_back({{"id", id}, {"name", group_name(mesh.patch_names, id, "boundary")}, {"faces", n}});
  for (const auto& [id, n] : cells)
    volume.push_back({{"id", id},
                      {"name", group_name(mesh.region_names, id, "region")},
                      {"cells", n},
                      {"volume", cell_volume_of[id]}});
  return {{"boundary", boundary}, {"volume", volume}};
}

// What every report starts with: which report, its schema's version, hexdom's version, the libraries it was built
// with, the input.
ordered_json head(const char* schema, const std::string& input) {
  ordered_json j;
  j["schema"] = schema;
  j["schema_version"] = report_schema_version;
  j["hexdom_version"] = HEXDOM_VERSION;
  j["built_with"] = built_with();
  j["input"] = input;
  return j;
}

}  // namespace

std::string built_with() { return HEXDOM_BUILT_WITH; }

std::size_t peak_memory() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<std::size_t>(ru.ru_maxrss) * 1024;
}

std::string to_json(const MeshResult& r, const std::string& input, const MeshOptions& o) {
  ordered_json j = head("hexdom.mesh", input);
  j["options"] = {{"size", r.size},
                  {"size_min", o.sizing.size_min},
                  {"size_max", o.sizing.size_max},
                  {"size_field", !o.sizing.user.points.empty()},
                  {"insertion", insertion_name(o.insertion.mode)},
                  {"exclusion", exclusion_of(o.insertion)},
                  {"smooth_iterations", o.frames.iterations},
                  {"seed", o.insertion.seed},
                  {"frame_init", frame_init_name(o.frames.init)},
                  {"surface", o.boundary == BoundaryMode::resample ? "resample"
                              : o.boundary == BoundaryMode::remesh ? "remesh"
                                                                   : "keep"},
                  {"face_uv", o.face_uv},
                  {"feature_angle", o.feature_angle},
                  {"gradation", o.sizing.gradation},
                  {"curvature_angle", o.sizing.curvature_angle},
                  {"cells_across", o.sizing.cells_across},
                  {"size_from_boundary", o.sizing.from_boundary},
                  {"min_cubes", o.sizing.min_cubes}};
  j["options"].update(recombine_options_json(o.recombine, o.optimize));
  ordered_json merges = ordered_json::array();
  for (const GroupMerge& m : o.groups) merges.push_back({{"name", m.name}, {"ids", m.ids}});
  j["options"]["groups"] = merges;
  j["estimate"] = estimate_json(r.estimate);
  j["stats"] = stats_json(r.stats);
  j["groups"] = groups_json(r.mesh);
  j["cad"] = cad_json(r.surface.cad);
  if (!r.surface.cad.format.empty()) {
    j["cad"]["note"] = r.cad_note;
    j["cad"]["boundary_largest_move"] = r.snap_before;
    j["cad"]["snap"] = {{"moved", r.snap.moved},
                        {"refused", r.snap.refused},
                        {"largest_move", r.snap.largest_move},
                        {"largest_left", r.snap.largest_left}};
  }
  // Quality histograms: ten bins of the scaled Jacobian over [0, 1] per cell type (inverted cells in bin 0).
  ordered_json hist = ordered_json::object();
  for (int t = 0; t < cell_type_count; ++t)
    hist[std::string(cell_type_name(static_cast<CellType>(t)))] = r.stats.by_type[t].quality_bins;
  j["quality_histograms"] = hist;
  ordered_json shares = ordered_json::object();
  for (int k = 0; k < size_source_count; ++k) shares[size_source_name(static_cast<SizeSource>(k))] = r.size_share[k];
  j["size_field"] = {{"global", r.size},
                     {"min", r.size_min},
                     {"mean", r.size_mean},
                     {"max", r.size_max},
                     {"source_share", shares},
                     {"gradation", o.sizing.gradation},
                     {"curvature_angle", o.sizing.curvature_angle},
                     {"cells_across", o.sizing.cells_across},
                     {"at_boundary_size", r.at_boundary_size},
                     {"note", r.size_note}};
  j["points"] = {{"inserted", r.inserted_points}, {"steiner", r.steiner_points}};
  j["boundary"] = {
      {"resampling", boundary_outcome_name(r.boundary)},
      {"note", r.resample_note},
      {"input_volume", r.surface.volume},
      {"volume_change", r.surface.volume != 0 ? r.stats.volume / r.surface.volume - 1 : 0.0},
      {"thinnest_wall_h", std::isfinite(r.thinnest_wall) ? nlohmann::json(r.thinnest_wall) : nlohmann::json()},
      {"thinnest_wall_cells_across",
       std::isfinite(r.thinnest_wall_cells) ? nlohmann::json(r.thinnest_wall_cells) : nlohmann::json()}};
  j["frame_field"] = {{"nodes", r.frames.nodes},
                      {"sweeps", r.frames.sweeps},
                      {"energy_before", r.frames.energy_before},
                      {"energy_after", r.frames.energy_after},
                      {"smoothness_mean", r.frames.smoothness_mean}};
  j["recombination"] = recombination_json(r.recombination);
  j["optimization"] = optimization_json(r.optimization);
  return with_timings(j, r.timings);
}

std::string to_json(const FieldResult& r, const std::string& input, const FieldOptions& o) {
  const FrameFieldStats& s = r.field.stats;
  ordered_json j = head("hexdom.field", input);
  j["options"] = {{"size", r.field.size.empty() ? 0.0 : r.field.size[0]},
                  {"smooth_iterations", o.frames.iterations},
                  {"estimator", o.frames.estimator == SmoothnessEstimator::paper ? "paper" : "minimal-rotation"},
                  {"frame_init", frame_init_name(o.frames.init)},
                  {"feature_angle", o.feature_angle}};
  j["surface"] = {{"vertices", r.surface.points.size()},
                  {"triangles", r.surface.triangles.size()},
                  {"sharp_edges", r.features.edges.size()},
                  {"curves", r.features.curves.size()},
                  {"corners", r.features.corners.size()},
                  {"patches", r.features.patch_count},
                  {"unconstrained_components", r.cross.unconstrained_components}};
  // Smoothness histogram: ten bins over [0, 1].
  std::array<std::size_t, 10> bins{};
  for (double v : r.field.smoothness) bins[std::clamp(static_cast<int>(v * 10), 0, 9)]++;
  j["frame_field"] = {{"nodes", s.nodes},
                      {"boundary_nodes", s.boundary_nodes},
                      {"colours", s.colours},
                      {"sweeps", s.sweeps},
                      {"visited", s.sweeps && s.nodes ? static_cast<double>(s.visits) / (s.sweeps * s.nodes) : 0.0},
                      {"last_max_rotation", s.last_max_rotation},
                      {"energy_before", s.energy_before},
                      {"energy_after", s.energy_after},
                      {"smoothness_min", s.smoothness_min},
                      {"smoothness_mean", s.smoothness_mean},
                      {"smoothness_histogram", bins},
                      {"seconds_per_sweep", s.sweeps ? s.seconds_smoothing / s.sweeps : 0.0}};
  return with_timings(j, r.timings);
}

std::string to_json(const SurfaceResult& run, const std::string& input) {
  const ResampledBoundary& r = run.result;
  ordered_json j = head("hexdom.surface", input);
  j["options"] = {{"size", run.options.size},
                  {"insertion", insertion_name(run.options.mode)},
                  {"exclusion", run.options.exclusion},
                  {"max_volume_change", run.options.max_volume_change},
                  {"max_deviation_h", run.options.max_deviation}};
  j["resampled"] = r.resampled;
  if (!r.why_not.empty()) j["why_not"] = r.why_not;
  j["kept_patches"] = r.kept_patches;
  j["kept_area"] = r.kept_area;
  j["remeshed"] = r.remeshed;
  if (r.remeshed) j["remesh_size"] = r.remesh_size;
  j["min_step_h"] = r.min_step;
  j["added_input_vertices"] = r.added_input_vertices;
  j["points"] = {{"curves", r.curve_points}, {"patches", r.patch_points}, {"seams", r.seams}};
  j["triangles"] = r.surface.triangles.size();
  j["genus"] = run.measures.genus;
  j["min_angle_degrees"] = run.measures.min_angle;
  j["distance"] = {{"input_to_new_h", run.measures.input_to_new}, {"new_to_input_h", run.measures.new_to_input}};
  j["quad_pairing"] = {{"resampled", run.measures.pairing}, {"input", run.measures.input_pairing}};
  return with_timings(j, run.timings);
}

std::string comparison_table(const std::vector<ComparisonRow>& rows, TableFormat f) {
  if (f == TableFormat::json) {
    ordered_json j = ordered_json::array();
    for (const auto& row : rows)
      j.push_back(nlohmann::ordered_json::parse(to_json(row.result, row.input, row.options)));
    return j.dump(2) + "\n";
  }
  const char* head[] = {"input",   "size",      "insertion", "vertices", "elements",   "s/iteration", "hex #",
                        "hex vol", "hexahedra", "prisms",    "pyramids", "tetrahedra", "min quality", "total s"};
  auto cells = [](const ComparisonRow& row) {
    const MeshStats& s = row.result.stats;
    const double q = s.worst_quality();
    return std::vector<std::string>{row.input,
                                    format("%.4g", row.result.size),
                                    insertion_name(row.options.insertion.mode),
                                    std::to_string(s.vertices),
                                    std::to_string(s.cells),
                                    format("%.4f", seconds_per_sweep(row.result)),
                                    format("%.1f", 100 * s.hex_ratio_number),
                                    format("%.1f", 100 * s.hex_ratio_volume),
                                    std::to_string(s.by_type[3].count),
                                    std::to_string(s.by_type[2].count),
                                    std::to_string(s.by_type[1].count),
                                    std::to_string(s.by_type[0].count),
                                    format("%.3f", q),
                                    format("%.2f", total_seconds(row.result.timings))};
  };
  std::vector<std::vector<std::string>> all;
  for (const auto& row : rows) all.push_back(cells(row));
  return render_table({std::begin(head), std::end(head)}, all, f, "lllrrrrrrrrrrr");
}

std::string failure_json(const std::string& command, const std::string& input, const std::string& error,
                         int exit_code) {
  ordered_json j = head("hexdom.failure", input);
  j["command"] = command;
  j["status"] = "failed";
  j["exit_code"] = exit_code;
  j["error"] = error;
  return j.dump(2);
}

std::string with_run_record(const std::string& report, const RunRecord& run) {
  const ordered_json in = ordered_json::parse(report);
  ordered_json out;
  for (const auto& [key, value] : in.items()) {
    out[key] = value;
    if (key != "input") continue;
    out["input_sha256"] = run.input_sha256.empty() ? ordered_json(nullptr) : ordered_json(run.input_sha256);
    out["arguments"] = run.arguments;
    out["outputs"] = run.outputs;
  }
  return out.dump(2);
}

std::string to_json(const SurfaceReport& r, const std::string& input, const MeshEstimate* estimate) {
  ordered_json j = head("hexdom.check", input);
  j["valid"] = r.valid();
  if (!r.valid()) j["refusal"] = r.refusal;
  j["vertices"] = r.vertices;
  j["triangles"] = r.triangles;
  j["edges"] = r.edges;
  j["components"] = r.components;
  j["genus"] = r.genus;
  j["volume"] = r.volume;
  j["area"] = r.area;
  j["bounding_box"] = box_json(r.box);
  j["sharp_edges"] = r.sharp_edges;
  j["min_angle_degrees"] = r.min_angle;
  j["defects"] = {{"boundary_edges", r.boundary_edges},
                  {"non_manifold_edges", r.non_manifold_edges},
                  {"non_manifold_vertices", r.non_manifold_vertices},
                  {"degenerate_triangles", r.degenerate_triangles},
                  {"duplicate_triangles", r.duplicate_triangles},
                  {"self_intersections", r.self_intersections},
                  {"misoriented_edges", r.misoriented_edges}};
  if (r.self_intersections > 0)
    j["defects"]["first_intersecting_pair"] = {r.intersecting_pair.first, r.intersecting_pair.second};
  j["repairs"] = r.repairs;
  j["cad"] = cad_json(r.cad);
  if (estimate) j["estimate"] = estimate_json(*estimate);
  return j.dump(2);
}

std::string to_json(const MeshStats& s, const std::string& input) {
  ordered_json j = head("hexdom.stats", input);
  j.update(stats_json(s));
  return j.dump(2);
}

std::string to_json(const RecombineResult& r, const std::string& input, const RecombineRunOptions& o) {
  ordered_json j = head("hexdom.recombine", input);
  j["options"] = recombine_options_json(o.recombine, o.optimize);
  j["stats"] = stats_json(r.stats);
  j["groups"] = groups_json(r.mesh);
  j["recombination"] = recombination_json(r.recombination);
  j["optimization"] = optimization_json(r.optimization);
  return with_timings(j, r.timings);
}

}  // namespace hexdom
