#include "hexdom/quality.hpp"

#include <algorithm>
#include <cmath>

namespace hexdom {

double face_flux(const std::vector<Point>& pts, const int* v, int size, const Point& origin) {
  if (size == 3) {
    const Vec3 a = pts[v[0]] - origin, b = pts[v[1]] - origin, c = pts[v[2]] - origin;
    // x·n is constant on a plane: any vertex times the area vector.
    return 0.5 * det3(a, b - a, c - a);
  }
  const Vec3 a = pts[v[0]] - origin, b = pts[v[1]] - origin, c = pts[v[2]] - origin, d = pts[v[3]] - origin;
  // The integrand is of degree 2 in each parameter, so the 2-point Gauss rule is exact.
  const double g[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
  double sum = 0.0;
  for (double u : g) {
    for (double w : g) {
      const Vec3 x = ((1 - u) * (1 - w)) * a + (u * (1 - w)) * b + (u * w) * c + ((1 - u) * w) * d;
      const Vec3 xu = (1 - w) * (b - a) + w * (c - d);
      const Vec3 xw = (1 - u) * (d - a) + u * (c - b);
      sum += det3(x, xu, xw);
    }
  }
  return 0.25 * sum;
}

double cell_volume(const std::vector<Point>& pts, CellType type, const int* v) {
  const CellTopology& t = topology(type);
  // Measure from the first node: keeps the flux terms small and the sum accurate far from the origin.
  const Point origin = pts[v[0]];
  double sum = 0.0;
  for (int f = 0; f < t.faces; ++f) {
    int nodes[4];
    for (int k = 0; k < t.face[f].size; ++k) nodes[k] = v[t.face[f].v[k]];
    sum += face_flux(pts, nodes, t.face[f].size, origin);
  }
  return sum / 3.0;
}

double scaled_jacobian(const std::vector<Point>& pts, CellType type, const int* v) {
  const CellTopology& t = topology(type);
  double worst = HUGE_VAL;
  for (int i = 0; i < t.corners; ++i) {
    const auto& c = t.corner[i];
    const Point& p = pts[v[c[0]]];
    const Vec3 e1 = pts[v[c[1]]] - p, e2 = pts[v[c[2]]] - p, e3 = pts[v[c[3]]] - p;
    const double lengths = norm(e1) * norm(e2) * norm(e3);
    const double q = lengths > 0 ? det3(e1, e2, e3) / lengths : 0.0;
    worst = std::min(worst, q);
  }
  return std::clamp(worst * t.jacobian_scale, -1.0, 1.0);
}

}  // namespace hexdom
