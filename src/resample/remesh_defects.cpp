#include "resample/remesh_defects.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "hexdom/error.hpp"
#include "hexdom/geometry.hpp"

namespace hexdom::resampling {

namespace {

// How many times a remeshing's defects may be remeshed again at half the size, each time around what is left of them.
constexpr int max_local_remeshings = 2;

// The triangles of a remeshed surface that keep it from being taken: those in a defect of the validation
// (crossing, degenerate) and those with a corner under `angle_floor` degrees.
std::vector<int> remesh_defects(const Surface& r, const SurfaceReport& report, double angle_floor) {
  std::vector<int> defects = report.valid() ? std::vector<int>{} : report.defective;
  if (report.valid() && report.min_angle >= angle_floor) return defects;
  const double floor = angle_floor * M_PI / 180.0;
  for (std::size_t t = 0; t < r.triangles.size(); ++t) {
    const Triangle& x = r.triangles[t];
    if (smallest_angle(r.points[x[0]], r.points[x[1]], r.points[x[2]]) < floor) defects.push_back(static_cast<int>(t));
  }
  std::sort(defects.begin(), defects.end());
  defects.erase(std::unique(defects.begin(), defects.end()), defects.end());
  return defects;
}

}  // namespace

SurfaceReport remesh_again_at_defects(Surface& r, const RemeshRequest& request, double angle_floor, int* rounds) {
  Surface check = r;
  SurfaceReport report = check_surface(check);
  RemeshRequest local = request;
  for (*rounds = 0; *rounds < max_local_remeshings; ++*rounds) {
    const std::vector<int> defects = remesh_defects(r, report, angle_floor);
    if (defects.empty()) break;
    std::vector<char> at_defects(r.triangles.size(), 0);
    for (int t : defects) at_defects[t] = 1;
    local.selected = within_rings(r, std::move(at_defects), 2);
    local.patch = r.patch;
    local.target /= 2;
    local.relax_after = true;  // a remeshing remeshed (remesh_patches.hpp)
    try {
      Surface finer = remesh_patches(r, local);
      r = std::move(finer);
    } catch (const Error& e) {
      if (e.code() != ExitCode::meshing_failed) throw;
      break;
    }
    check = r;
    report = check_surface(check);
  }
  // The surface as checked: vertices the projection put on one point are one vertex (TetGen would merge them).
  if (report.valid()) r = std::move(check);
  return report;
}

}  // namespace hexdom::resampling
