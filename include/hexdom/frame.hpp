// A frame: three orthonormal directions defined up to the 24 rotations of the cube, stored as a unit quaternion
// (the rotation taking the x, y, z axes onto one representative). Plain data and small inline algebra.
#pragma once
#include <array>
#include <cmath>

#include "hexdom/geometry.hpp"

namespace hexdom {

struct Quaternion {
  double w = 1, x = 0, y = 0, z = 0;
};

inline Quaternion operator*(const Quaternion& a, const Quaternion& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
inline Quaternion conjugate(const Quaternion& q) { return {q.w, -q.x, -q.y, -q.z}; }
inline Quaternion normalized(const Quaternion& q) {
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}

// The rotation by |v| radians about v (the exponential map) and back (the logarithm, angle in [0, pi]).
Quaternion from_rotation_vector(const Vec3& v);
Vec3 rotation_vector(const Quaternion& q);
Vec3 rotate(const Quaternion& q, const Vec3& v);

// The frame whose axes are the columns (u, v, w), which must be orthonormal and right-handed.
Quaternion from_axes(const Vec3& u, const Vec3& v, const Vec3& w);
std::array<Vec3, 3> axes(const Quaternion& q);

// The 24 rotations of the cube.
const std::array<Quaternion, 24>& cube_symmetries();

// The symmetry s minimising the angle of conj(a) * b * s, i.e. b's representative closest to a.
Quaternion closest_representative(const Quaternion& a, const Quaternion& b);

// Distance between two frames: the smallest rotation angle from one to the other over the 24 symmetries, in
// radians, in [0, ~62.8 deg]. Closed form: no loop over the symmetries.
double frame_distance(const Quaternion& a, const Quaternion& b);

// The paper's estimator (section 3.2): align one axis (the rotation alpha1 taking u to e_x, up to sign), then the
// other two about it (alpha2), minimum of alpha1 + alpha2 over the three choices of axis. Compares b to a.
double paper_frame_distance(const Quaternion& a, const Quaternion& b);

}  // namespace hexdom
