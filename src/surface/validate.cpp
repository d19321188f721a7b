// Surface validation. Counting is ours (it needs the counts for the messages); orientation repair and the
// self-intersection test are CGAL's (Polygon_mesh_processing, exact predicates).
#include "hexdom/validate.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/topology.hpp"
#include "hexdom/error.hpp"
#include "hexdom/regions.hpp"

namespace hexdom {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using KPoint = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<KPoint>;

// One record per triangle side: undirected key, direction, triangle.
struct Side {
  int lo, hi;
  bool forward;  // lo -> hi in the triangle's order
  int tri;
};

std::vector<Side> sorted_sides(const Surface& s) {
  std::vector<Side> sides;
  sides.reserve(3 * s.triangles.size());
  for (int t = 0; t < static_cast<int>(s.triangles.size()); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = s.triangles[t][k], b = s.triangles[t][(k + 1) % 3];
      if (a != b) sides.push_back({std::min(a, b), std::max(a, b), a < b, t});
    }
  std::sort(sides.begin(), sides.end(),
            [](const Side& x, const Side& y) { return std::tie(x.lo, x.hi, x.tri) < std::tie(y.lo, y.hi, y.tri); });
  return sides;
}

// Vertices with exactly the same coordinates are one vertex (STL and many OFF writers repeat them).
std::size_t weld_vertices(Surface& s) {
  std::vector<int> order(s.points.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return s.points[a] != s.points[b] ? s.points[a] < s.points[b] : a < b; });
  std::vector<int> same(s.points.size());
  std::size_t merged = 0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const bool repeat = i > 0 && s.points[order[i]] == s.points[order[i - 1]];
    same[order[i]] = repeat ? same[order[i - 1]] : order[i];
    merged += repeat;
  }
  for (Triangle& t : s.triangles)
    for (int& v : t) v = same[v];
  return merged;
}

void drop_unused_vertices(Surface& s, SurfaceReport& r) {
  const std::size_t before = s.points.size();
  compact_points(s.points, s.triangles);
  r.unused_vertices = before - s.points.size();
}

void measure(const Surface& s, SurfaceReport& r) {
  for (const Point& p : s.points) r.box.add(p);
  const Point o = 0.5 * (r.box.min + r.box.max);
  double min_angle = pi, volume = 0.0, area = 0.0;
  for (const Triangle& t : s.triangles) {
    const Vec3 n = area_normal(s, t);
    area += 0.5 * norm(n);
    volume += det3(s.points[t[0]] - o, s.points[t[1]] - o, s.points[t[2]] - o) / 6.0;
    min_angle = std::min(min_angle, smallest_angle(s.points[t[0]], s.points[t[1]], s.points[t[2]]));
  }
  r.min_angle = min_angle * 180.0 / pi;
  r.volume = volume;
  r.area = area;
}

void count_edges(const Surface& s, SurfaceReport& r, UnionFind& components) {
  const std::vector<Side> sides = sorted_sides(s);
  for (std::size_t i = 0; i < sides.size();) {
    std::size_t j = i + 1;
    while (j < sides.size() && sides[j].lo == sides[i].lo && sides[j].hi == sides[i].hi) ++j;
    ++r.edges;
    const std::size_t n = j - i;
    if (n == 1)
      ++r.boundary_edges;
    else if (n > 2)
      ++r.non_manifold_edges;
    else if (sides[i].forward == sides[i + 1].forward)
      ++r.misoriented_edges;
    if (n != 2)
      for (std::size_t k = i; k < j; ++k) r.defective.push_back(sides[k].tri);
    for (std::size_t k = i + 1; k < j; ++k) components.unite(sides[i].tri, sides[k].tri);
    i = j;
  }
}

// A vertex is non-manifold when the triangles around it form more than one fan (joined across shared edges).
std::size_t count_non_manifold_vertices(const Surface& s, std::vector<int>& defective) {
  std::vector<std::vector<int>> around(s.points.size());
  for (int t = 0; t < static_cast<int>(s.triangles.size()); ++t)
    for (int v : s.triangles[t]) around[v].push_back(t);
  std::size_t count = 0;
  for (int v = 0; v < static_cast<int>(s.points.size()); ++v) {
    const auto& fan = around[v];
    if (fan.size() < 2) continue;
    UnionFind uf(fan.size());
    for (std::size_t a = 0; a < fan.size(); ++a)
      for (std::size_t b = a + 1; b < fan.size(); ++b) {
        int shared = 0;
        for (int x : s.triangles[fan[a]])
          for (int y : s.triangles[fan[b]]) shared += (x == y && x != v);
        if (shared > 0) uf.unite(static_cast<int>(a), static_cast<int>(b));
      }
    for (std::size_t a = 1; a < fan.size(); ++a)
      if (uf.find(static_cast<int>(a)) != 0) {
        ++count;
        defective.insert(defective.end(), fan.begin(), fan.end());
        break;
      }
  }
  return count;
}

