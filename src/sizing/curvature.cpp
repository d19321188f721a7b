// The curvature a size must follow on a triangulated surface, per vertex: across each smooth edge (not a sharp
// feature edge) the turn of the normal over the distance it takes, the angle between the two triangles' normals
// over the distance between their centroids (1/R on any triangulation of a sphere or cylinder of radius R); at a
// vertex the largest over its smooth edges, the direction a chord errs most in.
#include <algorithm>
#include <cmath>

#include "core/topology.hpp"
#include "hexdom/size_field.hpp"

namespace hexdom {

std::vector<double> vertex_curvature(const Surface& s, const FeatureGraph& f) {
  std::vector<double> curvature(s.points.size(), 0.0);
  auto centroid = [&](int t) {
    const Triangle& x = s.triangles[t];
    return (1.0 / 3) * (s.points[x[0]] + s.points[x[1]] + s.points[x[2]]);
  };
  for (const auto& [e, tris] : triangles_at_edges(s.triangles)) {
    if (tris.size() != 2 || std::binary_search(f.edges.begin(), f.edges.end(), e)) continue;
    const Vec3 n0 = unit(area_normal(s, s.triangles[tris[0]])), n1 = unit(area_normal(s, s.triangles[tris[1]]));
    const double turn = std::acos(std::clamp(dot(n0, n1), -1.0, 1.0));
    const double across = norm(centroid(tris[1]) - centroid(tris[0]));
    if (!(across > 0)) continue;
    for (int v : e) curvature[v] = std::max(curvature[v], turn / across);
  }
  return curvature;
}

std::vector<double> model_curvature(const Surface& s, const FeatureGraph& f) {
  if (!s.exact || s.patch.size() != s.triangles.size()) return vertex_curvature(s, f);
  std::vector<std::vector<int>> faces_at(s.points.size());
  for (std::size_t t = 0; t < s.triangles.size(); ++t)
    for (int v : s.triangles[t]) faces_at[v].push_back(s.patch[t]);
  std::vector<double> triangulated;  // measured only if the model cannot say somewhere
  std::vector<double> curvature(s.points.size(), 0.0);
  for (std::size_t v = 0; v < s.points.size(); ++v) {
    std::vector<int>& faces = faces_at[v];
    std::sort(faces.begin(), faces.end());
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
    for (int face : faces) {
      double k = s.exact->curvature(s.points[v], face);
      // Where the model cannot say (a cone's apex, a degenerate pole), the triangulation's measure.
      if (k < 0) {
        if (triangulated.empty()) triangulated = vertex_curvature(s, f);
        k = triangulated[v];
      }
      curvature[v] = std::max(curvature[v], k);
    }
  }
  return curvature;
}

}  // namespace hexdom
