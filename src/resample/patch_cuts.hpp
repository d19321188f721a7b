// Cutting curved patches into disks for the boundary resampling: a patch bounded by several loops (a cylinder's side
// between two circles, a curved face with holes) cannot be mapped to the plane as it is. Seams — shortest paths over
// the patch's edges — cut it: first from loop to loop until one cut-open piece remains (a disk with the seams on its
// border twice), then one more across it, from the far side of the first loop to another loop, which splits that
// disk in two. Each piece becomes a patch of its own and the seams curves between them, sampled like any curve.
#pragma once
#include <array>
#include <cstddef>
#include <map>
#include <vector>

#include "hexdom/features.hpp"
#include "hexdom/surface.hpp"

namespace hexdom {

// Adds seams to `features` for every patch that is genus 0 with two or more border loops and not planar (a planar
// patch with holes is triangulated in its plane as it is). Curves through a seam's end are split there, the ends
// become corners, the cut patches are renumbered into their pieces. `edges` is left as it is (seams are not sharp).
// Returns the number of seams.
std::size_t add_seams(const Surface& surface, FeatureGraph& features);

// A patch's topology, from its triangles: its edges by how many of them have each, its border loops (connected
// components of the edges only one has) and its Euler characteristic.
struct PatchTopology {
  std::map<std::array<int, 2>, int> edge_count;
  std::vector<std::vector<int>> loops;
  long euler = 0;
  // A disk: Euler characteristic 1 and one border loop through which every border vertex passes once.
  bool is_disk() const;
};
PatchTopology patch_topology(const Surface& surface, const std::vector<int>& triangles);

// Per triangle side k (from its vertex k to vertex k + 1), the other triangle on that edge; -1 on a border edge or
// one shared by more than two triangles. The seams and the charts walk the patches over it.
std::vector<std::array<int, 3>> side_neighbours(const Surface& surface);

// Cuts the patches along `seams` (vertex chains over interior edges; a closed one repeats its first vertex): curves
// through a seam's end are split there, the ends become corners, the seams become curves and the cut patches are
// renumbered into their pieces.
void apply_seams(const Surface& surface, FeatureGraph& features, const std::vector<std::vector<int>>& seams);

// Charts: the patches marked in `split` (per patch) and the curved patches that are still not disks once add_seams()
// has run — closed ones (a sphere-like part with no sharp edge, a knot), handles, dozens of border loops from small
// creases — are each split into charts of about (chart_size * h)^2 (at least two) by farthest-point seeds and
// geodesic Voronoi regions over its triangles (Dijkstra between triangle centres, ties by index), their borders
// smoothed; a chart still not a disk is split again, up to six passes. The charts' borders become seams
// (apply_seams). Returns the number of seams added.
constexpr double default_chart_size = 8.0;  // charts about 8 h across
std::size_t add_charts(const Surface& surface, FeatureGraph& features, double h, const std::vector<char>& split = {},
                       double chart_size = default_chart_size);

// Is the patch flat: every triangle's normal within 1.8 degrees of the patch's mean normal.
bool patch_is_planar(const Surface& surface, const std::vector<int>& triangles);

}  // namespace hexdom
