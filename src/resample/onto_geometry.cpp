// A CAD model's triangulation remeshed isotropically and put back on the model before the boundary is resampled, and
// the resampled boundary put back on it too.
#include <algorithm>

#include "hexdom/boundary_resample.hpp"
#include "resample/remesh_patches.hpp"

namespace hexdom {

double snap_to_geometry(Surface& surface, const ExactGeometry& geometry, const std::vector<int>& group_of) {
  std::vector<std::vector<int>> patches(surface.points.size()), triangles_at(surface.points.size());
  for (std::size_t t = 0; t < surface.triangles.size(); ++t)
    for (int v : surface.triangles[t]) {
      patches[v].push_back(group_of[static_cast<std::size_t>(surface.patch[t])]);
      triangles_at[v].push_back(static_cast<int>(t));
    }
  // A move may not collapse a triangle: where the triangulation is finer than the model's own edges (two vertices
  // put on one corner, three on one straight edge), the vertex stays. Its normal may turn: CGAL's remeshing leaves
  // folds on curved faces that the projection undoes (linkrods.step: refusing those moves leaves 257 crossings).
  auto keeps_triangles = [&](std::size_t v, const Point& there) {
    const Point here = surface.points[v];
    std::vector<Vec3> before;
    for (int t : triangles_at[v]) before.push_back(area_normal(surface, surface.triangles[t]));
    surface.points[v] = there;
    bool ok = true;
    for (std::size_t k = 0; k < before.size() && ok; ++k) {
      const Vec3 after = area_normal(surface, surface.triangles[triangles_at[v][k]]);
      ok = norm(after) > 1e-6 * norm(before[k]);
    }
    surface.points[v] = here;
    return ok;
  };
  double largest = 0;
  for (std::size_t v = 0; v < surface.points.size(); ++v) {
    std::vector<int>& p = patches[v];
    if (p.empty()) continue;
    std::sort(p.begin(), p.end());
    p.erase(std::unique(p.begin(), p.end()), p.end());
    const Point there = geometry.project(surface.points[v], p);
    if (!keeps_triangles(v, there)) continue;
    largest = std::max(largest, norm(there - surface.points[v]));
    surface.points[v] = there;
  }
  return largest;
}

Surface remesh_on_geometry(const Surface& s, const FeatureGraph& features, double target) {
  resampling::RemeshRequest request;
  request.input = &s;
  request.input_patch = features.patch;
  request.patch = features.patch;
  request.selected.assign(s.triangles.size(), 1);
  request.target = target;
  Surface r = resampling::remesh_patches(s, request);
  // Remeshed by feature patch (whose borders include the groups'), put on the model by group, given back the groups.
  const std::vector<int> group = patch_groups(s, features);
  if (s.exact) snap_to_geometry(r, *s.exact, group);
  for (int& p : r.patch) p = group[p];
  r.patch_names = s.patch_names;
  r.exact = s.exact;
  return r;
}

}  // namespace hexdom
