#include "hexdom/regions.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "core/faces.hpp"
#include "core/topology.hpp"

namespace hexdom {

int region_count(const Surface& s) {
  int n = 0;
  for (const auto& sides : s.patch_solids) n = std::max({n, sides[0] + 1, sides[1] + 1});
  return std::max(n, 1);
}

Surface region_surface(const Surface& s, int region, std::vector<int>* triangle_of) {
  Surface out;
  out.patch_names = s.patch_names;
  out.exact = s.exact;
  std::vector<int> local(s.points.size(), -1);
  auto id = [&](int v) {
    if (local[v] < 0) local[v] = static_cast<int>(out.points.size()), out.points.push_back(s.points[v]);
    return local[v];
  };
  if (triangle_of) triangle_of->clear();
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const int p = t < s.patch.size() ? s.patch[t] : 0;
    const std::array<int, 2> sides = solids_of_patch(s, p);
    // Outward from a solid: facing out of it. Outward from the part: facing into the outside (-1).
    const bool outward = region >= 0 ? sides[0] == region && sides[1] != region : sides[1] == -1 && sides[0] != -1;
    const bool inward = region >= 0 ? sides[1] == region && sides[0] != region : sides[0] == -1 && sides[1] != -1;
    if (!outward && !inward) continue;
    const Triangle& x = s.triangles[t];
    out.triangles.push_back(outward ? Triangle{id(x[0]), id(x[1]), id(x[2])} : Triangle{id(x[0]), id(x[2]), id(x[1])});
    out.patch.push_back(p);
    if (triangle_of) triangle_of->push_back(static_cast<int>(t));
  }
  return out;
}

std::vector<std::array<int, 2>> renumbered_sides(const Surface& s, const std::vector<int>& patch) {
  int n = 0;
  for (int p : patch) n = std::max(n, p + 1);
  std::vector<std::array<int, 2>> sides(static_cast<std::size_t>(n), {0, -1});
  for (std::size_t t = 0; t < patch.size() && t < s.patch.size(); ++t) sides[patch[t]] = solids_of_patch(s, s.patch[t]);
  return sides;
}

std::map<std::array<int, 3>, int> drop_shared_faces(const Surface& boundary, TetMesh& tets) {
  std::map<std::array<int, 3>, int> shared;
  std::size_t kept = 0;
  for (std::size_t f = 0; f < tets.boundary.size(); ++f) {
    const int p = f < tets.boundary_patch.size() ? tets.boundary_patch[f] : 0;
    if (shared_patch(boundary, p)) {
      std::array<int, 3> key = tets.boundary[f];
      std::sort(key.begin(), key.end());
      shared[key] = p;
      continue;
    }
    tets.boundary[kept] = tets.boundary[f];
    tets.boundary_patch[kept++] = p;
  }
  tets.boundary.resize(kept);
  tets.boundary_patch.resize(kept);
  return shared;
}

std::vector<BoundaryFace> faces_between_solids(const MixedMesh& mesh, const std::map<std::array<int, 3>, int>& shared) {
  std::vector<BoundaryFace> out;
  if (shared.empty()) return out;
  auto patch_of = [&](int a, int b, int c) {
    std::array<int, 3> key{a, b, c};
    std::sort(key.begin(), key.end());
    const auto it = shared.find(key);
    return it == shared.end() ? -1 : it->second;
  };
  for (const CellFace& f : faces_between_regions(mesh.cells)) {
    const auto& v = f.nodes;
    int p = patch_of(v[0], v[1], v[2]);
    if (p < 0 && f.size == 4) p = patch_of(v[0], v[1], v[3]);
    if (p < 0) continue;
    BoundaryFace face;
    face.size = f.size;
    std::copy(v.begin(), v.end(), face.v.begin());
    face.patch = p;
    out.push_back(face);
  }
  return out;
}

SurfaceReport check_regions(const Surface& s, const CheckOptions& options) {
  SurfaceReport r;
  std::vector<int> from;
  Surface outer = region_surface(s, -1, &from);
  std::vector<int> defective;
  const auto take_defects = [&](const std::vector<int>& part, const std::vector<int>& of) {
    for (int t : part)
      if (t >= 0 && static_cast<std::size_t>(t) < of.size()) defective.push_back(of[t]);
  };
  r = check_surface(outer, options);
  take_defects(r.defective, from);
  if (!r.valid()) r.refusal = "the outer surface: " + r.refusal;
  if (r.valid() && r.flipped_triangles > 0)
    r.refusal = "the outer surface: " + std::to_string(r.flipped_triangles) + " triangles face the wrong way";
  for (int region = 0; region < region_count(s); ++region) {
    Surface own = region_surface(s, region, &from);
    const SurfaceReport part = check_surface(own, options);
    take_defects(part.defective, from);
    r.min_angle = std::min(r.min_angle, part.min_angle);
    if (r.valid() && !part.valid()) r.refusal = "solid " + std::to_string(region + 1) + ": " + part.refusal;
    if (r.valid() && part.flipped_triangles > 0)
      r.refusal = "solid " + std::to_string(region + 1) + ": " + std::to_string(part.flipped_triangles) +
                  " triangles face the wrong way";
    r.flipped_triangles += part.flipped_triangles;
  }
  r.repairs.clear();  // none is written back
  // The whole surface's counts: each shared face once.
  std::set<int> used;
  for (const Triangle& t : s.triangles) used.insert(t.begin(), t.end());
  r.vertices = used.size();
  r.triangles = s.triangles.size();
  r.edges = triangles_at_edges(s.triangles).size();
  r.defective = std::move(defective);
  std::sort(r.defective.begin(), r.defective.end());
  r.defective.erase(std::unique(r.defective.begin(), r.defective.end()), r.defective.end());
  return r;
}

}  // namespace hexdom
