#include "hexdom/boundary_resample.hpp"

#include <cstdio>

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

std::string spacing_note(const ResampledBoundary& r) {
  char text[200];
  std::snprintf(text, sizeof text, "boundary spacing down to %.2f h where the surface bends (near %.6g, %.6g, %.6g), "
                "so that its chords stay within 0.15 h of it", r.min_step, r.min_step_at[0], r.min_step_at[1],
                r.min_step_at[2]);
  return text;
}

}  // namespace hexdom
