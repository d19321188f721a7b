// One patch of the boundary: its input triangles kept, or new points laid along the cross field in its
// parametrisation (the same queue as the volume's insertion) and a constrained Delaunay triangulation of them.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hexdom/error.hpp"
#include "insertion/point_grid.hpp"
#include "insertion/queue.hpp"
#include "resample/attempt.hpp"
#include "resample/patch_triangulation.hpp"
#include "resample/surface_delaunay.hpp"

namespace hexdom::resampling {

namespace {

// Where a sampled point lies in a patch: its triangle and barycentric coordinates.
struct OnPatch {
  int triangle;
  std::array<double, 3> bary;
};

std::array<double, 3> barycentric(const Point& q, const Point& a, const Point& b, const Point& c) {
  const Vec3 v0 = b - a, v1 = c - a, v2 = q - a;
  const double d00 = dot(v0, v0), d01 = dot(v0, v1), d11 = dot(v1, v1), d20 = dot(v2, v0), d21 = dot(v2, v1);
  const double den = d00 * d11 - d01 * d01;
  if (den == 0) return {1, 0, 0};
  const double v = (d11 * d20 - d01 * d21) / den, w = (d00 * d21 - d01 * d20) / den;
  return {1 - v - w, v, w};
}

// A patch's parametrisation, at its input vertices and at points on its triangles.
struct PatchUV {
  const Surface& s;
  const PatchMap& map;
  int p;

  P2 of_vertex(int v) const {
    const auto it = map.local.find(v);
    if (it == map.local.end())  // a curve said to border this patch does not touch it: the patches are inconsistent
      throw Error(ExitCode::meshing_failed, "patch " + std::to_string(p) + ": a curve on its border leaves it");
    return map.uv[it->second];
  }
  P2 on(const OnPatch& on) const {
    const Triangle& x = s.triangles[on.triangle];
    double u = 0, w = 0;
    for (int k = 0; k < 3; ++k) {
      const P2 q = of_vertex(x[k]);
      u += on.bary[k] * q.x();
      w += on.bary[k] * q.y();
    }
    return P2(u, w);
  }
};

// The patch's points (its curve points first, then those laid along the cross field), in the map and in space, and
// its border segments.
struct PatchPointSet {
  std::vector<int> ids;  // new point ids in this patch
  PatchPoints here;      // the same points in the map and in space
  std::map<int, std::size_t> slot;
  std::vector<std::array<int, 2>> constraints;  // border segments, as new point ids

