#include "hexdom/boundary_resample.hpp"
#include "hexdom/inside.hpp"
#include "hexdom/validate.hpp"

namespace hexdom {

ResampleMeasures measure_resampling(const Surface& input, const ResampledBoundary& r, double h) {
  ResampleMeasures m;
  Surface copy = r.surface;
  const SurfaceReport report = check_surface(copy);
  m.min_angle = report.min_angle;
  m.genus = report.genus;
  // Vertex-to-surface distances both ways (AABB trees): a lower bound of the Hausdorff distance that sees a vertex
  // of either surface straying from the other.
  const InsideTest on_new(r.surface), on_old(input);
  for (const auto& p : input.points) m.input_to_new = std::max(m.input_to_new, on_new.distance(p) / h);
  for (const auto& p : r.surface.points) m.new_to_input = std::max(m.new_to_input, on_old.distance(p) / h);
  m.pairing = quad_pairing_ratio(r.surface);
  m.input_pairing = quad_pairing_ratio(input);
  return m;
}

}  // namespace hexdom
