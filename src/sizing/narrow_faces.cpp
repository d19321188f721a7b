// How narrow each smooth patch is where its feature curves run close: at a vertex of a curve, the distance to the
// nearest vertex of another curve bounding the same patch, when the two curves share no corner (curves meeting at a
// corner close in on each other there by construction, and a sharp corner is not a narrow face); spread over the
// surface with the gradation, so that a strip's inside takes the size of its borders. A chamfer, a step, a thin
// fillet between two sharp edges: the boundary's 2D insertion needs points at that spacing to fill the strip.
#include <algorithm>
#include <cmath>
#include <set>

#include "core/topology.hpp"
#include "hexdom/size_field.hpp"

namespace hexdom {

namespace {

// The patches on either side of each curve (by its first edge).
std::vector<std::array<int, 2>> curve_patches(const Surface& s, const FeatureGraph& f) {
  const auto at = triangles_at_edges(s.triangles);
  std::vector<std::array<int, 2>> out;
  for (const std::vector<int>& c : f.curves) {
    std::array<int, 2> p{-1, -1};
    if (c.size() >= 2) {
      const auto it = at.find(edge_of(c[0], c[1]));
      if (it != at.end())
        for (std::size_t k = 0; k < it->second.size() && k < 2; ++k) p[k] = f.patch[it->second[k]];
    }
    out.push_back(p);
  }
  return out;
}

bool share_a_corner(const std::vector<int>& a, const std::vector<int>& b) {
  return a.front() == b.front() || a.front() == b.back() || a.back() == b.front() || a.back() == b.back();
}

// The surface's vertex graph, for the spreading.
void surface_graph(const Surface& s, std::vector<int>& offset, std::vector<int>& neighbours) {
  group_by_vertex(
      s.points.size(),
      [&](auto&& emit) {
        for (const Triangle& t : s.triangles)
          for (int k = 0; k < 3; ++k) emit(t[k], t[(k + 1) % 3]), emit(t[(k + 1) % 3], t[k]);
      },
      offset, neighbours);
  pack_sorted_unique_runs(neighbours, offset);
}

}  // namespace

std::vector<double> narrow_face_widths(const Surface& s, const FeatureGraph& f, double gradation) {
  std::vector<double> width(s.points.size(), HUGE_VAL);
  const std::vector<std::array<int, 2>> sides = curve_patches(s, f);
  std::vector<std::vector<int>> curves_of(static_cast<std::size_t>(f.patch_count));
  for (int c = 0; c < static_cast<int>(f.curves.size()); ++c)
    for (int p : sides[c])
      if (p >= 0) curves_of[p].push_back(c);
  bool any = false;
  for (std::vector<int>& cs : curves_of) {
    std::sort(cs.begin(), cs.end());
    cs.erase(std::unique(cs.begin(), cs.end()), cs.end());
    for (int a : cs)
      for (int b : cs) {
        if (a == b || share_a_corner(f.curves[a], f.curves[b])) continue;
        for (int u : f.curves[a])
          for (int v : f.curves[b]) {
            const double d = norm(s.points[v] - s.points[u]);
            if (d < width[u]) width[u] = d, any = true;
          }
      }
  }
  if (!any) return width;
  std::vector<int> offset, neighbours;
  surface_graph(s, offset, neighbours);
  grade_sizes(s.points, offset, neighbours, gradation, width);
  return width;
}

}  // namespace hexdom