  void add(int id, const P2& q, const Point& xyz) {
    if (slot.emplace(id, ids.size()).second) {
      ids.push_back(id);
      here.uv.push_back(q);
      here.xyz.push_back(xyz);
    }
  }
};

PatchPointSet border_points(const Attempt& a, int p, const PatchUV& uv) {
  PatchPointSet set;
  for (const Segment& g : a.segments) {
    if (!g.borders(p)) continue;
    for (int e : {g.a, g.b}) {
      const CurvePoint& c = a.points[e];
      set.add(e,
              c.a == c.b ? uv.of_vertex(c.a)
                         : P2((1 - c.t) * uv.of_vertex(c.a).x() + c.t * uv.of_vertex(c.b).x(),
                              (1 - c.t) * uv.of_vertex(c.a).y() + c.t * uv.of_vertex(c.b).y()),
              c.p);
    }
    set.constraints.push_back({g.a, g.b});
  }
  return set;
}

// The step on a patch: the mean length of its border segments. The curves are split into whole numbers of
// segments, a little off h; stepping by h would leave a seam where the rows from opposite sides meet. Input edges
// (around kept patches) say nothing about it.
double patch_step(const Attempt& a, int p) {
  double hp = 0;
  int sampled = 0;
  for (const Segment& g : a.segments)
    if (g.borders(p) && g.resampled) hp += norm(a.points[g.b].p - a.points[g.a].p), ++sampled;
  hp = sampled ? hp / sampled : a.h;
  if (!(hp > 0.5 * a.h && hp < 2 * a.h) && !(a.o.size_at && hp > 0 && hp < 2 * a.h)) hp = a.h;
  return hp;
}

// Closer to one of the patch's border segments than `limit`.
bool near_border(const Attempt& a, const PatchPointSet& set, const Point& q, double limit) {
  for (const auto& g : set.constraints) {
    const Point& A = a.points[g[0]].p;
    const Vec3 AB = a.points[g[1]].p - A;
    const double t = std::clamp(dot(q - A, AB) / std::max(1e-300, dot(AB, AB)), 0.0, 1.0);
    if (norm(q - (A + t * AB)) < limit) return true;
  }
  return false;
}

// A point laid on the patch's triangles, at `in_plane` in its map, put on the model's face when the map is the
// face's own (u, v): there, and at its (u, v) in the chart. Where the face's nearest point is farther than a quarter
// step (the triangles' chords are far finer than that), the point stays on the triangles.
std::pair<Point, P2> on_face(const Surface& s, const FaceChart& chart, const Point& q, const P2& in_plane,
                             double step) {
  if (chart.face < 1) return {q, in_plane};
  std::array<double, 2> uv = chart.to_face(in_plane);  // Newton from where the triangles put it
  if (!s.exact->parameters(q, chart.face, uv, true)) return {q, in_plane};
  const Point at = s.exact->point_at(chart.face, uv);
  if (!(norm(at - q) <= 0.25 * step)) return {q, in_plane};
  return {at, chart.to_plane(uv, in_plane)};
}

// Points laid along the cross field from the border inwards: each popped point spawns four at the local step along
// its cross (turned into the patch's tangent plane), projected onto the patch, kept when far enough from the others
// (in the cross's frame) and from the border.
void lay_points(Attempt& a, const std::vector<int>& tris, const PatchMap& map, const PatchUV& uv, PatchPointSet& set) {
  const Surface& s = a.s;
  const SurfaceCrossField& field = a.field;
  const double hp = patch_step(a, uv.p);
  std::vector<Tri3> tri3;
  for (int t : tris) {
    const Triangle& x = s.triangles[t];
    tri3.emplace_back(P3(s.points[x[0]][0], s.points[x[0]][1], s.points[x[0]][2]),
                      P3(s.points[x[1]][0], s.points[x[1]][1], s.points[x[1]][2]),
                      P3(s.points[x[2]][0], s.points[x[2]][1], s.points[x[2]][2]));
  }
  Tree tree(tri3.cbegin(), tri3.cend());
  tree.accelerate_distance_queries();
  std::vector<Point>& kept = set.here.xyz;  // this patch's points so far, for the exclusion test
  PointGrid near_kept(a.o.exclusion * hp);
  for (std::size_t i = 0; i < kept.size(); ++i) near_kept.add(kept[i], static_cast<int>(i));
  InsertionQueue queue(a.o.mode, a.o.seed);
  auto smooth_at = [&](const Point& q) { return field.smoothness[a.nearest_vertex.nearest(q)]; };
  auto push = [&](int k) { queue.push(k, smooth_at(kept[k])); };
  for (std::size_t k = 0; k < kept.size(); ++k) push(static_cast<int>(k));
  // The step where the patch curves: chords of length s on a radius R stray s^2 / 8R from it, kept under 0.15 h
  // by s <= sqrt(1.2 h R), down to half the patch's step at most.
  const std::vector<double> kappa = patch_curvature(s, tris, map);
  // With a size field the step starts from its spacing there (at most h) instead of the patch's step; the smallest
  // step is reported only without one, where a shortened step is the curvature's doing alone.
  auto step_at = [&](const Point& q) {
    const double base = a.o.size_at ? std::min(a.h, a.o.size_at(q)) : hp;
    const auto it = map.local.find(a.nearest_vertex.nearest(q));
    if (it == map.local.end() || !(kappa[it->second] > 0)) return base;
    const double step = std::clamp(std::sqrt(1.2 * a.h / kappa[it->second]), 0.5 * base, base);
    if (!a.o.size_at && step < base && step / a.h < a.out.min_step) a.out.min_step = step / a.h, a.out.min_step_at = q;
    return step;
  };
  // At a corner the vertex's cross is a compromise between its faces (at a box's corner it lies in the plane of the
  // mean normal, diagonal to every face): there the patch's points line up with one of its sharp edges at the
  // corner instead. On a coarse input (a box of two triangles a face) every vertex is a corner.
  std::map<int, int> corner_edge;  // corner vertex -> the other end of a sharp edge of the patch at it (the smallest)
  for (int t : tris)
    for (int k = 0; k < 3; ++k) {
      const int v = s.triangles[t][k];
      for (int w : {s.triangles[t][(k + 1) % 3], s.triangles[t][(k + 2) % 3]}) {
        if (!a.f.is_corner[v] || !std::binary_search(a.f.edges.begin(), a.f.edges.end(), edge_of(v, w))) continue;
        const auto [it, added] = corner_edge.emplace(v, w);
        if (!added) it->second = std::min(it->second, w);
      }
    }
  // The cross's first direction at input vertex v, in the tangent plane of normal nt: the patch's own triangle's
  // normal, as at a feature vertex the vertex normal is a compromise between the faces.
  auto first_direction = [&](int v, const Vec3& nt) {
    const auto corner = corner_edge.find(v);
    Vec3 t1 = corner != corner_edge.end() ? s.points[corner->second] - s.points[v] : field.d1[v];
    t1 = t1 - dot(t1, nt) * nt;
    if (corner == corner_edge.end() && norm(t1) < 0.3) t1 = field.d2[v] - dot(field.d2[v], nt) * nt;
    return unit(t1);
  };
  auto normal_at = [&](const std::pair<P3, std::vector<Tri3>::const_iterator>& hit) {
    return unit(area_normal(s, s.triangles[tris[static_cast<std::size_t>(hit.second - tri3.cbegin())]]));
  };
  while (!queue.empty()) {
    const Point q0 = kept[queue.pop()];
    const double step = step_at(q0);
    const Vec3 nt = normal_at(tree.closest_point_and_primitive(P3(q0[0], q0[1], q0[2])));
    const Vec3 t1 = first_direction(a.nearest_vertex.nearest(q0), nt);
    const Vec3 d[2] = {t1, cross(nt, t1)};
    for (const Vec3& dir : d)
      for (double sign : {-1.0, 1.0}) {
        const Point c = q0 + (sign * step) * dir;
        const auto hit = tree.closest_point_and_primitive(P3(c[0], c[1], c[2]));
        const Point q{hit.first.x(), hit.first.y(), hit.first.z()};
        if (norm(q - c) > 0.5 * step) continue;  // walked off the patch
        const double r = a.o.exclusion * step_at(q);
        const int vq = a.nearest_vertex.nearest(q);
        Vec3 a1 = field.d1[vq], a2 = field.d2[vq];
        if (corner_edge.count(vq)) {
          const Vec3 nq = normal_at(hit);
          a1 = first_direction(vq, nq), a2 = cross(nq, a1);
        }
        const bool close = near_kept.any(q, 1.5 * r, [&](int i) {
          const Vec3 dq = kept[i] - q;
          return std::fabs(dot(dq, a1)) < r && std::fabs(dot(dq, a2)) < r && norm(dq) < 1.5 * r;
        });
        if (close || near_border(a, set, q, 0.4 * r / a.o.exclusion)) continue;
        const int tri = tris[static_cast<std::size_t>(hit.second - tri3.cbegin())];
        const Triangle& x = s.triangles[tri];
        const OnPatch on{tri, barycentric(q, s.points[x[0]], s.points[x[1]], s.points[x[2]])};
        const auto [at, in_plane] = on_face(s, map.chart, q, uv.on(on), step);
        const int id = static_cast<int>(a.points.size());
        a.points.push_back({at, -1, -1, 0.0});
        a.smooth.push_back(smooth_at(at));
        a.order.push_back(a.inserted++);
        set.add(id, in_plane, at);  // into `kept` too
        near_kept.add(at, static_cast<int>(kept.size()) - 1);
        push(static_cast<int>(kept.size()) - 1);
      }
  }
}

// A sliver the input did not have (points of a seam's two sides, a border point next to a row) makes bad tets at
// the boundary: below 5 degrees and clearly below the input's own smallest angle there (three quarters of it: a
// curve point next to an input vertex can copy an input sliver to the last digits), the patch keeps its input.
// Returns why, or nothing.
std::string sliver_refusal(const Attempt& a, int p, const std::vector<int>& tris, const PatchTriangulation& tri,
                           const std::vector<int>& id_of) {
  double least = 4, least_input = 4;
  for (const auto& face : tri.faces)
    least = std::min(
        least, smallest_angle(a.points[id_of[face[0]]].p, a.points[id_of[face[1]]].p, a.points[id_of[face[2]]].p));
  for (int t : tris)
    least_input = std::min(least_input, smallest_angle(a.s.points[a.s.triangles[t][0]], a.s.points[a.s.triangles[t][1]],
                                                       a.s.points[a.s.triangles[t][2]]));
  if (!(least < std::min(0.75 * least_input, 5 * pi / 180))) return {};
  char text[120];
  std::snprintf(text, sizeof text, "patch %d would have a corner of %.2g degrees (its input: %.2g)", p,
                least * 180 / pi, least_input * 180 / pi);
  return text;
}

// Constrained Delaunay in the parametrisation. Where the rows of points leave a bump of the input between them
// (chords over a curved patch, long triangles along a border), the input vertices farther than max_deviation from
// the new faces become points too, the farthest under each face first. Candidates: the patch's input vertices off
// its border (a patch is bounded by sharp edges and seams, and both mark their vertices on_feature).
void triangulate(Attempt& a, const std::vector<int>& tris, const PatchMap& map, const PatchUV& uv, PatchPointSet& set) {
  const int p = uv.p;
  PatchPoints extras;
  std::vector<int> extra_vertex;
  for (const auto& g : set.constraints)
    set.here.constraints.push_back({static_cast<int>(set.slot[g[0]]), static_cast<int>(set.slot[g[1]])});
  for (std::size_t i = 0; i < map.global.size(); ++i)
    if (!a.f.on_feature[map.global[i]]) {
      extra_vertex.push_back(map.global[i]);
      extras.uv.push_back(map.uv[i]);
      extras.xyz.push_back(a.s.points[map.global[i]]);
    }
  PatchTriangulation tri = triangulate_patch(set.here, extras, a.o.max_deviation * a.h);
  // In a CAD face's own (u, v) the plane's Delaunay is not the surface's (a cone's angle scales with its radius).
  if (tri.why_not.empty() && map.chart.face >= 1) {
    const std::size_t n = set.here.uv.size();
    const auto in_plane = [&](int i) { return i < static_cast<int>(n) ? set.here.uv[i] : extras.uv[tri.added[i - n]]; };
    const auto in_space = [&](int i) {
      return i < static_cast<int>(n) ? set.here.xyz[i] : extras.xyz[tri.added[i - n]];
    };
    a.out.surface_flips += flip_to_surface_delaunay(tri.faces, in_plane, in_space, set.here.constraints);
  }
  if (!tri.why_not.empty()) {
    a.fail(p, "patch " + std::to_string(p) + " " + tri.why_not);
    a.unmapped.push_back(p);
    return;
  }
  std::vector<int> id_of(set.ids.begin(), set.ids.end());
  for (int e : tri.added) id_of.push_back(a.labelled_vertex_point(extra_vertex[static_cast<std::size_t>(e)]));
  if (const std::string why = sliver_refusal(a, p, tris, tri, id_of); !why.empty()) {
    a.fail(p, why);
    return;
  }
  a.out.added_input_vertices += tri.added.size();
  // Orientation: the parametrisation keeps or mirrors the outward side; one input triangle tells which.
  const Triangle& t0 = a.s.triangles[tris[0]];
  const bool flip = CGAL::orientation(uv.of_vertex(t0[0]), uv.of_vertex(t0[1]), uv.of_vertex(t0[2])) == CGAL::CLOCKWISE;
  for (const auto& face : tri.faces) {
    Triangle t{id_of[face[0]], id_of[face[1]], id_of[face[2]]};
    if (flip) std::swap(t[1], t[2]);
    a.result.push_back(t);
    a.result_patch.push_back(p);
  }
}

}  // namespace

void keep_patch(Attempt& a, int p, const std::vector<int>& tris) {
  for (int t : tris) {
    Triangle x;
    for (int k = 0; k < 3; ++k) x[k] = a.labelled_vertex_point(a.s.triangles[t][k]);
    a.result.push_back(x);
    a.result_patch.push_back(p);
  }
  ++a.out.kept_patches;
}

// The model's face every triangle of the patch lies on, or -1.
int face_of_patch(const Attempt& a, const std::vector<int>& tris) {
  if (!a.o.face_uv || !a.s.exact || a.o.model_face.size() != a.s.triangles.size() || tris.empty()) return -1;
  const int face = a.o.model_face[tris[0]];
  for (int t : tris)
    if (a.o.model_face[t] != face) return -1;
  return face;
}

void resample_patch(Attempt& a, int p, const std::vector<int>& tris) {
  PatchMap map;
  if (const std::string why = map_patch(a.s, tris, a.f.is_corner, map, face_of_patch(a, tris)); !why.empty()) {
    a.fail(p, "patch " + std::to_string(p) + " " + why);
    a.unmapped.push_back(p);
    return;
  }
  const PatchUV uv{a.s, map, p};
  PatchPointSet set = border_points(a, p, uv);
  if (set.constraints.empty()) {
    a.fail(p, "patch " + std::to_string(p) + " has no feature curve around it");
    return;
  }
  if (map.chart.face >= 1) ++a.out.face_maps;
  lay_points(a, tris, map, uv, set);
  triangulate(a, tris, map, uv, set);
}

}  // namespace hexdom::resampling
