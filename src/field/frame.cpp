#include "hexdom/frame.hpp"

#include <algorithm>

namespace hexdom {

Quaternion from_rotation_vector(const Vec3& v) {
  const double angle = norm(v);
  if (angle < 1e-12) return normalized({1.0, 0.5 * v[0], 0.5 * v[1], 0.5 * v[2]});
  const double s = std::sin(0.5 * angle) / angle;
  return {std::cos(0.5 * angle), s * v[0], s * v[1], s * v[2]};
}

Vec3 rotation_vector(const Quaternion& q0) {
  const Quaternion q = q0.w < 0 ? Quaternion{-q0.w, -q0.x, -q0.y, -q0.z} : q0;  // angle in [0, pi]
  const double s = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  if (s < 1e-12) return {2 * q.x, 2 * q.y, 2 * q.z};
  const double angle = 2.0 * std::atan2(s, q.w);
  return {angle * q.x / s, angle * q.y / s, angle * q.z / s};
}

Vec3 rotate(const Quaternion& q, const Vec3& v) {
  // v + 2 w (r x v) + 2 r x (r x v), r the vector part.
  const Vec3 r{q.x, q.y, q.z};
  const Vec3 t = 2.0 * cross(r, v);
  return v + q.w * t + cross(r, t);
}

Quaternion from_axes(const Vec3& u, const Vec3& v, const Vec3& w) {
  // Shepperd's method on the matrix with columns u, v, w.
  const double m00 = u[0], m11 = v[1], m22 = w[2];
  const double tr = m00 + m11 + m22;
  Quaternion q;
  if (tr > 0) {
    const double s = 2 * std::sqrt(1 + tr);
    q = {0.25 * s, (v[2] - w[1]) / s, (w[0] - u[2]) / s, (u[1] - v[0]) / s};
  } else if (m00 > m11 && m00 > m22) {
    const double s = 2 * std::sqrt(1 + m00 - m11 - m22);
    q = {(v[2] - w[1]) / s, 0.25 * s, (v[0] + u[1]) / s, (w[0] + u[2]) / s};
  } else if (m11 > m22) {
    const double s = 2 * std::sqrt(1 + m11 - m00 - m22);
    q = {(w[0] - u[2]) / s, (v[0] + u[1]) / s, 0.25 * s, (w[1] + v[2]) / s};
  } else {
    const double s = 2 * std::sqrt(1 + m22 - m00 - m11);
    q = {(u[1] - v[0]) / s, (w[0] + u[2]) / s, (w[1] + v[2]) / s, 0.25 * s};
  }
  return normalized(q);
}

std::array<Vec3, 3> axes(const Quaternion& q) {
  return {rotate(q, {1, 0, 0}), rotate(q, {0, 1, 0}), rotate(q, {0, 0, 1})};
}

const std::array<Quaternion, 24>& cube_symmetries() {
  static const std::array<Quaternion, 24> s = [] {
    std::array<Quaternion, 24> out;
    int n = 0;
    const double h = 0.5, r = std::sqrt(0.5);
    // Identity and the half turns about the axes.
    out[n++] = {1, 0, 0, 0};
    out[n++] = {0, 1, 0, 0};
    out[n++] = {0, 0, 1, 0};
    out[n++] = {0, 0, 0, 1};
    // Thirds of a turn about the diagonals.
    for (int sx : {-1, 1})
      for (int sy : {-1, 1})
        for (int sz : {-1, 1}) out[n++] = {h, sx * h, sy * h, sz * h};
    // Quarter turns about the axes, half turns about the face diagonals.
    for (int axis = 0; axis < 3; ++axis)
      for (int sign : {-1, 1}) {
        Quaternion q{r, 0, 0, 0};
        (axis == 0 ? q.x : axis == 1 ? q.y : q.z) = sign * r;
        out[n++] = q;
      }
    for (int a = 0; a < 3; ++a)
      for (int b = a + 1; b < 3; ++b)
        for (int sign : {-1, 1}) {
          Quaternion q{0, 0, 0, 0};
          double* c[3] = {&q.x, &q.y, &q.z};
          *c[a] = r;
          *c[b] = sign * r;
          out[n++] = q;
        }
    return out;
  }();
  return s;
}

Quaternion closest_representative(const Quaternion& a, const Quaternion& b) {
  // (r s).w = <r, conj(s)>: the symmetry e = conj(s) most aligned with r = conj(a) b, found in closed form among the
  // three families of the cube group (as in frame_distance), then b s = b conj(e).
  const Quaternion r = conjugate(a) * b;
  const double c[4] = {r.w, r.x, r.y, r.z};
  const double m[4] = {std::fabs(c[0]), std::fabs(c[1]), std::fabs(c[2]), std::fabs(c[3])};
  int i1 = 0;
  for (int k = 1; k < 4; ++k)
    if (m[k] > m[i1]) i1 = k;
  int i2 = i1 == 0 ? 1 : 0;
  for (int k = 0; k < 4; ++k)
    if (k != i1 && m[k] > m[i2]) i2 = k;
  const double one = m[i1], half = 0.5 * (m[0] + m[1] + m[2] + m[3]), pair = (m[i1] + m[i2]) * std::sqrt(0.5);
  double e[4] = {0, 0, 0, 0};
  auto sign = [](double x) { return x < 0 ? -1.0 : 1.0; };
  if (one >= half && one >= pair) {
    e[i1] = sign(c[i1]);
  } else if (half >= pair) {
    for (int k = 0; k < 4; ++k) e[k] = 0.5 * sign(c[k]);
  } else {
    e[i1] = sign(c[i1]) * std::sqrt(0.5);
    e[i2] = sign(c[i2]) * std::sqrt(0.5);
  }
  return b * conjugate(Quaternion{e[0], e[1], e[2], e[3]});
}

double frame_distance(const Quaternion& a, const Quaternion& b) {
  const Quaternion r = conjugate(a) * b;
  // |w| of r*s over the symmetries s is |<r, conj(s)>|: the largest of the three families below.
  // The largest and second largest |component| without a sort: this is the inner loop of the smoothing.
  const double a0 = std::fabs(r.w), a1 = std::fabs(r.x), a2 = std::fabs(r.y), a3 = std::fabs(r.z);
  const double hi01 = std::max(a0, a1), lo01 = std::min(a0, a1), hi23 = std::max(a2, a3), lo23 = std::min(a2, a3);
  const double first = std::max(hi01, hi23), second = std::max(std::min(hi01, hi23), std::max(lo01, lo23));
  const double best = std::max({first, 0.5 * (a0 + a1 + a2 + a3), (first + second) * std::sqrt(0.5)});
  return 2.0 * std::acos(std::min(1.0, best));
}

double paper_frame_distance(const Quaternion& a, const Quaternion& b) {
  // Work in a's frame: b's axes expressed there, compared with the identity frame (e_x, e_y, e_z).
  const Quaternion rel = conjugate(a) * b;
  const std::array<Vec3, 3> c = axes(rel);
  double best = HUGE_VAL;
  for (int k = 0; k < 3; ++k) {
    const Vec3& u = c[k];
    // alpha1: the smallest angle taking u onto +-e_x.
    const double alpha1 = std::acos(std::min(1.0, std::fabs(u[0])));
    // The minimal rotation taking u to +-e_x, applied to another axis, leaves it in the y-z plane; alpha2 is its
    // angle to the nearest of +-e_y, +-e_z.
    const Vec3 target{u[0] >= 0 ? 1.0 : -1.0, 0, 0};
    Vec3 axis = cross(u, target);
    const double s = norm(axis);
    Quaternion rot{1, 0, 0, 0};
    if (s > 1e-12) rot = from_rotation_vector((alpha1 / s) * axis);
    const Vec3 v = rotate(rot, c[(k + 1) % 3]);
    const double a2 = std::min(std::acos(std::min(1.0, std::fabs(v[1]))), std::acos(std::min(1.0, std::fabs(v[2]))));
    best = std::min(best, alpha1 + a2);
  }
  return best;
}

}  // namespace hexdom
