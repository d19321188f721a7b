#include "hexdom/boundary_resample.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/nearest.hpp"
#include "core/topology.hpp"
#include "hexdom/error.hpp"
#include "hexdom/validate.hpp"
#include "insertion/point_grid.hpp"
#include "insertion/queue.hpp"
#include "resample/patch_cuts.hpp"
#include "resample/patch_map.hpp"
#include "resample/patch_triangulation.hpp"

namespace hexdom {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;
using P2 = K::Point_2;
using Mesh = CGAL::Surface_mesh<P3>;
using Tri3 = K::Triangle_3;
using TriIt = std::vector<Tri3>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<K, TriIt>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

struct CurvePoint {
  Point p;
  int a, b;  // the input edge it lies on (a == b at an input vertex)
  double t;  // position along it
};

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

// One attempt with the patches marked in `keep` (numbered after the seams) keeping their input triangles and the
// curves around them their input vertices. Patches found unusable are listed in `failed` (resampled is then false),
// those whose map failed (no map, or a border that crosses itself or two points at one place in it) also in
// `unmapped`: the caller cuts those into charts, keeps the others, and tries again.
ResampledBoundary resample_patches(const Surface& s, const FeatureGraph& f, const SurfaceCrossField& field,
                                   const ResampleOptions& o, const std::vector<char>& keep, std::vector<int>& failed,
                                   std::vector<int>& unmapped) {
  ResampledBoundary out;
  out.surface = s;
  failed.clear();
  unmapped.clear();
  auto fail = [&](int p, const std::string& why) {
    if (failed.empty()) out.why_not = why;
    failed.push_back(p);
  };
  const double h = o.size;
  const int nt = static_cast<int>(s.triangles.size());

  // Edge -> triangles, to know which patches a curve separates.
  std::map<Edge, std::vector<int>> edge_tris = triangles_at_edges(s.triangles);

  // 1. Feature curves: a whole number of near-equal segments of length about h; their end vertices are kept.
  std::vector<CurvePoint> points;  // curve points first, then patch points (as CurvePoint with a = -1)
  std::map<int, int> at_vertex;    // input vertex -> new point
  struct Segment {
    int a, b;  // new points
    int patch[2];
    bool resampled;  // false: an input edge (the curve borders a kept patch)
  };
  std::vector<Segment> segments;
  auto vertex_point = [&](int v) {
    const auto [it, fresh] = at_vertex.emplace(v, static_cast<int>(points.size()));
    if (fresh) points.push_back({s.points[v], v, v, 0.0});
    return it->second;
  };
  for (const auto& chain : f.curves) {
    if (chain.size() < 2) continue;
    std::vector<double> acc{0.0};
    for (std::size_t i = 1; i < chain.size(); ++i)
      acc.push_back(acc.back() + norm(s.points[chain[i]] - s.points[chain[i - 1]]));
    const resampling::CurveSegments cut = resampling::curve_segments(s, chain, acc.back(), h);
    const int n = cut.count;
    if (cut.bent && acc.back() / n / h < out.min_step)
      out.min_step = acc.back() / n / h, out.min_step_at = s.points[chain[0]];
    const auto& tris = edge_tris[{std::min(chain[0], chain[1]), std::max(chain[0], chain[1])}];
    const int pa = f.patch[tris[0]], pb = tris.size() > 1 ? f.patch[tris[1]] : pa;
    if (keep[pa] || keep[pb]) {  // a kept patch's border stays as it is, on both sides
      for (std::size_t i = 1; i < chain.size(); ++i)
        segments.push_back({vertex_point(chain[i - 1]), vertex_point(chain[i]), {pa, pb}, false});
      continue;
    }
    int prev = vertex_point(chain.front());
    std::size_t seg = 1;
    for (int k = 1; k < n; ++k) {
      const double target = acc.back() * k / n;
      while (seg + 1 < acc.size() && acc[seg] < target) ++seg;
      const double t = (target - acc[seg - 1]) / std::max(1e-300, acc[seg] - acc[seg - 1]);
      const int a = chain[seg - 1], b = chain[seg];
      const int id = static_cast<int>(points.size());
      points.push_back({(1 - t) * s.points[a] + t * s.points[b], a, b, t});
      segments.push_back({prev, id, {pa, pb}, true});
      prev = id;
    }
    segments.push_back({prev, vertex_point(chain.back()), {pa, pb}, true});
  }
  out.curve_points = points.size();

  // Per patch: its triangles, a parametrisation, the points laid along the cross field, a triangulation.
  std::vector<std::vector<int>> patch_tris(f.patch_count);
  for (int t = 0; t < nt; ++t) patch_tris[f.patch[t]].push_back(t);
  const NearestPoints nearest_vertex(s.points);
  std::vector<Triangle> result;
  std::vector<int> result_patch;
  std::vector<double> smooth(points.size(), 1.0);
  std::vector<int> order(points.size(), -1);
  int inserted = 0;

  for (int p = 0; p < f.patch_count; ++p) {
    const auto& tris = patch_tris[p];
    if (keep[p]) {  // its input triangles, on the input vertices of its border
      for (int t : tris) {
        Triangle x;
        for (int k = 0; k < 3; ++k) {
          const std::size_t before = points.size();
          x[k] = vertex_point(s.triangles[t][k]);
          if (points.size() > before) smooth.push_back(field.smoothness[s.triangles[t][k]]), order.push_back(-1);
        }
        result.push_back(x);
        result_patch.push_back(p);
      }
      ++out.kept_patches;
      continue;
    }
    resampling::PatchMap map;
    if (const std::string why = resampling::map_patch(s, tris, f.is_corner, map); !why.empty()) {
      fail(p, "patch " + std::to_string(p) + " " + why);
      unmapped.push_back(p);
      continue;
    }
    const std::map<int, int>& local = map.local;
    const std::vector<P2>& uv = map.uv;
    auto uv_of_vertex = [&](int v) {
      const auto it = local.find(v);
      if (it == local.end())  // a curve said to border this patch does not touch it: the patches are inconsistent
        throw Error(ExitCode::meshing_failed, "patch " + std::to_string(p) + ": a curve on its border leaves it");
      return uv[it->second];
    };
    auto uv_on = [&](const OnPatch& on) {
      const Triangle& x = s.triangles[on.triangle];
      double u = 0, w = 0;
      for (int k = 0; k < 3; ++k) {
        const P2 q = uv_of_vertex(x[k]);
        u += on.bary[k] * q.x();
        w += on.bary[k] * q.y();
      }
      return P2(u, w);
    };

    // The patch's points: its curve points, then points laid along the cross field.
    std::vector<int> ids;          // new point ids in this patch
    resampling::PatchPoints here;  // the same points in the map and in space, and the border's segments
    std::map<int, std::size_t> slot;
    auto add = [&](int id, const P2& q) {
      if (slot.emplace(id, ids.size()).second) {
        ids.push_back(id);
        here.uv.push_back(q);
        here.xyz.push_back(points[id].p);
      }
    };
    std::vector<std::array<int, 2>> constraints;
    for (const Segment& g : segments) {
      if (g.patch[0] != p && g.patch[1] != p) continue;
      for (int e : {g.a, g.b}) {
        const CurvePoint& c = points[e];
        add(e, c.a == c.b ? uv_of_vertex(c.a)
                          : P2((1 - c.t) * uv_of_vertex(c.a).x() + c.t * uv_of_vertex(c.b).x(),
                               (1 - c.t) * uv_of_vertex(c.a).y() + c.t * uv_of_vertex(c.b).y()));
      }
      constraints.push_back({g.a, g.b});
    }
    if (constraints.empty()) {
      fail(p, "patch " + std::to_string(p) + " has no feature curve around it");
      continue;
    }
    // The step on this patch: the mean length of its border segments. The curves are split into whole numbers of
    // segments, a little off h; stepping by h would leave a seam where the rows from opposite sides meet.
    // Input edges (around kept patches) say nothing about it.
    double hp = 0;
    int sampled = 0;
    for (const Segment& g : segments)
      if ((g.patch[0] == p || g.patch[1] == p) && g.resampled) hp += norm(points[g.b].p - points[g.a].p), ++sampled;
    hp = sampled ? hp / sampled : h;
    if (!(hp > 0.5 * h && hp < 2 * h)) hp = h;
    std::vector<Tri3> tri3;
    for (int t : tris) {
      const Triangle& x = s.triangles[t];
      tri3.emplace_back(P3(s.points[x[0]][0], s.points[x[0]][1], s.points[x[0]][2]),
                        P3(s.points[x[1]][0], s.points[x[1]][1], s.points[x[1]][2]),
                        P3(s.points[x[2]][0], s.points[x[2]][1], s.points[x[2]][2]));
    }
    Tree tree(tri3.cbegin(), tri3.cend());
    tree.accelerate_distance_queries();
    std::vector<Point>& kept = here.xyz;  // this patch's points so far, for the exclusion test
    PointGrid near_kept(o.exclusion * hp);
    for (std::size_t i = 0; i < kept.size(); ++i) near_kept.add(kept[i], static_cast<int>(i));
    InsertionQueue queue(o.mode, o.seed);
    auto smooth_at = [&](const Point& q) { return field.smoothness[nearest_vertex.nearest(q)]; };
    auto push = [&](int k) { queue.push(k, smooth_at(kept[k])); };
    for (std::size_t k = 0; k < kept.size(); ++k) push(static_cast<int>(k));
    // The step where the patch curves: chords of length s on a radius R stray s^2 / 8R from it, kept under 0.15 h
    // (the issue asks 0.2 h) by s <= sqrt(1.2 h R), down to half the patch's step at most.
    const std::vector<double> kappa = resampling::patch_curvature(s, tris, map);
    auto step_at = [&](const Point& q) {
      const auto it = local.find(nearest_vertex.nearest(q));
      if (it == local.end() || !(kappa[it->second] > 0)) return hp;
      const double step = std::clamp(std::sqrt(1.2 * h / kappa[it->second]), 0.5 * hp, hp);
      if (step < hp && step / h < out.min_step) out.min_step = step / h, out.min_step_at = q;
      return step;
    };
    while (!queue.empty()) {
      const int k = queue.pop();
      const Point q0 = kept[k];
      const int vtx = nearest_vertex.nearest(q0);
      const double step = step_at(q0);
      // The cross of the nearest input vertex, turned into this patch's tangent plane: at a feature vertex the
      // vertex normal is a compromise between the faces, the patch's own triangle normal is not.
      const auto at = tree.closest_point_and_primitive(P3(q0[0], q0[1], q0[2]));
      const Triangle& tq = s.triangles[tris[static_cast<std::size_t>(at.second - tri3.cbegin())]];
      const Vec3 nt = unit(area_normal(s, tq));
      Vec3 t1 = field.d1[vtx] - dot(field.d1[vtx], nt) * nt;
      if (norm(t1) < 0.3) t1 = field.d2[vtx] - dot(field.d2[vtx], nt) * nt;
      t1 = unit(t1);
      const Vec3 d[2] = {t1, cross(nt, t1)};
      for (const Vec3& dir : d)
        for (double sign : {-1.0, 1.0}) {
          const Point c = q0 + (sign * step) * dir;
          const auto hit = tree.closest_point_and_primitive(P3(c[0], c[1], c[2]));
          const Point q{hit.first.x(), hit.first.y(), hit.first.z()};
          if (norm(q - c) > 0.5 * step) continue;  // walked off the patch
          const double r = o.exclusion * step_at(q);
          const int vq = nearest_vertex.nearest(q);
          const Vec3 a1 = field.d1[vq], a2 = field.d2[vq];
          const bool close = near_kept.any(q, 1.5 * r, [&](int i) {
            const Vec3 d = kept[i] - q;
            return std::fabs(dot(d, a1)) < r && std::fabs(dot(d, a2)) < r && norm(d) < 1.5 * r;
          });
          if (close) continue;
          // Not too close to the patch's border between its samples.
          bool near_border = false;
          for (const auto& g : constraints) {
            const Point& A = points[g[0]].p;
            const Vec3 AB = points[g[1]].p - A;
            const double t = std::clamp(dot(q - A, AB) / std::max(1e-300, dot(AB, AB)), 0.0, 1.0);
            if (norm(q - (A + t * AB)) < 0.4 * r / o.exclusion) {
              near_border = true;
              break;
            }
          }
          if (near_border) continue;
          const int tri = tris[static_cast<std::size_t>(hit.second - tri3.cbegin())];
          const Triangle& x = s.triangles[tri];
          const OnPatch on{tri, barycentric(q, s.points[x[0]], s.points[x[1]], s.points[x[2]])};
          const int id = static_cast<int>(points.size());
          points.push_back({q, -1, -1, 0.0});
          smooth.push_back(smooth_at(q));
          order.push_back(inserted++);
          add(id, uv_on(on));  // into `kept` too
          near_kept.add(q, static_cast<int>(kept.size()) - 1);
          push(static_cast<int>(kept.size()) - 1);
        }
    }
    // Constrained Delaunay in the parametrisation. Where the rows of points leave a bump of the input between them
    // (chords over a curved patch, long triangles along a border), the input vertices farther than max_deviation
    // (0.2 h, the bound) from the new faces become points too, the farthest under each face first.
    // Candidates: the patch's input vertices off its border (a patch is bounded by sharp edges and seams, and
    // both mark their vertices on_feature).
    resampling::PatchPoints extras;
    std::vector<int> extra_vertex;
    for (const auto& g : constraints)
      here.constraints.push_back({static_cast<int>(slot[g[0]]), static_cast<int>(slot[g[1]])});
    for (std::size_t i = 0; i < map.global.size(); ++i)
      if (!f.on_feature[map.global[i]]) {
        extra_vertex.push_back(map.global[i]);
        extras.uv.push_back(uv[i]);
        extras.xyz.push_back(s.points[map.global[i]]);
      }
    const resampling::PatchTriangulation tri = resampling::triangulate_patch(here, extras, o.max_deviation * h);
    if (!tri.why_not.empty()) {
      fail(p, "patch " + std::to_string(p) + " " + tri.why_not);
      unmapped.push_back(p);
      continue;
    }
    std::vector<int> id_of(ids.begin(), ids.end());
    for (int e : tri.added) {
      const int v = extra_vertex[static_cast<std::size_t>(e)];
      const std::size_t before = points.size();
      id_of.push_back(vertex_point(v));
      if (points.size() > before) smooth.push_back(field.smoothness[v]), order.push_back(-1);
    }
    // A sliver the input did not have (points of a seam's two sides, a border point next to a row) makes bad tets
    // at the boundary: below 5 degrees and clearly below the input's own smallest angle there (three quarters of it:
    // a curve point next to an input vertex can copy an input sliver to the last digits), the patch keeps its input.
    double least = 4, least_input = 4;
    for (const auto& face : tri.faces)
      least =
          std::min(least, smallest_angle(points[id_of[face[0]]].p, points[id_of[face[1]]].p, points[id_of[face[2]]].p));
    for (int t : tris)
      least_input = std::min(least_input, smallest_angle(s.points[s.triangles[t][0]], s.points[s.triangles[t][1]],
                                                         s.points[s.triangles[t][2]]));
    if (least < std::min(0.75 * least_input, 5 * pi / 180)) {
      char text[120];
      std::snprintf(text, sizeof text, "patch %d would have a corner of %.2g degrees (its input: %.2g)", p,
                    least * 180 / pi, least_input * 180 / pi);
      fail(p, text);
      continue;
    }
    out.added_input_vertices += tri.added.size();
    // Orientation: the parametrisation keeps or mirrors the outward side; one input triangle tells which.
    const Triangle& t0 = s.triangles[tris[0]];
    const bool flip =
        CGAL::orientation(uv_of_vertex(t0[0]), uv_of_vertex(t0[1]), uv_of_vertex(t0[2])) == CGAL::CLOCKWISE;
    for (const auto& face : tri.faces) {
      Triangle t{id_of[face[0]], id_of[face[1]], id_of[face[2]]};
      if (flip) std::swap(t[1], t[2]);
      result.push_back(t);
      result_patch.push_back(p);
    }
  }
  out.patch_points = points.size() - out.curve_points;
  if (!failed.empty()) return out;

  Surface r;
  for (const CurvePoint& c : points) r.points.push_back(c.p);
  r.triangles = result;
  r.patch = result_patch;
  Surface check = r;
  const SurfaceReport report = check_surface(check);

  const long chi_in = static_cast<long>(s.points.size()) - static_cast<long>(edge_tris.size()) + nt;
  const long chi_out =
      static_cast<long>(report.vertices) - static_cast<long>(report.edges) + static_cast<long>(report.triangles);
  if (report.valid() && chi_in != chi_out) {
    out.why_not = "the resampled boundary changed the topology (Euler characteristic " + std::to_string(chi_in) +
                  " -> " + std::to_string(chi_out) + ")";
    out.surface = s;
    return out;
  }
  if (!report.valid() || report.flipped_triangles != 0) {
    // Defects on resampled patches: those keep their input next time. On kept patches alone: nothing to try.
    for (int t : report.defective)
      if (!keep[result_patch[t]]) failed.push_back(result_patch[t]);
    std::sort(failed.begin(), failed.end());
    failed.erase(std::unique(failed.begin(), failed.end()), failed.end());
    out.why_not =
        "the resampled boundary is not a valid solid (" +
        (report.valid() ? std::to_string(report.flipped_triangles) + " triangles the wrong way" : report.refusal) + ")";
    out.surface = s;
    return out;
  }
  // Chords at spacing h cut into curved parts (gear teeth, small fillets): past the tolerance the input is better.
  double volume_in = 0;
  for (const Triangle& t : s.triangles) volume_in += det3(s.points[t[0]], s.points[t[1]], s.points[t[2]]) / 6;
  const double change = (report.volume - volume_in) / volume_in;
  if (!(std::fabs(change) <= o.max_volume_change)) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "the resampled boundary would change the volume by %+.2f %% (more than %.2g %%): "
                  "h is coarse for the curvature, try a smaller --size",
                  100 * change, 100 * o.max_volume_change);
    out.why_not = text;
    out.surface = s;
    // Which patches moved it: each one's share of the enclosed volume, before and after (about a common centre; the
    // borders moved a little too, so this is an estimate). The ones that moved it most, in the direction it moved,
    // keep their input next time: as many as bring the estimate within half the tolerance (many small holes each
    // move it a little).
    BoundingBox box;
    for (const Point& q : s.points) box.add(q);
    const Point c = 0.5 * (box.min + box.max);
    std::vector<double> delta(f.patch_count, 0.0);
    auto share = [&](const Surface& x, const Triangle& t) {
      return det3(x.points[t[0]] - c, x.points[t[1]] - c, x.points[t[2]] - c) / 6;
    };
    for (int t = 0; t < nt; ++t) delta[f.patch[t]] -= share(s, s.triangles[t]);
    for (std::size_t t = 0; t < r.triangles.size(); ++t) delta[r.patch[t]] += share(r, r.triangles[t]);
    const double sign = change > 0 ? 1.0 : -1.0;
    std::vector<int> movers;
    for (int p = 0; p < f.patch_count; ++p)
      if (!keep[p] && sign * delta[p] > 0) movers.push_back(p);
    std::stable_sort(movers.begin(), movers.end(), [&](int a, int b) { return sign * delta[a] > sign * delta[b]; });
    double left = report.volume - volume_in;
    for (int p : movers) {
      if (std::fabs(left) <= 0.5 * o.max_volume_change * std::fabs(volume_in)) break;
      failed.push_back(p);
      left -= delta[p];
    }
    std::sort(failed.begin(), failed.end());
    return out;
  }
  out.resampled = true;
  out.surface = std::move(r);
  out.smoothness = std::move(smooth);
  out.order = std::move(order);
  return out;
}

}  // namespace

