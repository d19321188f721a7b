// The short human summaries the CLI prints, one per result.
#include <cmath>
#include <map>
#include <sstream>

#include "hexdom/quality.hpp"
#include "hexdom/report.hpp"
#include "report/internal.hpp"

namespace hexdom {

using report_detail::format;

std::string summary(const SurfaceReport& r, const MeshEstimate* estimate) {
  std::ostringstream o;
  if (!r.cad.format.empty()) {
    const CadInfo& c = r.cad;
    o << c.format << " model" << (c.unit.empty() ? "" : " in " + c.unit) << ": " << c.solids << " solid"
      << (c.solids == 1 ? "" : "s") << ", " << c.shells << " shells, " << c.faces << " faces, " << c.edges << " edges, "
      << c.vertices << " vertices, volume " << format("%.6g", c.volume) << "\n";
    for (const std::string& h : c.healing) o << "healed: " << h << "\n";
    o << "triangulated: ";
  }
  o << r.vertices << " vertices, " << r.triangles << " triangles, " << r.components << " component"
    << (r.components == 1 ? "" : "s") << ", genus " << r.genus << "\n";
  o << "volume " << format("%.6g", r.volume) << ", area " << format("%.6g", r.area) << ", bounding box ["
    << format("%.4g", r.box.min[0]) << ", " << format("%.4g", r.box.min[1]) << ", " << format("%.4g", r.box.min[2])
    << "] - [" << format("%.4g", r.box.max[0]) << ", " << format("%.4g", r.box.max[1]) << ", "
    << format("%.4g", r.box.max[2]) << "]\n";
  o << r.sharp_edges << " sharp edges, smallest angle " << format("%.3g", r.min_angle) << " deg\n";
  o << "defects: boundary edges " << r.boundary_edges << ", non-manifold edges " << r.non_manifold_edges
    << ", non-manifold vertices " << r.non_manifold_vertices << ", degenerate " << r.degenerate_triangles
    << ", duplicate " << r.duplicate_triangles << ", self-intersecting pairs " << r.self_intersections
    << ", mis-oriented edges " << r.misoriented_edges << "\n";
  for (const std::string& repair : r.repairs) o << "repaired: " << repair << "\n";
  o << (r.valid() ? "valid closed solid" : "invalid: " + r.refusal) << "\n";
  if (estimate && r.valid())
    o << "meshed at h = " << format("%.4g", estimate->size) << ": about " << format("%.3g", estimate->cells)
      << " cells and " << format("%.3g", estimate->memory_bytes / 1e6) << " MB at the peak\n";
  return o.str();
}

std::string summary(const MeshStats& s) {
  std::ostringstream o;
  o << s.vertices << " vertices, " << s.cells << " cells\n";
  for (int t = cell_type_count - 1; t >= 0; --t) {
    const CellTypeStats& c = s.by_type[t];
    if (c.count == 0) continue;
    o << "  " << cell_type_name(static_cast<CellType>(t)) << ": " << c.count << "  (quality min "
      << format("%.3f", c.min_quality) << ", mean " << format("%.3f", c.mean_quality) << ", inverted " << c.inverted
      << ")\n";
  }
  o << "hex ratio: " << format("%.1f", 100 * s.hex_ratio_number) << " % by number, "
    << format("%.1f", 100 * s.hex_ratio_volume) << " % by volume\n";
  if (s.cells > 0)
    o << "quality: " << s.cells_below_0_1() << " cells below 0.1 ("
      << format("%.2f", 100.0 * static_cast<double>(s.cells_below_0_1()) / static_cast<double>(s.cells))
      << " %), worst " << format("%.3f", s.worst_quality()) << "\n";
  o << "volume " << format("%.9g", s.volume) << " (boundary encloses " << format("%.9g", s.boundary_volume)
    << "), boundary " << s.boundary_triangles << " triangles + " << s.boundary_quads << " quads\n";
  o << "conformity: " << (s.conforming() ? "conforming" : "NOT conforming") << " (" << s.non_manifold_faces
    << " faces shared by more than two cells, " << s.hanging_quads << " hanging quads)\n";
  o << "validity: " << (s.valid() ? "valid" : "NOT valid") << " (" << s.inverted_cells << " inverted, "
    << s.zero_volume_cells << " zero-volume cells)\n";
  return o.str();
}

namespace {

void recombination_lines(std::ostream& o, const RecombineStats& s, const OptimizeStats& opt, const Timings& timings) {
  o << "recombination: " << s.hex_candidates << " hex and " << s.prism_candidates << " prism candidates, "
    << s.conflicting_candidates << " left out for conflicts; " << s.greedy_hexes << " hexes by greedy, +"
    << s.hexes_from_local_search << " by swaps, +" << s.hexes_from_iterated_search << " by iterated search; "
    << s.dropped_for_conformity << " given back, " << s.closing_pyramids << " pyramids, " << s.closing_stars
    << " stars (" << s.closing_vertex_stars << " on a vertex), " << s.remeshed_cavities
    << " cavities remeshed to conform; " << s.boundary_pyramids << " pyramids on boundary quads, "
    << s.octahedron_pyramids << " octahedra made two\n"
    << "recombination time: candidates " << s.seconds_candidates << " s, conflicts " << s.seconds_conflicts
    << " s, selection " << s.seconds_selection << " s, conformity " << s.seconds_conformity << " s\n";
  if (opt.vertices > 0 || opt.flips > 0)
    o << "optimization: " << opt.peeled << " slivers peeled off the boundary, " << opt.flips << " tetrahedron flips, "
      << opt.collapsed << " edges collapsed, " << opt.pyramids_split << " pyramids on boundary quads split, "
      << opt.moved << " of " << opt.vertices << " vertices near poor cells moved; worst scaled Jacobian "
      << opt.worst_before << " -> " << opt.worst_after << "\n";
  o << "time:";
  for (const auto& t : timings) o << " " << stage_name(t.stage) << " " << t.seconds << " s,";
  o << " total " << total_seconds(timings) << " s\n";
}

}  // namespace

std::string summary(const MeshResult& r, const std::string& output, bool verbose) {
  std::ostringstream o;
  o << "wrote " << output;
  if (r.size > 0) o << " (size h = " << r.size << ")";
  o << "\n" << summary(r.stats);
  // Several solids: each one's cells and volume.
  std::map<int, std::pair<std::size_t, double>> solids;
  for (const Cell& c : r.mesh.cells) solids[c.region].first++, solids[c.region].second += cell_volume(r.mesh, c);
  if (solids.size() > 1) {
    o << "solids:";
    for (const auto& [region, counted] : solids)
      o << (region == solids.begin()->first ? " " : ", ") << group_name(r.mesh.region_names, region, "region") << " "
        << counted.first << " cells, volume " << counted.second;
    o << "\n";
  }
  if (verbose) {
    o << "boundary: " << boundary_outcome_name(r.boundary)
      << (r.resample_note.empty() ? "" : " (" + r.resample_note + ")") << "; thinnest wall "
      << (std::isfinite(r.thinnest_wall) ? format("%.3g", r.thinnest_wall) + " h" : std::string("none found")) << "\n";
    o << "frame field: " << r.frames.nodes << " nodes (" << r.frames.boundary_nodes << " on the boundary), "
      << r.frames.sweeps << " sweeps, energy " << r.frames.energy_before << " -> " << r.frames.energy_after
      << ", smoothness mean " << r.frames.smoothness_mean << "\n";
  }
  if (verbose) {
    o << "size field: h " << r.size_min << " / " << r.size_mean << " / " << r.size_max
      << " (min / mean / max over the background nodes); the smallest source there:";
    for (int k = 0; k < size_source_count; ++k)
      o << " " << size_source_name(static_cast<SizeSource>(k)) << " " << format("%.1f", 100 * r.size_share[k]) << " %"
        << (k + 1 < size_source_count ? "," : "\n");
  }
  if (r.inserted_points > 0) o << "points: " << r.inserted_points << " inserted along the frame field\n";
  if (verbose) o << "tetrahedralization: " << r.steiner_points << " Steiner points added by TetGen\n";
  recombination_lines(o, r.recombination, r.optimization, r.timings);
  if (verbose) o << "peak memory: " << format("%.1f", peak_memory() / 1048576.0) << " MiB\n";
  return o.str();
}

std::string summary(const RecombineResult& r, const std::string& output, bool verbose) {
  std::ostringstream o;
  o << "wrote " << output << "\n" << summary(r.stats);
  recombination_lines(o, r.recombination, r.optimization, r.timings);
  if (verbose) o << "peak memory: " << format("%.1f", peak_memory() / 1048576.0) << " MiB\n";
  return o.str();
}

std::string summary(const FieldResult& r, const std::string& output, const std::string& surface_output) {
  const FrameFieldStats& s = r.field.stats;
  std::ostringstream o;
  o << "wrote " << output << " (background mesh and frames) and " << surface_output << " (cross field)\n"
    << "surface: " << r.surface.points.size() << " vertices, " << r.features.edges.size() << " sharp edges in "
    << r.features.curves.size() << " curves, " << r.features.corners.size() << " corners, " << r.features.patch_count
    << " patches" << (r.cross.unconstrained_components ? ", no feature on some component: smallest eigenvector" : "")
    << "\n"
    << "frame field: " << s.nodes << " nodes (" << s.boundary_nodes
    << " on the boundary), size h = " << (r.field.size.empty() ? 0 : r.field.size[0]) << "\n"
    << "smoothing: " << s.sweeps << " sweeps over " << s.colours << " colours, "
    << (s.sweeps && s.nodes ? 100.0 * static_cast<double>(s.visits) / (s.sweeps * s.nodes) : 0.0)
    << " % of the node visits made, largest rotation of the last " << s.last_max_rotation << " rad, energy "
    << s.energy_before << " -> " << s.energy_after << "\n"
    << "smoothness: min " << s.smoothness_min << ", mean " << s.smoothness_mean << "\n"
    << "time:";
  for (const auto& t : r.timings) o << " " << stage_name(t.stage) << " " << t.seconds << " s,";
  o << " per sweep " << (s.sweeps ? s.seconds_smoothing / s.sweeps : 0) << " s\n";
  return o.str();
}

std::string summary(const SurfaceResult& run, const std::string& output) {
  const ResampledBoundary& r = run.result;
  const ResampleMeasures& m = run.measures;
  std::ostringstream o;
  o << "wrote " << output << " (size h = " << run.options.size << ")\n"
    << r.curve_points << " points on feature curves (" << r.seams << " seams), " << r.patch_points << " on patches ("
    << r.added_input_vertices << " of them input vertices, where the new faces strayed over "
    << run.options.max_deviation << " h), " << r.surface.triangles.size() << " triangles, genus " << m.genus
    << ", smallest angle " << m.min_angle << " deg\n";
  if (r.face_maps > 0)
    o << r.face_maps << " patches laid out in their CAD face's own (u, v), " << r.surface_flips
      << " edges flipped to Delaunay on the surface\n";
  o << "distance input -> new " << m.input_to_new << " h, new -> input " << m.new_to_input << " h (vertices)\n"
    << "quad-pairing ratio " << 100 * m.pairing << " % (input: " << 100 * m.input_pairing << " %)\n";
  return o.str();
}

std::vector<std::string> notes(const MeshResult& r) {
  std::vector<std::string> out;
  for (const std::string& repair : r.surface.repairs) out.push_back("repaired: " + repair);
  if (!r.size_note.empty()) out.push_back(r.size_note);
  if (!r.resample_note.empty())
    out.push_back(std::string("boundary ") + boundary_outcome_name(r.boundary) + ": " + r.resample_note);
  return out;
}

std::vector<std::string> notes(const SurfaceResult& run) {
  std::vector<std::string> out;
  if (!run.result.why_not.empty()) {
    const BoundaryOutcome b = boundary_outcome(run.result);
    // `hexdom surface` reports a resampling that kept some patches, and one that was refused, as kept
    const bool partly = b == BoundaryOutcome::partly_resampled || b == BoundaryOutcome::resampled;
    const char* name = partly ? "partly kept" : boundary_outcome_name(b);
    out.push_back(std::string("boundary ") + name + ": " + run.result.why_not);
  }
  if (run.result.min_step < 0.99) out.push_back(spacing_note(run.result));
  return out;
}

std::string comparison_verdicts(const std::vector<ComparisonRow>& rows) {
  std::ostringstream o;
  for (std::size_t i = 0; i + 1 < rows.size(); i += 2) {
    const double f = rows[i].result.stats.hex_ratio_volume, s = rows[i + 1].result.stats.hex_ratio_volume;
    o << rows[i].input << " (h = " << rows[i].result.size << "): smooth "
      << (s > f    ? "beats"
          : s == f ? "ties"
                   : "loses to")
      << " frontal by volume\n";
  }
  return o.str();
}

}  // namespace hexdom
