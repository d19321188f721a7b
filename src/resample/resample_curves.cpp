// The feature curves, each cut into a whole number of near-equal segments of about h (finer where it bends); their
// end vertices are kept. A curve next to a kept patch keeps its input vertices on both sides.
#include <algorithm>

#include "resample/attempt.hpp"

namespace hexdom::resampling {

void sample_curves(Attempt& a) {
  const Surface& s = a.s;
  for (const auto& chain : a.f.curves) {
    if (chain.size() < 2) continue;
    std::vector<double> acc{0.0};
    for (std::size_t i = 1; i < chain.size(); ++i)
      acc.push_back(acc.back() + norm(s.points[chain[i]] - s.points[chain[i - 1]]));
    const CurveSegments cut = curve_segments(s, chain, acc.back(), a.h);
    const int n = cut.count;
    if (cut.bent && acc.back() / n / a.h < a.out.min_step)
      a.out.min_step = acc.back() / n / a.h, a.out.min_step_at = s.points[chain[0]];
    const auto& tris = a.edge_tris.at(edge_of(chain[0], chain[1]));
    const int pa = a.f.patch[tris[0]], pb = tris.size() > 1 ? a.f.patch[tris[1]] : pa;
    if (a.keep[pa] || a.keep[pb]) {  // a kept patch's border stays as it is, on both sides
      for (std::size_t i = 1; i < chain.size(); ++i)
        a.segments.push_back({a.vertex_point(chain[i - 1]), a.vertex_point(chain[i]), {pa, pb}, false});
      continue;
    }
    int prev = a.vertex_point(chain.front());
    std::size_t seg = 1;
    for (int k = 1; k < n; ++k) {
      const double target = acc.back() * k / n;
      while (seg + 1 < acc.size() && acc[seg] < target) ++seg;
      const double t = (target - acc[seg - 1]) / std::max(1e-300, acc[seg] - acc[seg - 1]);
      const int va = chain[seg - 1], vb = chain[seg];
      const int id = static_cast<int>(a.points.size());
      a.points.push_back({(1 - t) * s.points[va] + t * s.points[vb], va, vb, t});
      a.segments.push_back({prev, id, {pa, pb}, true});
      prev = id;
    }
    a.segments.push_back({prev, a.vertex_point(chain.back()), {pa, pb}, true});
  }
  a.out.curve_points = a.points.size();
}

}  // namespace hexdom::resampling
