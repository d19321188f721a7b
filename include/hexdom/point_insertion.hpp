// Point insertion (the paper's section 3.4): from the boundary nodes, each popped node spawns six points along its
// frame at distance h; a point is kept if it is inside, not too close to the boundary, and not too close (in its own
// frame, L-infinity) to any kept point. The queue is ordered by smoothness (the paper's method) or FIFO (the frontal
// baseline of Carrier Baudouin et al.).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hexdom/defaults.hpp"
#include "hexdom/frame_field.hpp"
#include "hexdom/progress.hpp"
#include "hexdom/surface.hpp"

namespace hexdom {

enum class Insertion { smooth, frontal };

struct InsertionOptions {
  Insertion mode = Insertion::smooth;
  double exclusion = 0.0;     // k: kept points at least k*h apart in L-infinity; 0: the default of the queue
  double boundary_gap = 0.5;  // kept points are at least this * h from the surface
  std::uint64_t seed = 0;     // 0: ties in smoothness go to the older point; else to a hash of (seed, index)
  StageProgress progress;     // popped / (popped + queued), now and then
};

struct InsertedPoints {
  std::vector<Point> points;       // interior points, in insertion order
  std::vector<double> smoothness;  // at each point (the paper's Fig. 5(d) shows the order)
  std::size_t popped = 0, outside = 0, near_boundary = 0, too_close = 0;
};

// The exclusion k actually used: the option, or the default of the queue.
inline double exclusion_of(const InsertionOptions& o) {
  if (o.exclusion > 0) return o.exclusion;
  return o.mode == Insertion::smooth ? defaults::exclusion_smooth : defaults::exclusion_frontal;
}

InsertedPoints insert_points(const FrameField& field, const Surface& surface, const InsertionOptions& options);

}  // namespace hexdom