// Patches the resampling cannot handle keep their input triangles (and the curves around them their input vertices);
// the others are resampled. When nothing can be resampled, or the whole fails a global check (topology, volume), the
// input is kept, saying why; it never fails the run.
ResampledBoundary resample_boundary(const Surface& s, const FeatureGraph& features, const SurfaceCrossField& field,
                                    const ResampleOptions& o) {
  FeatureGraph f = features;
  ResampledBoundary out;
  try {
    std::size_t seams = add_seams(s, f) + add_charts(s, f, o.size);
    const int nt = static_cast<int>(s.triangles.size());
    std::vector<double> tri_area(nt);
    double total_area = 0;
    for (int t = 0; t < nt; ++t) total_area += tri_area[t] = triangle_area(s, t);
    std::vector<char> keep(f.patch_count, 0);
    auto kept_share = [&] {
      double kept = 0;
      for (int t = 0; t < nt; ++t) kept += keep[f.patch[t]] ? tri_area[t] : 0.0;
      return total_area > 0 ? kept / total_area : 0.0;
    };
    // Per triangle: its patch is a chart already (the patches are numbered anew when some are cut).
    std::vector<char> charted_tri(nt, 0);
    std::vector<int> failed, unmapped;
    std::string first_reason;
    bool given_up = false;
    // A patch whose map fails — a thread's flank winding round the screw unrolls onto itself — is cut into charts a
    // few h across (when larger than two), which do not wind; a chart that fails, or a patch failing for another
    // reason (a sliver, the volume), keeps its input. Each round charts or keeps at least one more patch: it ends.
    for (;;) {
      out = resample_patches(s, f, field, o, keep, failed, unmapped);
      if (first_reason.empty()) first_reason = out.why_not;
      if (out.resampled || failed.empty()) break;
      std::vector<double> area(f.patch_count, 0.0);
      std::vector<char> charted(f.patch_count, 0), split(f.patch_count, 0);
      for (int t = 0; t < nt; ++t) area[f.patch[t]] += tri_area[t], charted[f.patch[t]] |= charted_tri[t];
      const double chart_area = (default_chart_size * o.size) * (default_chart_size * o.size);
      bool splitting = false;
      for (int p : failed) {
        const bool map_failed = std::binary_search(unmapped.begin(), unmapped.end(), p);
        if (map_failed && !charted[p] && area[p] > 2 * chart_area)
          split[p] = 1, splitting = true;
        else
          keep[p] = 1;
      }
      if (splitting) {
        std::vector<char> kept_tri(nt);  // carried across the renumbering
        for (int t = 0; t < nt; ++t) kept_tri[t] = keep[f.patch[t]], charted_tri[t] |= split[f.patch[t]];
        seams += add_charts(s, f, o.size, split);
        keep.assign(f.patch_count, 0);
        for (int t = 0; t < nt; ++t) keep[f.patch[t]] = kept_tri[t];
      } else if (std::count(keep.begin(), keep.end(), 1) == f.patch_count) {
        break;
      }
      // Patches are only ever added to the kept ones: past max_kept_area the whole input will be kept, so the
      // rounds left would be spent for nothing (refined_elephant: 27 -> 15 s, cheese 5.2 -> 3.7 s).
      if (kept_share() > o.max_kept_area) {
        given_up = true;
        out.kept_patches = static_cast<std::size_t>(std::count(keep.begin(), keep.end(), 1));
        failed.clear();
        break;
      }
    }
    out.seams = seams;
    out.kept_area = kept_share();
    // A boundary that is mostly input triangles with a few resampled patches meshes worse than the input alone
    // (measured on the real parts: docs/BENCHMARKS.md): past max_kept_area the input is kept whole.
    if ((out.resampled || given_up) && out.kept_area > o.max_kept_area) {
      char text[200];
      std::snprintf(text, sizeof text,
                    "%s %.0f %% of the area could be resampled (%zu of %d patches keep their "
                    "input, first: %s)",
                    given_up ? "at most" : "only", 100 * (1 - out.kept_area), out.kept_patches, f.patch_count,
                    first_reason.c_str());
      ResampledBoundary whole;  // the input, with what was tried
      whole.surface = s;
      whole.seams = seams;
      whole.kept_area = out.kept_area;
      whole.kept_patches = out.kept_patches;
      whole.why_not = text;
      out = std::move(whole);
    }
    if (!out.resampled) {
      out.surface = s;
      if (out.why_not.empty() || !failed.empty()) out.why_not = first_reason;
    } else if (out.kept_patches > 0) {
      out.why_not = std::to_string(out.kept_patches) + " of " + std::to_string(f.patch_count) +
                    " patches keep their input triangles (first: " + first_reason + ")";
    }
  } catch (const Error& e) {
    if (e.code() != ExitCode::meshing_failed) throw;
    out = ResampledBoundary{};
    out.surface = s;
    out.why_not = e.what();
  }
  return out;
}

