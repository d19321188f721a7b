// A closed triangulated surface: the input of the whole pipeline. Plain data, and its measures.
#pragma once
#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "hexdom/geometry.hpp"
#include "hexdom/groups.hpp"

namespace hexdom {

using Triangle = std::array<int, 3>;

// What a CAD model was and what reading it did (hexdom check prints it; the reports carry it).
struct CadInfo {
  std::string format;  // STEP, IGES, BREP
  std::string unit;    // the file's length unit (the coordinates are in it), "" when the file gives none
  std::size_t solids = 0, shells = 0, faces = 0, edges = 0, vertices = 0;
  std::vector<std::string> healing;  // what healing changed, a line each
  double volume = 0;                 // the model's own volume (OpenCASCADE's GProp)
};

// The exact geometry a triangulated surface was made from: its patches are the model's faces.
class ExactGeometry {
 public:
  virtual ~ExactGeometry() = default;
  // The point nearest p that lies on every listed patch: on that face (one), on an edge the faces share (two, or
  // more where solids meet along it), else on a vertex they share; p itself when they share nothing.
  virtual Point project(const Point& p, const std::vector<int>& patches) const = 0;
  // The larger principal curvature (1 / radius, its absolute value) of face `patch` at its point nearest p: 0 where
  // the face is flat, -1 where it cannot be measured (no such face, a singular point).
  virtual double curvature(const Point& p, int patch) const = 0;
  virtual const CadInfo& info() const = 0;
  // A face's own parametrisation. `parameters`: the (u, v) of the face's point nearest p (false where none), found
  // from `uv` as it is given when `from_uv` (Newton from there: a point near the last one asked);
  // `point_at`: the face's point at (u, v); `tangents`: the derivatives along u and along v there (false where the
  // parametrisation is singular, a sphere's pole); `periods`: the periods of u and v, 0 where one is not periodic.
  virtual bool parameters(const Point& p, int face, std::array<double, 2>& uv, bool from_uv = false) const = 0;
  virtual Point point_at(int face, const std::array<double, 2>& uv) const = 0;
  virtual bool tangents(int face, const std::array<double, 2>& uv, Vec3& along_u, Vec3& along_v) const = 0;
  virtual std::array<double, 2> periods(int face) const = 0;
};

struct Surface {
  std::vector<Point> points;
  std::vector<Triangle> triangles;
  // Per triangle, the patch (CAD face, or physical surface of a .msh) it came from; empty when the file had none.
  std::vector<int> patch;
  GroupNames patch_names;  // names of some of the patches
  // A part of several solids that share faces (a CAD model's): per patch id, the solids on either side of its
  // triangles — [0] the one they face out of, [1] the one they face into, -1 outside the part. Empty for one solid,
  // when the surface is closed and bounds it alone. src/surface/regions.cpp splits such a surface into its solids'.
  std::vector<std::array<int, 2>> patch_solids;
  GroupNames region_names;  // names of some of the solids, by region (from 0)
  // The model the triangles approximate (CAD input), none for a triangulated input; shared by copies.
  std::shared_ptr<const ExactGeometry> exact;
};

// The solids on either side of patch p (Surface::patch_solids); one solid, {0, -1}, when the surface has no sides.
inline std::array<int, 2> solids_of_patch(const Surface& s, int p) {
  return p >= 0 && static_cast<std::size_t>(p) < s.patch_solids.size() ? s.patch_solids[p] : std::array<int, 2>{0, -1};
}
// A face two solids share: inside the part.
inline bool shared_patch(const Surface& s, int p) {
  const std::array<int, 2> sides = solids_of_patch(s, p);
  return sides[0] >= 0 && sides[1] >= 0;
}

// Twice the area times the unit normal (right-handed in the triangle's vertex order).
inline Vec3 area_normal(const Surface& s, const Triangle& x) {
  return cross(s.points[x[1]] - s.points[x[0]], s.points[x[2]] - s.points[x[0]]);
}

// The unit normal, zero for a triangle of no area.
inline Vec3 unit_normal(const Surface& s, const Triangle& x) {
  const Vec3 n = area_normal(s, x);
  const double l = norm(n);
  return l > 0 ? (1.0 / l) * n : Vec3{0, 0, 0};
}

inline double triangle_area(const Surface& s, int t) { return 0.5 * norm(area_normal(s, s.triangles[t])); }

// The volume a closed, outward surface encloses, about the centre of its bounding box: about the origin, a part far
// from it loses its volume to cancellation. For several solids, their volume together: the faces they share count
// for none, the others outward from their solid.
inline double enclosed_volume(const Surface& s) {
  BoundingBox box;
  for (const Point& q : s.points) box.add(q);
  const Point c = 0.5 * (box.min + box.max);
  double volume = 0;
  for (std::size_t k = 0; k < s.triangles.size(); ++k) {
    const std::array<int, 2> sides = solids_of_patch(s, k < s.patch.size() ? s.patch[k] : 0);
    const double sign = sides[0] >= 0 && sides[1] >= 0 ? 0.0 : sides[0] >= 0 ? 1.0 : -1.0;
    const Triangle& t = s.triangles[k];
    volume += sign * det3(s.points[t[0]] - c, s.points[t[1]] - c, s.points[t[2]] - c) / 6;
  }
  return volume;
}

}  // namespace hexdom
