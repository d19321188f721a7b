// Cutting curved patches into disks for the boundary resampling: a patch bounded by several loops (a cylinder's side
// between two circles, a curved face with holes) cannot be mapped to the plane as it is. Seams — shortest paths over
// the patch's edges — cut it: first from loop to loop until one cut-open piece remains (a disk with the seams on its
// border twice), then one more across it, from the far side of the first loop to another loop, which splits that
// disk in two. Each piece becomes a patch of its own and the seams curves between them, sampled like any curve.
#pragma once
#include <cstddef>

#include "hexdom/features.hpp"
#include "hexdom/surface.hpp"

namespace hexdom {

// Adds seams to `features` for every patch that is genus 0 with two or more border loops and not planar (a planar
// patch with holes is triangulated in its plane as it is). Curves through a seam's end are split there, the ends
// become corners, the cut patches are renumbered into their pieces. `edges` is left as it is (seams are not sharp).
// Returns the number of seams.
std::size_t add_seams(const Surface& surface, FeatureGraph& features);

// Is the patch flat: every triangle's normal within 1.8 degrees of the patch's mean normal.
bool patch_is_planar(const Surface& surface, const std::vector<int>& triangles);

}  // namespace hexdom