void count_degenerate(const Surface& s, SurfaceReport& r) {
  std::vector<std::pair<std::array<int, 3>, int>> keys;
  keys.reserve(s.triangles.size());
  for (int i = 0; i < static_cast<int>(s.triangles.size()); ++i) {
    const Triangle& t = s.triangles[i];
    const KPoint a(s.points[t[0]][0], s.points[t[0]][1], s.points[t[0]][2]);
    const KPoint b(s.points[t[1]][0], s.points[t[1]][1], s.points[t[1]][2]);
    const KPoint c(s.points[t[2]][0], s.points[t[2]][1], s.points[t[2]][2]);
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || CGAL::collinear(a, b, c))
      ++r.degenerate_triangles, r.defective.push_back(i);
    std::array<int, 3> k = t;
    std::sort(k.begin(), k.end());
    keys.emplace_back(k, i);
  }
  std::sort(keys.begin(), keys.end());
  for (std::size_t i = 1; i < keys.size(); ++i)
    if (keys[i].first == keys[i - 1].first)
      ++r.duplicate_triangles, r.defective.push_back(keys[i].second), r.defective.push_back(keys[i - 1].second);
}

std::size_t count_sharp_edges(const Surface& s, double feature_angle) {
  const std::vector<Side> sides = sorted_sides(s);
  const double cos_limit = std::cos(feature_angle * pi / 180.0);
  std::size_t sharp = 0;
  for (std::size_t i = 0; i + 1 < sides.size(); ++i) {
    if (sides[i].lo != sides[i + 1].lo || sides[i].hi != sides[i + 1].hi) continue;
    const Vec3 n1 = area_normal(s, s.triangles[sides[i].tri]), n2 = area_normal(s, s.triangles[sides[i + 1].tri]);
    const double l = norm(n1) * norm(n2);
    if (l > 0 && dot(n1, n2) / l < cos_limit) ++sharp;
  }
  return sharp;
}

Mesh to_cgal(const Surface& s) {
  std::vector<KPoint> points;
  points.reserve(s.points.size());
  for (const Point& p : s.points) points.emplace_back(p[0], p[1], p[2]);
  std::vector<std::array<std::size_t, 3>> polygons;
  polygons.reserve(s.triangles.size());
  for (const Triangle& t : s.triangles) polygons.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
  Mesh mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  return mesh;
}

// Consistent orientation (CGAL's soup orientation), then outward for outer shells and inward for cavities.
void repair_orientation(Surface& s, SurfaceReport& r) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  std::vector<KPoint> points;
  for (const Point& p : s.points) points.emplace_back(p[0], p[1], p[2]);
  std::vector<std::vector<std::size_t>> polygons;
  for (const Triangle& t : s.triangles) polygons.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
  PMP::orient_polygon_soup(points, polygons);
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  PMP::orient_to_bound_a_volume(mesh);
  std::size_t t = 0;
  for (Mesh::Face_index f : mesh.faces()) {
    Triangle tri;
    int k = 0;
    for (Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) tri[k++] = static_cast<int>(v);
    // The face keeps its index; only its order may have been reversed.
    std::array<int, 3> a = tri, b = s.triangles[t];
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    if (a != b) throw Error(ExitCode::internal, "orientation repair renumbered the surface");
    const bool same = (tri[0] == s.triangles[t][0] && tri[1] == s.triangles[t][1]) ||
                      (tri[0] == s.triangles[t][1] && tri[1] == s.triangles[t][2]) ||
                      (tri[0] == s.triangles[t][2] && tri[1] == s.triangles[t][0]);
    if (!same) ++r.flipped_triangles, r.defective.push_back(static_cast<int>(t));
    s.triangles[t++] = tri;
  }
}

void find_self_intersections(const Surface& s, SurfaceReport& r) {
  const Mesh mesh = to_cgal(s);
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  // In parallel on a part's surface; a small one (the recombination's cavities, tens of triangles, checked by the
  // hundred) costs more in tasks than in tests.
  constexpr std::size_t parallel_from = 4096;
  if (s.triangles.size() >= parallel_from)
    CGAL::Polygon_mesh_processing::self_intersections<CGAL::Parallel_if_available_tag>(mesh, std::back_inserter(pairs));
  else
    CGAL::Polygon_mesh_processing::self_intersections<CGAL::Sequential_tag>(mesh, std::back_inserter(pairs));
  r.self_intersections = pairs.size();
  for (const auto& [f, g] : pairs)
    r.defective.push_back(static_cast<int>(f)), r.defective.push_back(static_cast<int>(g));
  // The parallel search returns pairs in any order: report the smallest, so that messages are reproducible.
  for (const auto& [f, g] : pairs) {
    std::pair<int, int> p(std::min<int>(f, g), std::max<int>(f, g));
    if (r.intersecting_pair.first < 0 || p < r.intersecting_pair) r.intersecting_pair = p;
  }
}

std::string plural(std::size_t n, const std::string& what) {
  std::string word = what;
  if (n != 1) {
    if (word.size() >= 6 && word.compare(word.size() - 6, 6, "vertex") == 0)
      word.replace(word.size() - 2, 2, "ices");
    else
      word += "s";
  }
  return std::to_string(n) + " " + word;
}

