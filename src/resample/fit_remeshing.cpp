#include <algorithm>
#include <cmath>
#include <optional>

#include "core/nearest.hpp"
#include "hexdom/boundary_resample.hpp"
#include "hexdom/error.hpp"
#include "hexdom/inside.hpp"
#include "hexdom/validate.hpp"
#include "resample/remesh_defects.hpp"
#include "resample/remesh_patches.hpp"

namespace hexdom {

namespace {

// How many times the triangles near input vertices still too far are remeshed again at half the size.
constexpr int max_fit_rounds = 3;
// The smallest corner the refined triangles may have (degrees) unless the remeshing had a smaller one.
constexpr double min_fit_angle = 5.0;

// The input vertices farther than `reach` from the surface.
std::vector<Point> strays(const Surface& surface, const Surface& input, double reach) {
  const InsideTest near(surface);
  std::vector<Point> far;
  for (const Point& p : input.points)
    if (near.distance(p) > reach) far.push_back(p);
  return far;
}

// The selected triangles remeshed as `local` asks, their defects remeshed again; empty unless still a valid solid of
// `start`'s topology, no corner under `angle_floor`, and no farther in volume from the input's than `remeshed` or
// `max_volume_change`.
std::optional<Surface> refined(const Surface& remeshed, const resampling::RemeshRequest& local,
                               const SurfaceReport& start, double volume_in, double angle_floor,
                               double max_volume_change) {
  Surface finer;
  try {
    finer = resampling::remesh_patches(remeshed, local);
  } catch (const Error& e) {
    if (e.code() != ExitCode::meshing_failed) throw;
    return std::nullopt;
  }
  int again = 0;
  const SurfaceReport report = resampling::remesh_again_at_defects(finer, local, angle_floor, &again);
  const double change = std::fabs(enclosed_volume(finer) - volume_in) / std::fabs(volume_in);
  const double before = std::fabs(enclosed_volume(remeshed) - volume_in) / std::fabs(volume_in);
  if (!report.valid() || report.flipped_triangles != 0 || report.euler() != start.euler() ||
      report.min_angle < angle_floor || change > std::max(before, max_volume_change))
    return std::nullopt;
  return finer;
}

}  // namespace

int fit_remeshing(Surface& remeshed, const Surface& input, const std::vector<int>& input_patch, double size,
                  double max_deviation, double max_volume_change) {
  Surface check = remeshed;
  const SurfaceReport start = check_surface(check);
  if (!start.valid()) return 0;
  const double volume_in = enclosed_volume(input);
  const double angle_floor = std::min(start.min_angle, min_fit_angle);
  resampling::RemeshRequest local;
  local.input = &input;
  local.input_patch = input_patch;
  local.target = size;
  int rounds = 0;
  for (; rounds < max_fit_rounds; ++rounds) {
    const std::vector<Point> far = strays(remeshed, input, max_deviation * size);
    if (far.empty()) break;
    local.target /= 2;
    // The triangles with a corner within two of the finer steps of a stray vertex, and a ring around them.
    const NearestPoints near(far);
    std::vector<char> selected(remeshed.triangles.size(), 0);
    for (std::size_t t = 0; t < remeshed.triangles.size(); ++t)
      for (int v : remeshed.triangles[t])
        if (!near.within(remeshed.points[v], 2 * local.target).empty()) selected[t] = 1;
    local.selected = resampling::within_rings(remeshed, std::move(selected), 1);
    local.patch = remeshed.patch;
    std::optional<Surface> taken;
    for (const bool relax_after : {true, false}) {
      local.relax_after = relax_after;
      if ((taken = refined(remeshed, local, start, volume_in, angle_floor, max_volume_change))) break;
    }
    if (!taken) break;
    remeshed = std::move(*taken);
  }
  return rounds;
}

}  // namespace hexdom
