// A patch's map to the plane (boundary resampling): its plane when flat, else a mean-value map of the disk.
#pragma once
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <map>
#include <string>
#include <vector>

#include "hexdom/surface.hpp"

namespace hexdom::resampling {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;
using P2 = K::Point_2;
using Mesh = CGAL::Surface_mesh<P3>;

struct PatchMap {
  std::map<int, int> local;  // input vertex -> index in the patch
  std::vector<int> global;   // index in the patch -> input vertex
  std::vector<P2> uv;        // per index
};

// Planar patches: their plane. Curved disks: the mean-value map with the border on a circle, or, when the border
// has four curve corners or more, on a square at the corners nearest its quarters, whichever distorts the
// triangles' angles less. Returns why it cannot (not a disk, the map failed); empty when `out` is filled.
std::string map_patch(const Surface& surface, const std::vector<int>& triangles, const std::vector<char>& is_corner,
                      PatchMap& out);

// Per vertex of the patch (its `local` numbering), the largest curvature across its edges within the patch: the
// angle between the two ends' normals (area-weighted over the patch's own triangles, so a sharp edge on its border
// does not count) over the edge's length. 0 on a plane; about 1/R on a cylinder of radius R.
std::vector<double> patch_curvature(const Surface& surface, const std::vector<int>& triangles, const PatchMap& map);

// How many near-equal segments a feature curve (a vertex chain, closed when it ends where it starts) of this length
// is cut into: about h each (at least 3 on a closed curve), and more where it bends — its mean curvature kappa
// (turning over length) gives chords within 0.15 h of it for segments up to sqrt(1.2 h / kappa), never below h / 2,
// as on the patches.
struct CurveSegments {
  int count;
  bool bent;  // more than the length alone asks: the curve's curvature shortened them
};
CurveSegments curve_segments(const Surface& surface, const std::vector<int>& chain, double length, double h);

}  // namespace hexdom::resampling
