// The resampled boundary as a whole: the same topology as the input, a valid solid, and the same volume within the
// tolerance. A failure names the patches that keep their input in the next attempt.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hexdom/regions.hpp"
#include "hexdom/validate.hpp"
#include "resample/attempt.hpp"

namespace hexdom::resampling {

namespace {

// Which patches moved the volume: each one's share of the enclosed volume, before and after (about a common centre;
// the borders moved a little too, so this is an estimate). The ones that moved it most, in the direction it moved,
// keep their input next time: as many as bring the estimate within `target` (a share of the volume).
void blame_volume(Attempt& a, const Surface& r, double volume_in, double volume_out, double change, double target) {
  const Surface& s = a.s;
  BoundingBox box;
  for (const Point& q : s.points) box.add(q);
  const Point c = 0.5 * (box.min + box.max);
  std::vector<double> delta(a.f.patch_count, 0.0);
  auto share = [&](const Surface& x, const Triangle& t) {
    return det3(x.points[t[0]] - c, x.points[t[1]] - c, x.points[t[2]] - c) / 6;
  };
  for (std::size_t t = 0; t < s.triangles.size(); ++t) delta[a.f.patch[t]] -= share(s, s.triangles[t]);
  for (std::size_t t = 0; t < r.triangles.size(); ++t) delta[r.patch[t]] += share(r, r.triangles[t]);
  const double sign = change > 0 ? 1.0 : -1.0;
  std::vector<int> movers;
  for (int p = 0; p < a.f.patch_count; ++p)
    if (!a.keep[p] && sign * delta[p] > 0) movers.push_back(p);
  std::stable_sort(movers.begin(), movers.end(), [&](int x, int y) { return sign * delta[x] > sign * delta[y]; });
  double left = volume_out - volume_in;
  for (int p : movers) {
    if (std::fabs(left) <= target * std::fabs(volume_in)) break;
    a.failed.push_back(p);
    left -= delta[p];
  }
  std::sort(a.failed.begin(), a.failed.end());
}

// Refuses the attempt: the input stays the boundary, `why` says why.
void refuse(Attempt& a, const std::string& why) {
  a.out.why_not = why;
  a.out.surface = a.s;
}

}  // namespace

void accept_attempt(Attempt& a) {
  const Surface& s = a.s;
  Surface r;
  for (const CurvePoint& c : a.points) r.points.push_back(c.p);
  r.triangles = a.result;
  r.patch = a.result_patch;
  if (!s.patch_solids.empty()) r.patch_solids = renumbered_sides(s, a.f.patch);
  Surface check = r;
  const SurfaceReport report = check_surface(check);

  const long chi_in = static_cast<long>(s.points.size()) - static_cast<long>(a.edge_tris.size()) +
                      static_cast<long>(s.triangles.size());
  const long chi_out =
      static_cast<long>(report.vertices) - static_cast<long>(report.edges) + static_cast<long>(report.triangles);
  if (report.valid() && chi_in != chi_out)
    return refuse(a, "the resampled boundary changed the topology (Euler characteristic " + std::to_string(chi_in) +
                         " -> " + std::to_string(chi_out) + ")");
  if (!report.valid() || report.flipped_triangles != 0) {
    // Defects on resampled patches: those keep their input next time. On kept patches alone: nothing to try.
    for (int t : report.defective)
      if (!a.keep[a.result_patch[t]]) a.failed.push_back(a.result_patch[t]);
    std::sort(a.failed.begin(), a.failed.end());
    a.failed.erase(std::unique(a.failed.begin(), a.failed.end()), a.failed.end());
    return refuse(a, "the resampled boundary is not a valid solid (" +
                         (report.valid() ? std::to_string(report.flipped_triangles) + " triangles the wrong way"
                                         : report.refusal) +
                         ")");
  }
  // Chords at spacing h cut into curved parts (gear teeth, small fillets): past the tolerance the input is better.
  // A CAD solid's volume is the model's own: its triangulation's chords have cut into it already.
  const bool one_solid = s.exact && s.exact->info().solids == 1 && s.exact->info().volume > 0;
  const double volume_in = one_solid ? s.exact->info().volume : enclosed_volume(s);
  const double change = (report.volume - volume_in) / volume_in;
  const double tolerance = (one_solid ? whole_volume_share : 1.0) * a.o.max_volume_change;
  if (!(std::fabs(change) <= tolerance)) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "the resampled boundary would change the volume by %+.2f %% (more than %.2g %%): "
                  "h is coarse for the curvature, try a smaller --size",
                  100 * change, 100 * tolerance);
    refuse(a, text);
    // Each patch kept costs its hexahedra: a CAD solid's estimate is brought within its tolerance, which has set a
    // share aside for the cells already (linkrods.step: one blend kept, 60.4 % of the volume in hexahedra, where
    // half the tolerance kept two, 52.0 %); another's within half of it, as many small holes each move it a little.
    blame_volume(a, r, volume_in, report.volume, change, one_solid ? whole_volume_share * tolerance : 0.5 * tolerance);
    return;
  }
  a.out.resampled = true;
  a.out.surface = std::move(r);
  a.out.smoothness = std::move(a.smooth);
  a.out.order = std::move(a.order);
}

}  // namespace hexdom::resampling
