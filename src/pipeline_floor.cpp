// The quality floor a mesh result is judged by (docs/benchmarks.md), the notes that give its figures, and mesh():
// one run of the stages, and a second when the first is short of the floor at its boundary's size or holds too few
// cubes of the default h, one of the two kept.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "hexdom/error.hpp"
#include "hexdom/pipeline.hpp"
#include "pipeline_run.hpp"

namespace hexdom {

namespace {

// The quality floor of docs/benchmarks.md: no cell below 0.02, at most 0.5 % below 0.1, the volume within 0.5 % of
// the input's: a CAD model's own (OpenCASCADE's GProp), not its triangulation's, whose chords cut into it.
constexpr double floor_worst = 0.02, floor_share_below_0_1 = 0.005, floor_volume_change = 0.005;

double share_below_0_1(const MeshStats& s) {
  return static_cast<double>(s.cells_below_0_1()) / static_cast<double>(std::max<std::size_t>(1, s.cells));
}

double input_volume(const MeshResult& r) { return r.surface.cad.volume > 0 ? r.surface.cad.volume : r.surface.volume; }

bool keeps_volume(const MeshResult& r) {
  return std::fabs(r.stats.volume - input_volume(r)) < floor_volume_change * std::fabs(input_volume(r));
}

}  // namespace

bool meets_quality_floor(const MeshResult& r) {
  return keeps_volume(r) && share_below_0_1(r.stats) <= floor_share_below_0_1 && r.stats.worst_quality() >= floor_worst;
}

std::string floor_figures(const MeshResult& r) {
  char text[200];
  std::snprintf(text, sizeof text,
                "%.1f %% of the volume in hexahedra, %.2f %% of the cells below 0.1, worst %.3f, volume %+.2f %%",
                100 * r.stats.hex_ratio_volume, 100 * share_below_0_1(r.stats), r.stats.worst_quality(),
                100 * (r.stats.volume - input_volume(r)) / input_volume(r));
  return text;
}

// Two worst cells within a tenth of each other are a draw: a single sliver's few thousandths decide nothing (femur's
// two meshes, 0.0078 and 0.0080, 81.6 against 36.7 % of the volume in hexahedra).
constexpr double worst_slack = 0.9;

bool no_poorer(const MeshResult& finer, const MeshResult& at_h) {
  const MeshStats &f = finer.stats, &h = at_h.stats;
  return keeps_volume(finer) && share_below_0_1(f) <= std::max(share_below_0_1(h), floor_share_below_0_1) &&
         f.worst_quality() >= worst_slack * std::min(h.worst_quality(), floor_worst);
}

bool kept_over(const MeshResult& preferred, const MeshResult& other) {
  const bool a = meets_quality_floor(preferred), b = meets_quality_floor(other);
  if (a != b) return a;
  return a ? preferred.stats.hex_ratio_volume >= other.stats.hex_ratio_volume : no_poorer(preferred, other);
}

namespace {

// With no size given, the default h made finer for a part that holds fewer than --min-cubes cubes of it (0: h stays).
double size_at_min_cubes(const MeshOptions& o, const MeshResult& r) {
  if (o.size > 0 || o.sizing.fraction > 0) return 0;
  const MeshEstimate at_h = estimate_mesh(r.surface, o);
  return size_for_min_cubes(o.sizing, at_h.size, at_h.cubes);
}

std::string shown(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

// "at h = 0.25 (61.2 % of the volume in hexahedra, ...)", with "(the boundary's size)" or the cubes it holds.
std::string mesh_figures(const MeshResult& r) {
  char text[96];
  if (r.at_boundary_size)
    std::snprintf(text, sizeof text, "at h = %.6g (the boundary's size", r.size);
  else
    std::snprintf(text, sizeof text, "at h = %.6g (%.0f cubes of it", r.size, r.estimate.cubes);
  return text + ("; " + floor_figures(r) + ")");
}

}  // namespace

MeshResult mesh(const Surface& input, const MeshOptions& options, const Progress& progress, const std::string& name) {
  try {
    MeshResult r = internal::run_mesh(input, options, progress, name);
    const double floored = size_at_min_cubes(options, r);
    if (r.at_boundary_size ? meets_quality_floor(r) : !(floored > 0)) return r;
    // At the boundary's size and short of the floor with the wall sources on: the same size without them first. Their
    // finer points inside walls the boundary's one target length does not follow can make the slivers (cheese: a
    // hole 0.00004 from an edge, 1.73 % of the cells below 0.1 with them, 0.01 % and 63.9 % in hexahedra without).
    if (r.at_boundary_size && options.sizing.cells_across > 0) {
      if (progress) progress("meshing again without the wall sources: " + mesh_figures(r), -1.0);
      MeshOptions plain = options;
      plain.sizing.cells_across = 0;
      try {
        MeshResult p = internal::run_mesh(input, plain, progress, name);
        if (p.at_boundary_size && meets_quality_floor(p)) {
          const std::string note = "meshed " + mesh_figures(r) + ", short of the quality floor, and again " +
                                   "without the wall sources (--cells-across 0): " + floor_figures(p);
          p.size_note = p.size_note.empty() ? note : p.size_note + "; " + note;
          return p;
        }
      } catch (const Error& e) {  // the mesh at h next
        if (e.code() != ExitCode::meshing_failed) throw;
      }
    }
    // At the boundary's size and short of the floor: the mesh at h too (TR12J: at the cube floor's size its worst cell
    // is 0.001, at h 0.023). At h with too few cubes of it: the mesh at the floor's size too. The finer one kept unless
    // the other is kept_over it.
    const std::string first = mesh_figures(r);
    if (progress)
      progress("meshing again: " + first + (r.at_boundary_size ? ", short of the quality floor" : ""), -1.0);
    MeshOptions again = options;
    again.sizing.from_boundary = false;
    again.sizing.min_cubes = 0;
    if (!r.at_boundary_size) again.size = floored;
    MeshResult other;
    try {
      other = internal::run_mesh(input, again, progress, name);
    } catch (const Error& e) {  // the first mesh stands
      if (e.code() != ExitCode::meshing_failed) throw;
      const double second_size = r.at_boundary_size ? estimate_mesh(r.surface, options).size : floored;
      const std::string note =
          "meshed " + first + "; at h = " + shown(second_size) + " the mesh failed (" + e.what() + ")";
      r.size_note = r.size_note.empty() ? note : r.size_note + "; " + note;
      return r;
    }
    const std::string second = mesh_figures(other);
    MeshResult& finer = r.at_boundary_size ? r : other;
    MeshResult& coarser = r.at_boundary_size ? other : r;
    MeshResult& kept = kept_over(finer, coarser) ? finer : coarser;
    const std::string note = "meshed " + first + " and " + second + "; kept at h = " + shown(kept.size) +
                             " (the quality floor first, then the volume in hexahedra)";
    kept.size_note = kept.size_note.empty() ? note : kept.size_note + "; " + note;
    return std::move(kept);
  } catch (const Error& e) {
    throw named(name, e);
  }
}

}  // namespace hexdom
