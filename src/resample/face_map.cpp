// A patch mapped by its CAD face's own parametrisation, as the paper meshes each face in its (u, v) plane: the
// vertices' (u, v) on the face, unwrapped across a periodic face's seam, and the plane made near-isometric at the
// patch's middle by the face's first fundamental form (exactly so on a plane or a cylinder).
#include <CGAL/boost/graph/helpers.h>

#include <cmath>
#include <queue>

#include "resample/patch_map.hpp"

namespace hexdom::resampling {

namespace {

// The period of `value` taken nearest `near` (no change where the parameter is not periodic).
double nearest_period(double value, double near, double period) {
  return period > 0 ? value + period * std::round((near - value) / period) : value;
}

}  // namespace

std::array<double, 2> FaceChart::to_face(const P2& q) const {
  const double v = middle[1] + q.y() / c;
  return {middle[0] + (q.x() - b * (v - middle[1])) / a, v};
}

P2 FaceChart::to_plane(const std::array<double, 2>& uv, const P2& near) const {
  // Each parameter's period nearest `near`'s.
  const std::array<double, 2> at = to_face(near);
  const double u = nearest_period(uv[0], at[0], periods[0]), v = nearest_period(uv[1], at[1], periods[1]);
  return P2(a * (u - middle[0]) + b * (v - middle[1]), c * (v - middle[1]));
}

bool face_map(const Surface& s, const Mesh& mesh, const std::vector<int>& global, int face,
              Mesh::Property_map<Mesh::Vertex_index, P2>& map, FaceChart& chart) {
  const ExactGeometry& model = *s.exact;
  const std::size_t n = global.size();
  std::vector<std::array<double, 2>> uv(n);
  for (std::size_t i = 0; i < n; ++i)
    if (!model.parameters(s.points[global[i]], face, uv[i])) return false;
  // Unwrapped along the patch's edges from its first vertex: a disk, so every path gives the same shift.
  const std::array<double, 2> periods = model.periods(face);
  std::vector<char> seen(n, 0);
  std::queue<Mesh::Vertex_index> next;
  next.push(*mesh.vertices().begin());
  seen[next.front().idx()] = 1;
  while (!next.empty()) {
    const Mesh::Vertex_index v = next.front();
    next.pop();
    for (Mesh::Vertex_index w : CGAL::vertices_around_target(mesh.halfedge(v), mesh)) {
      if (seen[w.idx()]) continue;
      seen[w.idx()] = 1;
      for (int k = 0; k < 2; ++k) uv[w.idx()][k] = nearest_period(uv[w.idx()][k], uv[v.idx()][k], periods[k]);
      next.push(w);
    }
  }
  // The chart at the middle of the patch's (u, v) box: the Cholesky factor of the first fundamental form there.
  std::array<double, 2> lo = uv[0], hi = uv[0];
  for (const auto& q : uv)
    for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], q[k]), hi[k] = std::max(hi[k], q[k]);
  chart.face = face;
  chart.periods = periods;
  chart.middle = {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])};
  Vec3 su, sv;
  if (!model.tangents(face, chart.middle, su, sv)) return false;
  const double E = dot(su, su), F = dot(su, sv), G = dot(sv, sv);
  if (!(E > 0) || !(G - F * F / E > 0)) return false;
  chart.a = std::sqrt(E), chart.b = F / chart.a, chart.c = std::sqrt(G - F * F / E);
  for (auto vd : mesh.vertices()) {
    const auto& q = uv[vd.idx()];
    map[vd] =
        P2(chart.a * (q[0] - chart.middle[0]) + chart.b * (q[1] - chart.middle[1]), chart.c * (q[1] - chart.middle[1]));
  }
  // Every triangle turning the same way: a fold of the face's parametrisation in the patch is refused.
  return turns_one_way(mesh, map);
}

}  // namespace hexdom::resampling