std::vector<double> boundary_spacing(const Surface& surface, const FeatureGraph& features, double h) {
  const std::size_t n = surface.points.size();
  std::vector<double> sum(n, 0.0);
  std::vector<int> count(n, 0);
  for (const auto& curve : features.curves) {
    // Only curves of three segments or more say what the lattice should fit: a short curve is one segment of
    // whatever length it has.
    if (curve.size() < 4) continue;
    for (std::size_t i = 0; i + 1 < curve.size(); ++i) {
      const double l = norm(surface.points[curve[i + 1]] - surface.points[curve[i]]);
      for (int v : {curve[i], curve[i + 1]}) sum[v] += l, ++count[v];
    }
  }
  // Rounding a curve of at least 3 h to whole segments changes the spacing by a sixth at most; more means the
  // resampling had to do something else there, and h is the better guess.
  auto clamp = [h](double s) { return std::clamp(s, 0.8 * h, 1.25 * h); };
  std::vector<Point> on_curve;
  std::vector<double> curve_spacing;
  for (std::size_t v = 0; v < n; ++v)
    if (count[v] > 0) on_curve.push_back(surface.points[v]), curve_spacing.push_back(clamp(sum[v] / count[v]));
  if (on_curve.empty()) return std::vector<double>(n, h);
  const NearestPoints nearest(on_curve);
  std::vector<double> spacing(n);
  for (std::size_t v = 0; v < n; ++v)
    spacing[v] = count[v] > 0 ? clamp(sum[v] / count[v]) : curve_spacing[nearest.nearest(surface.points[v])];
  return spacing;
}

}  // namespace hexdom
