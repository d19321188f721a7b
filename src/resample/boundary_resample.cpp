#include "hexdom/boundary_resample.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <optional>

#include "core/nearest.hpp"
#include "hexdom/error.hpp"
#include "hexdom/inside.hpp"
#include "hexdom/validate.hpp"
#include "resample/attempt.hpp"
#include "resample/open_caps.hpp"
#include "resample/patch_cuts.hpp"
#include "resample/remesh_defects.hpp"
#include "resample/remesh_patches.hpp"

namespace hexdom {

namespace {

// One attempt with the patches marked in `keep` keeping their input triangles and the curves around them their
// input vertices (resample/attempt.hpp). Patches found unusable are listed in `failed`, those whose map failed also
// in `unmapped`.
ResampledBoundary resample_patches(const Surface& s, const FeatureGraph& f, const SurfaceCrossField& field,
                                   const ResampleOptions& o, const std::vector<char>& keep, std::vector<int>& failed,
                                   std::vector<int>& unmapped) {
  resampling::Attempt a(s, f, field, o, keep);
  resampling::sample_curves(a);
  std::vector<std::vector<int>> patch_tris(f.patch_count);
  for (int t = 0; t < static_cast<int>(s.triangles.size()); ++t) patch_tris[f.patch[t]].push_back(t);
  a.smooth.assign(a.points.size(), 1.0);
  a.order.assign(a.points.size(), -1);
  for (int p = 0; p < f.patch_count; ++p) {
    if (keep[p])
      resampling::keep_patch(a, p, patch_tris[p]);
    else
      resampling::resample_patch(a, p, patch_tris[p]);
  }
  a.out.patch_points = a.points.size() - a.out.curve_points;
  if (a.failed.empty()) resampling::accept_attempt(a);
  failed = std::move(a.failed);
  unmapped = std::move(a.unmapped);
  return std::move(a.out);
}

// The smallest corner a remeshed boundary may have (degrees) unless the input has a smaller one.
constexpr double min_remeshed_angle = 5.0;
// The share of the volume tolerance the remeshing itself may use: the mesh's boundary quads bulge on it.
constexpr double remesh_volume_share = 0.7;
// Below this share of h, a boundary vertex's own edges set the spacing of the volume points around it.
constexpr double fine_boundary = 0.6;
// How many times a remeshing refused at every size may keep more of the input around where it crossed itself.
constexpr int max_defect_keeps = 3;
// The triangles a remeshing halved more than once may make past twice those it replaces: a coarse input (frame's
// 5,094 triangles, cheese's 17,786) needs more than twice its own triangles at h/4 to keep its small holes and thin
// webs, and an input kept at its own resolution meshes in slivers; half a million (cheese at h/8) is past what is
// worth meshing.
constexpr double remesh_triangle_budget = 1.5e5;

// What a remeshing is judged against: the input, its check, its volume and the volume of what was tried.
struct RemeshJudge {
  const Surface& input;
  const SurfaceReport& input_report;
  double volume_in, volume_base, angle_floor;
  const ResampleOptions& options;
};

enum class Verdict { taken, finer, stop };

// A remeshing at `target` refused as a resampling is (topology, validity, volume: the remeshing itself may use part
// of the tolerance only), or taken; `why` says why not, and whether a finer size may do (`finer`) or not (`stop`).
Verdict judge_remeshing(const Surface& r, const SurfaceReport& report, double target, const RemeshJudge& j,
                        std::string& why) {
  char text[400];
  const double change = (report.volume - j.volume_in) / j.volume_in;
  const double own_change = (report.volume - j.volume_base) / j.volume_in;
  if (!report.valid() || report.flipped_triangles != 0) {
    why = "the remeshed boundary is not a valid solid (" +
          (report.valid() ? std::to_string(report.flipped_triangles) + " triangles the wrong way" : report.refusal) +
          ")";
    return Verdict::finer;
  }
  if (report.min_angle < j.angle_floor) {
    std::snprintf(text, sizeof text, "remeshed at %.3g a triangle has a corner of %.2g degrees", target,
                  report.min_angle);
    why = text;
    return Verdict::stop;
  }
  if (const double stray = InsideTest(r).farthest(j.input.points) / j.options.size; stray > j.options.max_deviation) {
    // a feature cut off shows here
    std::snprintf(text, sizeof text, "remeshed at %.3g an input vertex is %.2g h from it", target, stray);
    why = text;
    return Verdict::finer;
  }
  if (report.euler() != j.input_report.euler()) {
    why = "the remeshed boundary changed the topology";
    return Verdict::stop;
  }
  if (!(std::fabs(change) <= resampling::whole_volume_share * j.options.max_volume_change &&
        std::fabs(own_change) <= remesh_volume_share * j.options.max_volume_change)) {
    std::snprintf(text, sizeof text, "remeshed at %.3g the volume changes by %+.2f %%", target, 100 * change);
    why = text;
    return Verdict::finer;
  }
  return Verdict::taken;
}

// A remeshing taken: the labels of the resampled points carried over (`hexdom surface` writes them; remeshed points
// have none) and the message says at what size.
void take_remeshing(Surface&& r, const Surface& base, double target, int local_rounds, ResampledBoundary& out,
                    std::size_t kept_at_crossings = 0) {
  std::map<Point, std::pair<double, int>> label;
  for (std::size_t v = 0; v < out.smoothness.size() && v < base.points.size(); ++v)
    label.emplace(base.points[v], std::make_pair(out.smoothness[v], out.order[v]));
  out.smoothness.assign(r.points.size(), 0.0);
  out.order.assign(r.points.size(), -1);
  for (std::size_t v = 0; v < r.points.size(); ++v)
    if (const auto it = label.find(r.points[v]); it != label.end())
      out.smoothness[v] = it->second.first, out.order[v] = it->second.second;
  char text[200];
  if (local_rounds == 0)
    std::snprintf(text, sizeof text, "remeshed at %.3g", target);
  else
    std::snprintf(text, sizeof text, "remeshed at %.3g (down to %.3g where the part is thinner)", target,
                  target / (1 << local_rounds));
  if (kept_at_crossings > 0) {
    const std::size_t n = std::strlen(text);
    std::snprintf(text + n, sizeof text - n, ", %zu input triangles kept where it crossed itself", kept_at_crossings);
  }
  const std::string kept = "keep their input triangles";
  if (const auto at = out.why_not.find(kept); at != std::string::npos)
    out.why_not.replace(at, kept.size(), std::string("are ") + text);
  else
    out.why_not = text + std::string(": ") + out.why_not;
  out.surface = std::move(r);
  out.remeshed = true;
  out.remesh_size = target;
}

// One remeshing of `base` as `request` asks, its defects remeshed again, judged; `why` says why it was refused.
struct RemeshAttempt {
  Verdict verdict = Verdict::stop;
  Surface surface;
  SurfaceReport report;
  int local_rounds = 0;
};
RemeshAttempt attempt_remeshing(const Surface& base, const resampling::RemeshRequest& request, const RemeshJudge& judge,
                                std::string& why) {
  RemeshAttempt a;
  try {
    a.surface = resampling::remesh_patches(base, request);
  } catch (const Error& e) {
    if (e.code() != ExitCode::meshing_failed) throw;
    why = e.what();
    return a;
  }
  a.report = resampling::remesh_again_at_defects(a.surface, request, judge.angle_floor, &a.local_rounds);
  a.verdict = judge_remeshing(a.surface, a.report, request.target, judge, why);
  return a;
}

// The triangles of `base` with a corner within `reach` of the centroid of one of r's defective triangles.
std::vector<char> near_defects(const Surface& base, const Surface& r, const std::vector<int>& defective, double reach) {
  std::vector<Point> centroids;
  for (int t : defective) {
    const Triangle& x = r.triangles[t];
    centroids.push_back((r.points[x[0]] + r.points[x[1]] + r.points[x[2]]) / 3.0);
  }
  const NearestPoints near(centroids);
  std::vector<char> marked(base.triangles.size(), 0);
  for (std::size_t t = 0; t < base.triangles.size(); ++t)
    for (int v : base.triangles[t])
      if (!near.within(base.points[v], reach).empty()) marked[t] = 1;
  return marked;
}

// What keeps its input, some patches or the whole surface, remeshed isotropically: an input kept at its own
// resolution meets the volume points at h in slivers. Each size is tried with CGAL's relaxation in each of its
// iterations, then, if refused, with it after them (remesh_patches.hpp): the vertices end elsewhere, and a
// remeshing refused one way may be taken the other (M3x10's thread at h/4 moves the volume by -0.35 % the first way,
// over the remeshing's share). A refusal that a finer size may cure halves the size, three times at most. When
// every size is refused, the finest that crossed itself (or was otherwise not a valid solid) is tried again with the
// input kept around its defects, a few rounds, before what was kept stays as it was: a scan's spikes cross the
// remeshing at every size, and a few input triangles kept there mesh far better than the whole input.
void remesh_kept(const Surface& s, const FeatureGraph& features, const FeatureGraph& cut, const std::vector<char>& keep,
                 const ResampleOptions& o, ResampledBoundary& out) {
  resampling::RemeshRequest request;
  request.input = &s;
  request.input_patch = features.patch;
  // What was tried: the resampled patches with the kept ones, or the input (out.surface either way). Replaced only
  // once a remeshing is accepted, after which `base` is not used.
  const Surface& base = out.surface;
  if (out.resampled) {
    std::vector<int> original(cut.patch_count, 0);  // the seams and charts are not features: across them it flips
    for (std::size_t t = 0; t < s.triangles.size(); ++t) original[cut.patch[t]] = features.patch[t];
    for (int p : base.patch) request.selected.push_back(keep[p]), request.patch.push_back(original[p]);
  } else {
    request.selected.assign(s.triangles.size(), 1);
    request.patch = features.patch;
  }
  Surface input_copy = s;
  const SurfaceReport input_report = check_surface(input_copy);
  // Corners the remeshing cannot open (feature curves meeting at a few degrees on a scan) leave needles as thin as
  // they are: worse than the input's own, which would then mesh better as it is.
  const RemeshJudge judge{
      s, input_report, enclosed_volume(s), enclosed_volume(base), std::min(min_remeshed_angle, input_report.min_angle),
      o};
  std::string why;
  char text[400];
  // Halved more than once, a remeshing may not make more than twice the triangles it replaces, or the budget.
  double selected_area = 0;
  std::size_t selected_triangles = 0;
  for (std::size_t t = 0; t < base.triangles.size(); ++t)
    if (request.selected[t]) selected_area += triangle_area(base, t), ++selected_triangles;
  std::optional<resampling::RemeshRequest> crossed;  // the finest request refused as not a valid solid
  std::vector<char> around_defects;
  for (int halvings = 0; halvings <= 3; ++halvings) {
    request.target = o.size / (1 << halvings);
    const double estimate = selected_area / (std::sqrt(3.0) / 4 * request.target * request.target);
    if (halvings > 1 && estimate > std::max(2.0 * static_cast<double>(selected_triangles), remesh_triangle_budget)) {
      std::snprintf(text, sizeof text, "%s%sat %.3g it would make %.0f triangles for %zu", why.c_str(),
                    why.empty() ? "" : "; ", request.target, estimate, selected_triangles);
      why = text;
      break;
    }
    Verdict verdict = Verdict::finer;
    for (const bool relax_after : {false, true}) {
      request.relax_after = relax_after;
      RemeshAttempt a = attempt_remeshing(base, request, judge, why);
      verdict = a.verdict;
      if (verdict == Verdict::taken)
        return take_remeshing(std::move(a.surface), base, request.target, a.local_rounds, out);
      if (verdict == Verdict::finer && !a.report.valid() && !a.report.defective.empty())
        crossed = request, around_defects = near_defects(base, a.surface, a.report.defective, 2 * request.target);
    }
    if (verdict == Verdict::stop) break;
  }
  for (int round = 0; crossed && round < max_defect_keeps; ++round) {
    for (std::size_t t = 0; t < base.triangles.size(); ++t) crossed->selected[t] &= !around_defects[t];
    std::string again;
    RemeshAttempt a = attempt_remeshing(base, *crossed, judge, again);
    if (a.verdict == Verdict::taken) {
      std::size_t kept = 0;
      for (std::size_t t = 0; t < base.triangles.size(); ++t) kept += request.selected[t] && around_defects[t];
      return take_remeshing(std::move(a.surface), base, crossed->target, a.local_rounds, out, kept);
    }
    if (a.report.valid() || a.report.defective.empty()) break;
    const std::vector<char> more = near_defects(base, a.surface, a.report.defective, 2 * crossed->target);
    for (std::size_t t = 0; t < more.size(); ++t) around_defects[t] |= more[t];
  }
  out.why_not += "; not remeshed: " + why;
}

// The resampled surface's needles collapsed and caps opened, its per-point figures following the points.
void open_slivers(ResampledBoundary& out, double h) {
  using namespace resampling;
  const SliverLimits limits;
  double volume_left = limits.volume_share * std::fabs(enclosed_volume(out.surface));
  std::vector<int> map;
  out.needles_collapsed = collapse_needles(out.surface, h, limits, &volume_left, &map);
  if (!map.empty()) {
    std::vector<double> smoothness(out.surface.points.size(), 0.0);
    std::vector<int> order(out.surface.points.size(), -1);
    for (std::size_t v = 0; v < map.size(); ++v)
      if (map[v] >= 0) {
        if (v < out.smoothness.size()) smoothness[map[v]] = out.smoothness[v];
        if (v < out.order.size()) order[map[v]] = out.order[v];
      }
    if (!out.smoothness.empty()) out.smoothness = std::move(smoothness);
    if (!out.order.empty()) out.order = std::move(order);
  }
  out.caps_opened = open_caps(out.surface, h, limits, &volume_left);
}

}  // namespace

// Patches the resampling cannot handle keep their input triangles (and the curves around them their input vertices);
// the others are resampled. When nothing can be resampled, or the whole fails a global check (topology, volume), the
// input is kept, saying why; it never fails the run.
ResampledBoundary resample_boundary(const Surface& s, const FeatureGraph& features, const SurfaceCrossField& field,
                                    const ResampleOptions& o) {
  FeatureGraph f = features;
  ResampledBoundary out;
  std::vector<char> keep;
  try {
    std::size_t seams = add_seams(s, f) + add_charts(s, f, o.size);
    const int nt = static_cast<int>(s.triangles.size());
    std::vector<double> tri_area(nt);
    double total_area = 0;
    for (int t = 0; t < nt; ++t) total_area += tri_area[t] = triangle_area(s, t);
    keep.assign(f.patch_count, 0);
    auto kept_share = [&] {
      double kept = 0;
      for (int t = 0; t < nt; ++t) kept += keep[f.patch[t]] ? tri_area[t] : 0.0;
      return total_area > 0 ? kept / total_area : 0.0;
    };
    // Per triangle: its patch is a chart already (the patches are numbered anew when some are cut).
    std::vector<char> charted_tri(nt, 0);
    std::vector<int> failed, unmapped;
    std::string first_reason;
    bool given_up = false;
    // A patch whose map fails — a thread's flank winding round the screw unrolls onto itself — is cut into charts a
    // few h across (when larger than two), which do not wind; a chart that fails, or a patch failing for another
    // reason (a sliver, the volume), keeps its input. Each round charts or keeps at least one more patch: it ends.
    for (;;) {
      out = resample_patches(s, f, field, o, keep, failed, unmapped);
      if (first_reason.empty()) first_reason = out.why_not;
      if (out.resampled || failed.empty()) break;
      std::vector<double> area(f.patch_count, 0.0);
      std::vector<char> charted(f.patch_count, 0), split(f.patch_count, 0);
      for (int t = 0; t < nt; ++t) area[f.patch[t]] += tri_area[t], charted[f.patch[t]] |= charted_tri[t];
      const double chart_area = (default_chart_size * o.size) * (default_chart_size * o.size);
      bool splitting = false;
      for (int p : failed) {
        const bool map_failed = std::binary_search(unmapped.begin(), unmapped.end(), p);
        if (map_failed && !charted[p] && area[p] > 2 * chart_area)
          split[p] = 1, splitting = true;
        else
          keep[p] = 1;
      }
      if (splitting) {
        std::vector<char> kept_tri(nt);  // carried across the renumbering
        for (int t = 0; t < nt; ++t) kept_tri[t] = keep[f.patch[t]], charted_tri[t] |= split[f.patch[t]];
        seams += add_charts(s, f, o.size, split);
        keep.assign(f.patch_count, 0);
        for (int t = 0; t < nt; ++t) keep[f.patch[t]] = kept_tri[t];
      } else if (std::count(keep.begin(), keep.end(), 1) == f.patch_count) {
        break;
      }
      // Patches are only ever added to the kept ones: past max_kept_area the whole input will be kept, so the
      // rounds left would be spent for nothing (refined_elephant: 27 -> 15 s, cheese 5.2 -> 3.7 s).
      if (kept_share() > o.max_kept_area) {
        given_up = true;
        out.kept_patches = static_cast<std::size_t>(std::count(keep.begin(), keep.end(), 1));
        failed.clear();
        break;
      }
    }
    out.seams = seams;
    out.kept_area = kept_share();
    // A boundary that is mostly input triangles with a few resampled patches meshes worse than the input alone
    // (measured on the real parts: docs/benchmarks.md): past max_kept_area the input is kept whole.
    if ((out.resampled || given_up) && out.kept_area > o.max_kept_area) {
      char text[200];
      std::snprintf(text, sizeof text,
                    "%s %.0f %% of the area could be resampled (%zu of %d patches keep their "
                    "input, first: %s)",
                    given_up ? "at most" : "only", 100 * (1 - out.kept_area), out.kept_patches, f.patch_count,
                    first_reason.c_str());
      ResampledBoundary whole;  // the input, with what was tried
      whole.surface = s;
      whole.seams = seams;
      whole.kept_area = out.kept_area;
      whole.kept_patches = out.kept_patches;
      whole.why_not = text;
      out = std::move(whole);
    }
    if (!out.resampled) {
      out.surface = s;
      if (out.why_not.empty() || !failed.empty()) out.why_not = first_reason;
    } else if (out.kept_patches > 0) {
      out.why_not = std::to_string(out.kept_patches) + " of " + std::to_string(f.patch_count) +
                    " patches keep their input triangles (first: " + first_reason + ")";
    }
  } catch (const Error& e) {
    if (e.code() != ExitCode::meshing_failed) throw;
    out = ResampledBoundary{};
    out.surface = s;
    out.why_not = e.what();
  }
  if (o.remesh_kept && (!out.resampled || out.kept_patches > 0)) remesh_kept(s, features, f, keep, o, out);
  // The resampled patches numbered as the features are (the seams and charts cut them, they are not features).
  if (out.resampled && !out.remeshed) {
    std::vector<int> original(static_cast<std::size_t>(f.patch_count), 0);
    for (std::size_t t = 0; t < s.triangles.size(); ++t) original[f.patch[t]] = features.patch[t];
    for (int& p : out.surface.patch) p = original[p];
    out.surface.patch_solids = s.patch_solids;
  }
  if (out.resampled || out.remeshed) open_slivers(out, o.size);
  return out;
}

void follow_fine_edges(const Surface& surface, double h, std::vector<double>& spacing) {
  const std::size_t n = surface.points.size();
  std::vector<double> edge_sum(n, 0.0);
  std::vector<int> edge_count(n, 0);
  for (const Triangle& t : surface.triangles)
    for (int k = 0; k < 3; ++k) {
      const double l = norm(surface.points[t[(k + 1) % 3]] - surface.points[t[k]]);
      for (int v : {t[k], t[(k + 1) % 3]}) edge_sum[v] += l, ++edge_count[v];
    }
  for (std::size_t v = 0; v < n; ++v)
    if (edge_count[v] > 0)
      if (const double own = edge_sum[v] / edge_count[v]; own < fine_boundary * h)
        spacing[v] = std::min(spacing[v], std::max(own, h / 16));
}

std::vector<double> boundary_spacing(const Surface& surface, const FeatureGraph& features, double h) {
  const std::size_t n = surface.points.size();
  std::vector<double> sum(n, 0.0);
  std::vector<int> count(n, 0);
  for (const auto& curve : features.curves) {
    // Only curves of three segments or more say what the lattice should fit: a short curve is one segment of
    // whatever length it has.
    if (curve.size() < 4) continue;
    for (std::size_t i = 0; i + 1 < curve.size(); ++i) {
      const double l = norm(surface.points[curve[i + 1]] - surface.points[curve[i]]);
      for (int v : {curve[i], curve[i + 1]}) sum[v] += l, ++count[v];
    }
  }
  // Rounding a curve of at least 3 h to whole segments changes the spacing by a sixth at most; more means the
  // resampling had to do something else there, and h is the better guess.
  auto clamp = [h](double s) { return std::clamp(s, 0.8 * h, 1.25 * h); };
  std::vector<Point> on_curve;
  std::vector<double> curve_spacing;
  for (std::size_t v = 0; v < n; ++v)
    if (count[v] > 0) on_curve.push_back(surface.points[v]), curve_spacing.push_back(clamp(sum[v] / count[v]));
  if (on_curve.empty()) return std::vector<double>(n, h);
  const NearestPoints nearest(on_curve);
  std::vector<double> spacing(n);
  for (std::size_t v = 0; v < n; ++v)
    spacing[v] = count[v] > 0 ? clamp(sum[v] / count[v]) : curve_spacing[nearest.nearest(surface.points[v])];
  return spacing;
}

}  // namespace hexdom
