#include "optimize/mobility.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace hexdom::optimization {

AroundVertex cells_around(const MixedMesh& m) {
  return AroundVertex(m.points.size(), [&](auto&& emit) {
    for (std::size_t i = 0; i < m.cells.size(); ++i)
      for (int k = 0; k < node_count(m.cells[i].type); ++k) emit(m.cells[i].v[k], static_cast<int>(i));
  });
}

// The un-normalised normal of a boundary face (a quad's from its diagonals).
Vec3 face_normal(const std::vector<Point>& p, const CellFace& f) {
  if (f.size == 3) return cross(p[f.nodes[1]] - p[f.nodes[0]], p[f.nodes[2]] - p[f.nodes[0]]);
  return cross(p[f.nodes[2]] - p[f.nodes[0]], p[f.nodes[3]] - p[f.nodes[1]]);
}

Facing facing(const std::vector<Point>& p, const FaceMatching& faces, const AroundVertex& boundary_at, std::size_t v) {
  Facing f;
  for (std::size_t k = boundary_at.off[v]; k < boundary_at.off[v + 1]; ++k)
    f.normal = f.normal + unit(face_normal(p, faces.boundary[boundary_at.at[k]]));
  f.normal = unit(f.normal);
  for (std::size_t k = boundary_at.off[v]; k < boundary_at.off[v + 1]; ++k)
    f.least_cos = std::min(f.least_cos, dot(unit(face_normal(p, faces.boundary[boundary_at.at[k]])), f.normal));
  return f;
}

namespace {

// The vertices of the faces two solids share stay: moved, they would take the face off the model.
void pin_shared_faces(const MixedMesh& m, std::vector<Mobility>& mob) {
  for (const CellFace& f : faces_between_regions(m.cells))
    for (int k = 0; k < f.size; ++k) mob[f.nodes[k]] = Mobility::fixed;
}

// The two ends of the feature curve's edges at v when v is on one curve between two patches, straight through it
// within `straight_degrees`, each patch's faces at v within `smooth_degrees` of their mean; else {-1, -1}.
std::array<int, 2> curve_through(const MixedMesh& m, const FaceMatching& faces, const AroundVertex& boundary_at,
                                 const std::map<std::array<int, 4>, int>& patch_of, std::size_t v) {
  std::map<int, std::set<int>> patches_at;  // per vertex joined to v by a face's edge: the patches of those faces
  std::map<int, Vec3> mean;
  for (std::size_t k = boundary_at.off[v]; k < boundary_at.off[v + 1]; ++k) {
    const CellFace& f = faces.boundary[boundary_at.at[k]];
    const auto it = patch_of.find(f.key);
    if (it == patch_of.end()) return {-1, -1};
    mean[it->second] = mean[it->second] + unit(face_normal(m.points, f));
    const int i =
        static_cast<int>(std::find(f.nodes.begin(), f.nodes.begin() + f.size, static_cast<int>(v)) - f.nodes.begin());
    for (int x : {f.nodes[(i + 1) % f.size], f.nodes[(i + f.size - 1) % f.size]}) patches_at[x].insert(it->second);
  }
  if (mean.size() != 2) return {-1, -1};
  const double cos_smooth = std::cos(smooth_degrees * pi / 180.0);
  for (std::size_t k = boundary_at.off[v]; k < boundary_at.off[v + 1]; ++k) {
    const CellFace& f = faces.boundary[boundary_at.at[k]];
    if (dot(unit(face_normal(m.points, f)), unit(mean[patch_of.at(f.key)])) < cos_smooth) return {-1, -1};
  }
  std::vector<int> ends;
  for (const auto& [x, patches] : patches_at)
    if (patches.size() == 2) ends.push_back(x);
  if (ends.size() != 2) return {-1, -1};
  const Vec3 in = m.points[v] - m.points[ends[0]], out = m.points[ends[1]] - m.points[v];
  if (!(norm(in) > 0 && norm(out) > 0) || dot(in, out) < std::cos(straight_degrees * pi / 180.0) * norm(in) * norm(out))
    return {-1, -1};
  return {ends[0], ends[1]};
}

}  // namespace

// The point of the polyline a, v, b nearest x.
Point on_polyline(const Point& a, const Point& v, const Point& b, const Point& x) {
  auto on_segment = [&](const Point& p, const Point& q) {
    const Vec3 d = q - p;
    const double t = std::clamp(dot(x - p, d) / std::max(dot(d, d), 1e-300), 0.0, 1.0);
    return p + t * d;
  };
  const Point s = on_segment(a, v), t = on_segment(v, b);
  return norm(x - s) <= norm(x - t) ? s : t;
}

// What each vertex may do. Inside: on no face that only one cell has (found from the cells, not from `m.boundary`,
// so a mesh whose boundary list is missing cannot have its boundary moved). On the surface: every boundary face at it
// listed in `m.boundary` with one patch, within `smooth_degrees` of their mean direction, no hanging quad at it. On
// a curve: as curve_through says (`ends` given the curve's two neighbours); a corner, or a vertex where the curve
// turns, stays.
std::vector<Mobility> mobility(const MixedMesh& m, const FaceMatching& faces, const AroundVertex& boundary_at,
                               std::vector<std::array<int, 2>>& ends, bool curves) {
  std::vector<Mobility> mob(m.points.size(), Mobility::inside);
  std::map<std::array<int, 4>, int> patch_of;
  for (const BoundaryFace& f : m.boundary) patch_of.emplace(face_key(f.v.data(), f.size), f.patch);
  for (const CellFace& f : faces.boundary)
    for (int k = 0; k < f.size; ++k) mob[f.nodes[k]] = Mobility::on_surface;
  for (const CellFace& f : faces.hanging_quads)
    for (int k = 0; k < f.size; ++k) mob[f.nodes[k]] = Mobility::fixed;
  pin_shared_faces(m, mob);
  const double cos_smooth = std::cos(smooth_degrees * pi / 180.0);
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    if (mob[v] != Mobility::on_surface) continue;
    int patch = -1;
    bool one_patch = true;
    for (std::size_t k = boundary_at.off[v]; k < boundary_at.off[v + 1]; ++k) {
      const auto it = patch_of.find(faces.boundary[boundary_at.at[k]].key);
      one_patch = one_patch && it != patch_of.end() && (patch < 0 || it->second == patch);
      if (it != patch_of.end()) patch = it->second;
    }
    if (one_patch && facing(m.points, faces, boundary_at, v).least_cos >= cos_smooth) continue;
    mob[v] = Mobility::fixed;
    if (one_patch || !curves) continue;
    ends[v] = curve_through(m, faces, boundary_at, patch_of, v);
    if (ends[v][0] >= 0) mob[v] = Mobility::on_curve;
  }
  return mob;
}

}  // namespace hexdom::optimization
