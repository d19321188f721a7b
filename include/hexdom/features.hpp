// Sharp features of a surface: the edges whose dihedral angle is above a threshold, chained into curves, the corners
// where curves meet or turn sharply, and the smooth patches they bound.
#pragma once
#include <array>
#include <vector>

#include "hexdom/defaults.hpp"
#include "hexdom/surface.hpp"

namespace hexdom {

struct FeatureGraph {
  std::vector<std::array<int, 2>> edges;  // sharp edges, vertex pairs (smaller first), sorted
  std::vector<std::vector<int>> curves;   // vertex chains between corners (a closed loop repeats its first vertex)
  std::vector<int> corners;               // vertices where != 2 sharp edges meet, or where a curve turns sharply
  std::vector<int> patch;                 // per triangle: its smooth patch (triangles joined across non-sharp edges)
  int patch_count = 0;
  std::vector<char> on_feature;  // per vertex: on a sharp edge
  std::vector<char> is_corner;   // per vertex
};

// Edges between two of the surface's patches (when it has them) are feature edges whatever their angle.
// `angle` in degrees (between adjacent normals); `corner_angle`: a curve turning by more than this at a vertex makes
// it a corner.
FeatureGraph detect_features(const Surface& surface, double angle = defaults::feature_angle,
                             double corner_angle = defaults::corner_angle);

// Per feature patch, the surface's own patch (group) it lies in — patch borders are feature edges, so each has
// one; the feature patch itself when the surface has no patches.
std::vector<int> patch_groups(const Surface& surface, const FeatureGraph& features);

}  // namespace hexdom
