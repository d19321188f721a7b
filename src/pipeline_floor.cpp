// The quality floor a mesh result is judged by (docs/benchmarks.md), and the notes that give its figures.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "hexdom/pipeline.hpp"

namespace hexdom {

namespace {

// The quality floor of docs/benchmarks.md: no cell below 0.02, at most 0.5 % below 0.1, the volume within 0.5 % of
// the input's.
constexpr double floor_worst = 0.02, floor_share_below_0_1 = 0.005, floor_volume_change = 0.005;

double share_below_0_1(const MeshStats& s) {
  return static_cast<double>(s.cells_below_0_1()) / static_cast<double>(std::max<std::size_t>(1, s.cells));
}

bool keeps_volume(const MeshResult& r) {
  return std::fabs(r.stats.volume - r.surface.volume) < floor_volume_change * std::fabs(r.surface.volume);
}

}  // namespace

bool meets_quality_floor(const MeshResult& r) {
  return keeps_volume(r) && share_below_0_1(r.stats) <= floor_share_below_0_1 && r.stats.worst_quality() >= floor_worst;
}

std::string floor_figures(const MeshResult& r) {
  char text[200];
  std::snprintf(text, sizeof text,
                "%.1f %% of the volume in hexahedra, %.2f %% of the cells below 0.1, worst %.3f, volume %+.2f %%",
                100 * r.stats.hex_ratio_volume, 100 * share_below_0_1(r.stats), r.stats.worst_quality(),
                100 * (r.stats.volume - r.surface.volume) / r.surface.volume);
  return text;
}

bool no_poorer(const MeshResult& finer, const MeshResult& at_h) {
  const MeshStats &f = finer.stats, &h = at_h.stats;
  return keeps_volume(finer) && share_below_0_1(f) <= std::max(share_below_0_1(h), floor_share_below_0_1) &&
         f.worst_quality() >= std::min(h.worst_quality(), floor_worst);
}

bool kept_over(const MeshResult& preferred, const MeshResult& other) {
  const bool a = meets_quality_floor(preferred), b = meets_quality_floor(other);
  if (a != b) return a;
  return a ? preferred.stats.hex_ratio_volume >= other.stats.hex_ratio_volume : no_poorer(preferred, other);
}

}  // namespace hexdom
