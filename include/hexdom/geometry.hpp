// Points and the few vector operations every stage needs. Plain std::array so that headers stay light;
// stages that want Eigen or CGAL convert at their own boundary.
#pragma once
#include <array>
#include <cmath>
#include <vector>

namespace hexdom {

using Point = std::array<double, 3>;
using Vec3 = std::array<double, 3>;

inline constexpr double pi = 3.14159265358979323846;

inline Vec3 operator-(const Point& a, const Point& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline Vec3 operator/(const Vec3& a, double s) { return {a[0] / s, a[1] / s, a[2] / s}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 unit(const Vec3& v) {  // the zero vector stays zero
  const double l = norm(v);
  return l > 0 ? (1.0 / l) * v : Vec3{0, 0, 0};
}
inline double det3(const Vec3& a, const Vec3& b, const Vec3& c) { return dot(a, cross(b, c)); }
// The smallest corner angle of the triangle abc, in radians (0 when it has a zero-length side).
inline double smallest_angle(const Point& a, const Point& b, const Point& c) {
  const Point* p[3] = {&a, &b, &c};
  double least = 4.0;
  for (int k = 0; k < 3; ++k) {
    const Vec3 u = *p[(k + 1) % 3] - *p[k], w = *p[(k + 2) % 3] - *p[k];
    const double lu = norm(u), lw = norm(w);
    if (!(lu > 0 && lw > 0)) return 0.0;
    least = std::fmin(least, std::acos(std::fmax(-1.0, std::fmin(1.0, dot(u, w) / (lu * lw)))));
  }
  return least;
}

struct BoundingBox {
  Point min{HUGE_VAL, HUGE_VAL, HUGE_VAL};
  Point max{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  void add(const Point& p) {
    for (int k = 0; k < 3; ++k) {
      min[k] = std::fmin(min[k], p[k]);
      max[k] = std::fmax(max[k], p[k]);
    }
  }
  double diagonal() const { return norm(max - min); }
  Point centre() const { return {0.5 * (min[0] + max[0]), 0.5 * (min[1] + max[1]), 0.5 * (min[2] + max[2])}; }
};

// Drops the points no element refers to, numbering the rest in order of first use, and renumbers the elements
// (any containers of int indices). Returns the old-to-new map (-1 for a dropped point).
template <class Elements>
std::vector<int> compact_points(std::vector<Point>& points, Elements& elements) {
  std::vector<int> remap(points.size(), -1);
  std::vector<Point> used;
  for (auto& element : elements)
    for (int& v : element) {
      if (remap[v] < 0) {
        remap[v] = static_cast<int>(used.size());
        used.push_back(points[v]);
      }
      v = remap[v];
    }
  points = std::move(used);
  return remap;
}

}  // namespace hexdom
