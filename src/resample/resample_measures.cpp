#include "hexdom/boundary_resample.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include "core/topology.hpp"
#include "hexdom/inside.hpp"
#include "hexdom/validate.hpp"

namespace hexdom {

double quad_pairing_ratio(const Surface& s) {
  const int nt = static_cast<int>(s.triangles.size());
  if (nt == 0) return 0.0;
  const std::map<Edge, std::vector<int>> edge_tris = triangles_at_edges(s.triangles);
  // How far from square the quad of two triangles across edge (a, b) is: the largest |corner - 90 deg|, or -1.
  auto badness = [&](int t1, int t2, int a, int b) {
    auto other = [&](int t) {
      for (int v : s.triangles[t])
        if (v != a && v != b) return v;
      return -1;
    };
    const int quad[4] = {a, other(t1), b, other(t2)};
    double worst = 0;
    for (int k = 0; k < 4; ++k) {
      const Vec3 u = s.points[quad[(k + 3) % 4]] - s.points[quad[k]],
                 w = s.points[quad[(k + 1) % 4]] - s.points[quad[k]];
      const double l = norm(u) * norm(w);
      if (l <= 0) return -1.0;
      const double angle = std::acos(std::clamp(dot(u, w) / l, -1.0, 1.0)) * 180 / pi;
      if (angle < 45 || angle > 135) return -1.0;
      worst = std::max(worst, std::fabs(angle - 90));
    }
    return worst;
  };
  struct Pair {
    double bad;
    int t1, t2;
  };
  std::vector<Pair> pairs;
  std::vector<std::vector<int>> partners(nt);
  for (const auto& [e, tris] : edge_tris) {
    if (tris.size() != 2) continue;
    if (!s.patch.empty() && s.patch[tris[0]] != s.patch[tris[1]]) continue;
    const double b = badness(tris[0], tris[1], e[0], e[1]);
    if (b < 0) continue;
    pairs.push_back({b, tris[0], tris[1]});
    partners[tris[0]].push_back(tris[1]);
    partners[tris[1]].push_back(tris[0]);
  }
  std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) { return x.bad < y.bad; });
  std::vector<int> mate(nt, -1);
  for (const Pair& p : pairs)
    if (mate[p.t1] < 0 && mate[p.t2] < 0) mate[p.t1] = p.t2, mate[p.t2] = p.t1;
  // Augmenting paths t - u = w - x: t and x unmatched, (u, w) matched; swap to (t, u) and (w, x).
  for (int t = 0; t < nt; ++t) {
    if (mate[t] >= 0) continue;
    for (int u : partners[t]) {
      const int w = mate[u];
      if (w < 0) {
        mate[t] = u, mate[u] = t;
        break;
      }
      bool done = false;
      for (int x : partners[w])
        if (x != u && x != t && mate[x] < 0) {
          mate[t] = u, mate[u] = t, mate[w] = x, mate[x] = w;
          done = true;
          break;
        }
      if (done) break;
    }
  }
  const auto matched = std::count_if(mate.begin(), mate.end(), [](int m) { return m >= 0; });
  return static_cast<double>(matched) / nt;
}

ResampleMeasures measure_resampling(const Surface& input, const ResampledBoundary& r, double h) {
  ResampleMeasures m;
  Surface copy = r.surface;
  const SurfaceReport report = check_surface(copy);
  m.min_angle = report.min_angle;
  m.genus = report.genus;
  m.input_pairing = quad_pairing_ratio(input);
  if (!r.resampled && !r.remeshed) {  // the input itself: no distance, the same pairing
    m.pairing = m.input_pairing;
    return m;
  }
  // Vertex-to-surface distances both ways (AABB trees): a lower bound of the Hausdorff distance that sees a vertex
  // of either surface straying from the other.
  const InsideTest on_new(r.surface), on_old(input);
  m.input_to_new = on_new.farthest(input.points) / h;
  m.new_to_input = on_old.farthest(r.surface.points) / h;
  m.pairing = quad_pairing_ratio(r.surface);
  return m;
}

std::string spacing_note(const ResampledBoundary& r) {
  char text[200];
  std::snprintf(text, sizeof text,
                "boundary spacing down to %.2f h where the surface bends (near %.6g, %.6g, %.6g), "
                "so that its chords stay within 0.15 h of it",
                r.min_step, r.min_step_at[0], r.min_step_at[1], r.min_step_at[2]);
  return text;
}

}  // namespace hexdom
