// Is a surface a valid closed solid? Counts every defect, repairs what can be repaired without guessing
// (orientation), and says why it refuses the rest.
#pragma once
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "hexdom/defaults.hpp"
#include "hexdom/geometry.hpp"
#include "hexdom/surface.hpp"

namespace hexdom {

struct CheckOptions {
  double feature_angle =
      defaults::feature_angle;     // degrees between adjacent normals above which an edge counts as sharp
  bool self_intersections = true;  // the costliest test; off only where the caller knows the surface is clean
  // Only whether the surface is refused, and its orientation repairs when it is not: a consistently oriented surface
  // is tested for self-intersections before its orientation is repaired, and a refused one is not repaired. For
  // callers that check many small surfaces and keep few (the recombination's cavities).
  bool refusal_only = false;
};

struct SurfaceReport {
  std::size_t vertices = 0, triangles = 0, edges = 0;
  std::size_t unused_vertices = 0;  // referenced by no triangle; removed
  std::size_t components = 0;
  int genus = 0;        // sum over components, from the Euler characteristic
  double volume = 0.0;  // enclosed (after any orientation repair)
  double area = 0.0;
  BoundingBox box;
  std::size_t sharp_edges = 0;
  double min_angle = 0.0;  // degrees

  // Defects. A surface is valid when all of these are zero (misoriented edges are repaired, not refused).
  std::size_t boundary_edges = 0, non_manifold_edges = 0, non_manifold_vertices = 0;
  std::size_t degenerate_triangles = 0, duplicate_triangles = 0, self_intersections = 0;
  std::pair<int, int> intersecting_pair{-1, -1};  // the first one, by triangle index
  std::size_t misoriented_edges = 0;              // as read, before repair
  std::size_t flipped_triangles = 0;              // by the orientation repair
  std::vector<int> defective;  // triangles in any defect above (flipped ones included), sorted, as numbered given

  CadInfo cad;                       // a CAD input: what the model was and what healing it did (format empty otherwise)
  std::vector<std::string> repairs;  // what was repaired, one sentence each
  std::string refusal;               // why the surface cannot be meshed; empty when valid
  bool valid() const { return refusal.empty(); }
  // V - E + F: a remeshing that changes it changed the topology.
  long euler() const { return static_cast<long>(vertices) - static_cast<long>(edges) + static_cast<long>(triangles); }
};

// Checks `surface` and repairs it in place (unused vertices dropped, orientation made consistent and outward,
// cavities inward). The report says what was found and done.
SurfaceReport check_surface(Surface& surface, const CheckOptions& options = {});

// check_surface on `surface`, returned repaired; throws Error(invalid_geometry) with "`name`: refusal" when refused.
Surface checked_surface(Surface surface, SurfaceReport& report, const CheckOptions& options, const std::string& name);

}  // namespace hexdom
