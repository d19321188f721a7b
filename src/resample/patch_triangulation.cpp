#include "resample/patch_triangulation.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <deque>
#include <map>

namespace hexdom::resampling {

namespace {

struct FaceInfo {
  int nesting = -1;
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Fb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K, CGAL::Constrained_triangulation_face_base_2<K>>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

// Nesting level of every face: 0 outside, +1 across each constraint; the patch's faces have odd levels.
void mark_nesting(CDT& cdt) {
  for (auto fh = cdt.all_faces_begin(); fh != cdt.all_faces_end(); ++fh) fh->info().nesting = -1;
  std::deque<std::pair<CDT::Face_handle, int>> todo{{cdt.infinite_face(), 0}};
  while (!todo.empty()) {
    auto [fh, level] = todo.front();
    todo.pop_front();
    if (fh->info().nesting != -1) continue;
    fh->info().nesting = level;
    for (int i = 0; i < 3; ++i) {
      const CDT::Face_handle nb = fh->neighbor(i);
      if (nb->info().nesting != -1) continue;
      if (cdt.is_constrained(CDT::Edge(fh, i)))
        todo.emplace_back(nb, level + 1);
      else
        todo.emplace_front(nb, level);
    }
  }
}

// Distance from p to the triangle abc in space.
double distance_to_triangle(const Point& p, const Point& a, const Point& b, const Point& c) {
  const K::Triangle_3 t(P3(a[0], a[1], a[2]), P3(b[0], b[1], b[2]), P3(c[0], c[1], c[2]));
  return std::sqrt(CGAL::to_double(CGAL::squared_distance(P3(p[0], p[1], p[2]), t)));
}

}  // namespace

PatchTriangulation triangulate_patch(const PatchPoints& points, const PatchPoints& extras, double tolerance,
                                     int rounds) {
  PatchTriangulation out;
  const int n = static_cast<int>(points.uv.size());
  CDT cdt;
  std::vector<CDT::Vertex_handle> handle(points.uv.size());
  for (int i = 0; i < n; ++i) {
    handle[i] = cdt.insert(points.uv[i]);
    handle[i]->info() = i;
  }
  // Counted before the constraints and after: two points at one place and two border segments crossing (CGAL adds
  // their intersection, with no number) would otherwise cancel out in one count.
  if (static_cast<int>(cdt.number_of_vertices()) != n) {
    out.why_not = "has two sampled points at one place in its parametrisation";
    return out;
  }
  for (const auto& g : points.constraints) cdt.insert_constraint(handle[g[0]], handle[g[1]]);
  if (cdt.dimension() != 2) {
    out.why_not = "is flat in its parametrisation";
    return out;
  }
  if (static_cast<int>(cdt.number_of_vertices()) != n) {
    out.why_not = "has a border that crosses itself in its parametrisation";
    return out;
  }
  auto xyz = [&](int i) -> const Point& { return i < n ? points.xyz[i] : extras.xyz[out.added[i - n]]; };
  std::vector<char> used(extras.uv.size(), 0);
  mark_nesting(cdt);
  for (int round = 0; round < rounds; ++round) {
    // Find them all against this triangulation first, then add them: the order of the additions does not matter.
    // The farthest one under each face: one point often brings its neighbours under the face within tolerance.
    std::map<CDT::Face_handle, std::pair<double, int>> farthest;
    for (std::size_t e = 0; e < extras.uv.size(); ++e) {
      if (used[e]) continue;
      const CDT::Face_handle fh = cdt.locate(extras.uv[e]);
      if (cdt.is_infinite(fh) || fh->info().nesting % 2 != 1) continue;
      const double d = distance_to_triangle(extras.xyz[e], xyz(fh->vertex(0)->info()), xyz(fh->vertex(1)->info()),
                                            xyz(fh->vertex(2)->info()));
      if (d <= tolerance) continue;
      auto [it, fresh] = farthest.emplace(fh, std::pair{d, static_cast<int>(e)});
      if (!fresh && d > it->second.first) it->second = {d, static_cast<int>(e)};
    }
    if (farthest.empty()) break;
    std::vector<int> far;
    for (const auto& [fh, de] : farthest) far.push_back(de.second);
    std::sort(far.begin(), far.end());  // the map's order is by address: sort for the same result every run
    for (int e : far) {
      const std::size_t before = cdt.number_of_vertices();
      const CDT::Vertex_handle v = cdt.insert(extras.uv[e]);
      used[e] = 1;
      if (cdt.number_of_vertices() == before) continue;  // on an existing point of the map: nothing to add
      v->info() = n + static_cast<int>(out.added.size());
      out.added.push_back(e);
    }
    mark_nesting(cdt);
  }
  for (auto fh = cdt.finite_faces_begin(); fh != cdt.finite_faces_end(); ++fh)
    if (fh->info().nesting % 2 == 1)
      out.faces.push_back({fh->vertex(0)->info(), fh->vertex(1)->info(), fh->vertex(2)->info()});
  return out;
}

}  // namespace hexdom::resampling
