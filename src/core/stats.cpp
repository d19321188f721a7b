#include "hexdom/stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/faces.hpp"
#include "hexdom/quality.hpp"

namespace hexdom {

MeshStats compute_stats(const MixedMesh& mesh) {
  MeshStats s;
  s.vertices = mesh.points.size();
  s.cells = mesh.cells.size();
  BoundingBox box;
  for (const Point& p : mesh.points) box.add(p);

  for (auto& t : s.by_type) t.min_quality = HUGE_VAL;
  for (const Cell& c : mesh.cells) {
    CellTypeStats& t = s.by_type[static_cast<int>(c.type)];
    const double vol = cell_volume(mesh, c);
    const double q = scaled_jacobian(mesh, c);
    ++t.count;
    t.volume += vol;
    t.min_quality = std::min(t.min_quality, q);
    t.mean_quality += q;
    ++t.quality_bins[static_cast<std::size_t>(std::clamp(static_cast<int>(q * 10), 0, 9))];
    if (q <= 0.0) ++t.inverted;
    if (zero_volume(mesh.points, c.type, c.v.data(), vol)) ++s.zero_volume_cells;
    s.volume += vol;
  }
  for (auto& t : s.by_type) {
    if (t.count == 0)
      t.min_quality = 0.0;
    else
      t.mean_quality /= static_cast<double>(t.count);
    s.inverted_cells += t.inverted;
  }
  const CellTypeStats& hex = s.by_type[static_cast<int>(CellType::hex)];
  if (s.cells > 0) s.hex_ratio_number = static_cast<double>(hex.count) / static_cast<double>(s.cells);
  if (s.volume > 0) s.hex_ratio_volume = hex.volume / s.volume;

  const FaceMatching faces = match_faces(mesh.cells);
  s.interior_faces = faces.interior;
  s.non_manifold_faces = faces.non_manifold;
  s.hanging_quads = faces.hanging_quads.size();
  const Point origin = mesh.points.empty() ? Point{0, 0, 0} : 0.5 * (box.min + box.max);
  double flux = 0.0;
  for (const CellFace& f : faces.boundary) {
    (f.size == 3 ? s.boundary_triangles : s.boundary_quads) += 1;
    flux += face_flux(mesh.points, f.nodes.data(), f.size, origin);
  }
  s.boundary_volume = flux / 3.0;
  return s;
}

std::string mesh_defects(const MeshStats& s, bool conforming, double volume_tolerance) {
  std::string why;
  auto add = [&](std::size_t n, const std::string& what) {
    if (n) why += (why.empty() ? "" : ", ") + std::to_string(n) + " " + what;
  };
  add(s.inverted_cells, "inverted cells");
  add(s.zero_volume_cells, "cells of zero volume");
  if (!conforming) return why;
  add(s.non_manifold_faces, "faces shared by more than two cells");
  add(s.hanging_quads, "hanging quads");
  if (!(std::fabs(s.volume - s.boundary_volume) <= volume_tolerance * std::fabs(s.boundary_volume))) {
    char text[160];
    std::snprintf(text, sizeof text, "cells of volume %.9g where the boundary encloses %.9g", s.volume,
                  s.boundary_volume);
    why += (why.empty() ? "" : ", ") + std::string(text);
  }
  return why;
}

}  // namespace hexdom
