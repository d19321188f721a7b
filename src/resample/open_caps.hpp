// Caps and needles of a resampled boundary, opened and collapsed (open_caps.cpp, collapse_needles.cpp).
#pragma once
#include <cstddef>
#include <vector>

#include "hexdom/surface.hpp"

namespace hexdom::resampling {

// Rounds of flips or merges at most: one can leave a cap or a needle beside it for the next round.
constexpr int max_passes = 4;

// What the flips and collapses may do to a resampled boundary of spacing h: a cap is a vertex within 5 % of its
// longest edge's length of that edge (an isosceles cap's corner over 168.6 degrees) and within 5 % of h, a needle an
// edge under 10 % of its triangle's longest and under 5 % of h, both of whose ends are on feature curves (two
// curves running a few thousandths apart, or a chamfer narrower than 5 % of h: a curve point and a patch point too
// close are the 2D insertion's, and the grid it laid there is kept); no triangle may turn by more than 20 degrees
// but a needle or one with an edge under 5 % of h, which may turn short of folding over; and the volume enclosed
// moves by 0.01 % of it at most, over all of them.
struct SliverLimits {
  double cap_height_share = 0.05, needle_length_share = 0.1;
  double size_share = 0.05;  // of h, for both
  double turn_degrees = 20.0;
  double volume_share = 1e-4;
};

// The volume a change of triangles moves the enclosed volume by, about `centre`: sum over `after` less over `before`.
double volume_moved(const Surface& s, const std::vector<Triangle>& before, const std::vector<Triangle>& after,
                    const Point& centre);

// Every triangle whose height over its longest edge is a cap (`limits`), with one other triangle on the edge: the
// edge flipped to join the cap's vertex to the other triangle's far vertex, when both new triangles turn no more
// than `limits.turn_degrees` from the other triangle, their smallest corner is larger than the pair's, and the flip's
// volume fits in `volume_left` (taken from it). The new triangles take the other triangle's patch: across a feature
// curve, the curve then runs through the cap's corner, off its line by the cap's height. Faces two solids share are
// left as they are. Flattest caps first; returns the flips made.
std::size_t open_caps(Surface& s, double h, const SliverLimits& limits, double* volume_left);

// Every needle (`limits`): its ends merged (where more patches meet, the one kept), when the two share no neighbour
// but the triangles' on the edge (the link condition), no other triangle at the merged end turns by more than
// `limits.turn_degrees` (a thin one: folds over) or flattens, no triangle there is on a face two solids share, and
// the merge's volume fits in `volume_left` (taken from it). Shortest first, in passes: a merge can make a needle of
// the next short edge (a chamfer's corner becomes a corner). `point_map`: the old-to-new map of the points (-1 for
// those merged away), empty when none was.
std::size_t collapse_needles(Surface& s, double h, const SliverLimits& limits, double* volume_left,
                             std::vector<int>* point_map);

}  // namespace hexdom::resampling
