// The feature curves, each cut into a whole number of near-equal segments of about h (finer where it bends); their
// end vertices are kept. A curve next to a kept patch keeps its input vertices on both sides.
#include <algorithm>
#include <cmath>

#include "resample/attempt.hpp"

namespace hexdom::resampling {

namespace {

// Per chain vertex, the integral of ds / h(s) from the chain's start, h the size field (at most the global size)
// sampled on each input edge every quarter of the smaller size at its ends.
std::vector<double> sized_arclength(const Attempt& a, const std::vector<int>& chain, const std::vector<double>& acc) {
  auto h_at = [&](const Point& p) { return std::min(a.h, a.o.size_at(p)); };
  std::vector<double> w{0.0};
  for (std::size_t i = 1; i < chain.size(); ++i) {
    const Point& p = a.s.points[chain[i - 1]];
    const Point& q = a.s.points[chain[i]];
    const double length = acc[i] - acc[i - 1];
    const double finest = std::min(h_at(p), h_at(q));
    const int pieces = std::clamp(static_cast<int>(std::ceil(4 * length / finest)), 1, 4096);
    double sum = 0, previous = 1 / h_at(p);
    for (int k = 1; k <= pieces; ++k) {
      const double t = static_cast<double>(k) / pieces, here = 1 / h_at((1 - t) * p + t * q);
      sum += 0.5 * (previous + here) * length / pieces;
      previous = here;
    }
    w.push_back(w.back() + sum);
  }
  return w;
}

// The arclength at which the integral `along` (per chain vertex, linear between) reaches `target`.
double arclength_at(const std::vector<double>& along, const std::vector<double>& acc, double target) {
  std::size_t i = 1;
  while (i + 1 < along.size() && along[i] < target) ++i;
  const double t = (target - along[i - 1]) / std::max(1e-300, along[i] - along[i - 1]);
  return acc[i - 1] + std::clamp(t, 0.0, 1.0) * (acc[i] - acc[i - 1]);
}

}  // namespace

void sample_curves(Attempt& a) {
  const Surface& s = a.s;
  for (const auto& chain : a.f.curves) {
    if (chain.size() < 2) continue;
    std::vector<double> acc{0.0};
    for (std::size_t i = 1; i < chain.size(); ++i)
      acc.push_back(acc.back() + norm(s.points[chain[i]] - s.points[chain[i - 1]]));
    const CurveSegments cut = curve_segments(s, chain, acc.back(), a.h);
    // With a size field, the points are laid at equal steps of the integral of ds / h(s) (never fewer than the
    // bending asks): their spacing follows h.
    const std::vector<double> along = a.o.size_at ? sized_arclength(a, chain, acc) : std::vector<double>{};
    const int n = along.empty() ? cut.count : std::max(cut.count, static_cast<int>(std::lround(along.back())));
    if (cut.bent && acc.back() / n / a.h < a.out.min_step)
      a.out.min_step = acc.back() / n / a.h, a.out.min_step_at = s.points[chain[0]];
    std::vector<int> patches;
    for (int t : a.edge_tris.at(edge_of(chain[0], chain[1]))) patches.push_back(a.f.patch[t]);
    std::sort(patches.begin(), patches.end());
    patches.erase(std::unique(patches.begin(), patches.end()), patches.end());
    if (std::any_of(patches.begin(), patches.end(), [&](int p) { return a.keep[p] != 0; })) {
      // a kept patch's border stays as it is, on every side
      for (std::size_t i = 1; i < chain.size(); ++i)
        a.segments.push_back({a.vertex_point(chain[i - 1]), a.vertex_point(chain[i]), patches, false});
      continue;
    }
    int prev = a.vertex_point(chain.front());
    std::size_t seg = 1;
    for (int k = 1; k < n; ++k) {
      const double target = along.empty() ? acc.back() * k / n : arclength_at(along, acc, along.back() * k / n);
      while (seg + 1 < acc.size() && acc[seg] < target) ++seg;
      const double t = (target - acc[seg - 1]) / std::max(1e-300, acc[seg] - acc[seg - 1]);
      const int va = chain[seg - 1], vb = chain[seg];
      const int id = static_cast<int>(a.points.size());
      a.points.push_back({(1 - t) * s.points[va] + t * s.points[vb], va, vb, t});
      a.segments.push_back({prev, id, patches, true});
      prev = id;
    }
    a.segments.push_back({prev, a.vertex_point(chain.back()), patches, true});
  }
  a.out.curve_points = a.points.size();
}

}  // namespace hexdom::resampling