bool refused_for_self_intersections(const Surface& s, SurfaceReport& r) {
  find_self_intersections(s, r);
  if (r.self_intersections > 0)
    r.refusal = "self-intersecting: " + plural(r.self_intersections, "pair") +
                " of triangles cross (first: " + std::to_string(r.intersecting_pair.first) + " and " +
                std::to_string(r.intersecting_pair.second) + ")";
  return r.self_intersections > 0;
}

// Vertices repeated at the same coordinates merged and unused ones dropped (the repairs that keep every triangle's
// patch and orientation); what was done, for the report.
std::vector<std::string> weld(Surface& s, SurfaceReport& r) {
  std::vector<std::string> repairs;
  const std::size_t welded = weld_vertices(s);
  if (welded > 0) repairs.push_back("merged " + plural(welded, "vertex") + " repeated at the same coordinates");
  drop_unused_vertices(s, r);
  r.unused_vertices -= welded;
  if (r.unused_vertices > 0) repairs.push_back("removed " + plural(r.unused_vertices, "unused vertex"));
  return repairs;
}

SurfaceReport check_and_repair(Surface& s, const CheckOptions& options) {
  SurfaceReport r;
  r.repairs = weld(s, r);
  r.vertices = s.points.size();
  r.triangles = s.triangles.size();
  measure(s, r);
  if (!std::isfinite(r.box.diagonal()) || !std::isfinite(r.area) || !std::isfinite(r.volume)) {
    r.refusal = "coordinates too large to measure (the bounding box, area or volume overflows a double)";
    return r;
  }
  UnionFind components(s.triangles.size());
  count_edges(s, r, components);
  count_degenerate(s, r);
  r.non_manifold_vertices = (r.non_manifold_edges == 0) ? count_non_manifold_vertices(s, r.defective) : 0;
  for (int t = 0; t < static_cast<int>(s.triangles.size()); ++t) r.components += components.find(t) == t;

  if (r.degenerate_triangles > 0)
    r.refusal = plural(r.degenerate_triangles, "degenerate triangle") + " (zero area or repeated vertex)";
  else if (r.duplicate_triangles > 0)
    r.refusal = plural(r.duplicate_triangles, "duplicate triangle");
  else if (r.boundary_edges > 0)
    r.refusal = "not closed: " + plural(r.boundary_edges, "boundary edge");
  else if (r.non_manifold_edges > 0)
    r.refusal = "not manifold: " + plural(r.non_manifold_edges, "edge") + " shared by more than two triangles";
  else if (r.non_manifold_vertices > 0)
    r.refusal = "not manifold: " + plural(r.non_manifold_vertices, "vertex") +
                " where separate sheets touch (split them in the source model)";
  if (!r.valid()) return r;
  // Self-intersection depends on the geometry alone, not on the orientation repair that comes before it otherwise.
  const bool intersections_first = options.refusal_only && options.self_intersections && r.misoriented_edges == 0;
  if (intersections_first && refused_for_self_intersections(s, r)) return r;

  // Closed and manifold: the Euler characteristic gives the genus, orientation can be repaired.
  long long chi =
      static_cast<long long>(r.vertices) - static_cast<long long>(r.edges) + static_cast<long long>(r.triangles);
  r.genus = static_cast<int>((2 * static_cast<long long>(r.components) - chi) / 2);
  const double volume_as_read = r.volume;
  repair_orientation(s, r);
  if (r.flipped_triangles > 0) {
    measure(s, r);
    r.repairs.push_back("reoriented " + plural(r.flipped_triangles, "triangle") + " (" +
                        plural(r.misoriented_edges, "mis-oriented edge") + " as read, enclosed volume " +
                        std::to_string(volume_as_read) + " -> " + std::to_string(r.volume) + ")");
  }
  if (!options.refusal_only) r.sharp_edges = count_sharp_edges(s, options.feature_angle);
  if (options.self_intersections && !intersections_first && refused_for_self_intersections(s, r)) return r;
  if (!(r.volume > 0)) r.refusal = "encloses no volume (" + std::to_string(r.volume) + ")";
  return r;
}

}  // namespace

SurfaceReport check_surface(Surface& s, const CheckOptions& options) {
  if (!s.patch_solids.empty()) {  // several solids: each checked on its own, only welded in place
    SurfaceReport welding;
    const std::vector<std::string> repairs = weld(s, welding);
    SurfaceReport r = check_regions(s, options);
    r.unused_vertices = welding.unused_vertices;
    r.repairs = repairs;
    return r;
  }
  SurfaceReport r = check_and_repair(s, options);
  if (s.exact) r.cad = s.exact->info();
  std::sort(r.defective.begin(), r.defective.end());
  r.defective.erase(std::unique(r.defective.begin(), r.defective.end()), r.defective.end());
  return r;
}

Surface checked_surface(Surface surface, SurfaceReport& report, const CheckOptions& options, const std::string& name) {
  report = check_surface(surface, options);
  if (!report.valid()) throw Error(ExitCode::invalid_geometry, name + ": " + report.refusal);
  return surface;
}

}  // namespace hexdom
