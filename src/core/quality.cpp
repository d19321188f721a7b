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

bool zero_volume(const std::vector<Point>& pts, CellType type, const int* v, double volume) {
  BoundingBox own;
  for (int k = 0; k < node_count(type); ++k) own.add(pts[v[k]]);
  const double d = own.diagonal();
  return std::fabs(volume) <= 1e-12 * d * d * d;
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

MovingVertexQuality::MovingVertexQuality(const std::vector<Point>& pts, CellType type, const int* v, int slot)
    : nodes_(node_count(type)), slot_(slot) {
  const CellTopology& t = topology(type);
  corners_ = t.corners;
  scale_ = t.jacobian_scale;
  for (int k = 0; k < nodes_; ++k)
    if (k != slot) p_[k] = pts[v[k]];
  for (int i = 0; i < corners_; ++i) {
    Corner& c = corner_[i];
    std::copy(t.corner[i].begin(), t.corner[i].end(), c.node);
    c.moving = -1;
    for (int j = 0; j < 4; ++j)
      if (c.node[j] == slot) c.moving = j;
    if (c.moving == 0) continue;
    const Point& p = p_[c.node[0]];
    for (int j = 1; j <= 3; ++j)
      if (j != c.moving) c.e[j - 1] = p_[c.node[j]] - p, c.length[j - 1] = norm(c.e[j - 1]);
    if (c.moving < 0) {
      const double lengths = c.length[0] * c.length[1] * c.length[2];
      c.q = lengths > 0 ? det3(c.e[0], c.e[1], c.e[2]) / lengths : 0.0;
    }
  }
}

double MovingVertexQuality::at(const Point& x) const {
  // |x - p_k|, each once: an edge's length is the same to the bit from either end (a - b is exactly -(b - a)).
  double to[8];
  bool known[8] = {};
  auto length_to = [&](int k) {
    if (!known[k]) to[k] = norm(x - p_[k]), known[k] = true;
    return to[k];
  };
  double worst = HUGE_VAL;
  for (int i = 0; i < corners_; ++i) {
    const Corner& c = corner_[i];
    double q = c.q;
    if (c.moving == 0) {
      const Vec3 e1 = p_[c.node[1]] - x, e2 = p_[c.node[2]] - x, e3 = p_[c.node[3]] - x;
      const double lengths = length_to(c.node[1]) * length_to(c.node[2]) * length_to(c.node[3]);
      q = lengths > 0 ? det3(e1, e2, e3) / lengths : 0.0;
    } else if (c.moving > 0) {
      const Vec3 e = x - p_[c.node[0]];
      const double l = length_to(c.node[0]);
      double lengths = 0, det = 0;
      switch (c.moving) {  // the product and the determinant in scaled_jacobian's order
        case 1:
          lengths = l * c.length[1] * c.length[2], det = det3(e, c.e[1], c.e[2]);
          break;
        case 2:
          lengths = c.length[0] * l * c.length[2], det = det3(c.e[0], e, c.e[2]);
          break;
        default:
          lengths = c.length[0] * c.length[1] * l, det = det3(c.e[0], c.e[1], e);
      }
      q = lengths > 0 ? det / lengths : 0.0;
    }
    worst = std::min(worst, q);
  }
  return std::clamp(worst * scale_, -1.0, 1.0);
}

namespace {
// The cosine of the fold of quad a-b-c-d along its diagonal a-c (2 when a triangle is degenerate: a fold of 180).
double fold_cosine(const std::vector<Point>& p, int o, int x, int y, int z) {
  const Vec3 n1 = cross(p[x] - p[o], p[y] - p[o]), n2 = cross(p[y] - p[o], p[z] - p[o]);
  const double l = norm(n1) * norm(n2);
  return l > 0 ? std::clamp(dot(n1, n2) / l, -1.0, 1.0) : 2.0;
}
double fold_degrees(double cosine) { return cosine > 1 ? 180.0 : std::acos(cosine) * 180.0 / pi; }
}  // namespace

double quad_fold_degrees(const std::vector<Point>& p, int a, int b, int c, int d) {
  return std::max(fold_degrees(fold_cosine(p, a, b, c, d)), fold_degrees(fold_cosine(p, b, c, d, a)));
}

bool quad_folds_more_than(const std::vector<Point>& p, int a, int b, int c, int d, const FoldLimit& fold) {
  // Decided on the cosine unless it is within 1e-9 of the limit's, where the angle itself decides: the answer is
  // that of quad_fold_degrees(...) > degrees to the bit, without an arc cosine for almost every quad.
  const double limit = fold.cosine;
  const double first = fold_cosine(p, a, b, c, d);
  if (std::isnan(first)) return false;  // quad_fold_degrees's std::max keeps a first angle that is NaN
  for (const double cosine : {first, fold_cosine(p, b, c, d, a)}) {
    if (cosine > 1) {
      if (180.0 > fold.degrees) return true;
    } else if (cosine < limit - 1e-9) {
      return true;
    } else if (!(cosine > limit + 1e-9) && fold_degrees(cosine) > fold.degrees) {
      return true;
    }
  }
  return false;
}

double hex_jacobian_lower_bound(const std::vector<Point>& pts, const int* v) {
  const Point* x[8];
  for (int k = 0; k < 8; ++k) x[k] = &pts[v[k]];
  // det J at u, v, w in {0, 1/2, 1}, then per direction to Bernstein form: c0 = f(0), c1 = 2 f(1/2) - (f(0) + f(1)) /
  // 2, c2 = f(1).
  double c[3][3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) {
        const double a = 0.5 * i, b = 0.5 * j, w = 0.5 * k;
        const Vec3 xu = ((1 - b) * (1 - w)) * (*x[1] - *x[0]) + (b * (1 - w)) * (*x[2] - *x[3]) +
                        ((1 - b) * w) * (*x[5] - *x[4]) + (b * w) * (*x[6] - *x[7]);
        const Vec3 xv = ((1 - a) * (1 - w)) * (*x[3] - *x[0]) + (a * (1 - w)) * (*x[2] - *x[1]) +
                        ((1 - a) * w) * (*x[7] - *x[4]) + (a * w) * (*x[6] - *x[5]);
        const Vec3 xw = ((1 - a) * (1 - b)) * (*x[4] - *x[0]) + (a * (1 - b)) * (*x[5] - *x[1]) +
                        ((1 - a) * b) * (*x[7] - *x[3]) + (a * b) * (*x[6] - *x[2]);
        c[i][j][k] = det3(xu, xv, xw);
      }
  auto to_bernstein = [](double& f0, double& fh, double& f1) { fh = 2 * fh - 0.5 * (f0 + f1); };
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 3; ++k) to_bernstein(c[0][j][k], c[1][j][k], c[2][j][k]);
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) to_bernstein(c[i][0][k], c[i][1][k], c[i][2][k]);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) to_bernstein(c[i][j][0], c[i][j][1], c[i][j][2]);
  double least = HUGE_VAL;
  for (const auto& plane : c)
    for (const auto& row : plane)
      for (double x0 : row) least = std::min(least, x0);
  return least;
}

}  // namespace hexdom
