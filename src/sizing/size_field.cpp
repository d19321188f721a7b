#include "hexdom/size_field.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <queue>
#include <utility>

#include "core/nearest.hpp"
#include "hexdom/error.hpp"

namespace hexdom {

namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

}  // namespace

double global_size(double size, double fraction, const BoundingBox& box) {
  const double h = size > 0 ? size : fraction > 0 ? box.diagonal() * fraction : box.diagonal() / defaults::size_divisor;
  if (!(h > 0) || !std::isfinite(h)) throw Error(ExitCode::usage, "mesh size must be positive");
  return h;
}

const char* size_source_name(SizeSource s) {
  switch (s) {
    case SizeSource::global:
      return "global";
    case SizeSource::user:
      return "user";
    case SizeSource::curvature:
      return "curvature";
    case SizeSource::thickness:
      return "thickness";
    case SizeSource::narrow_face:
      return "narrow_face";
  }
  return "?";
}

SizeField::SizeField(double size, const SizeOptions& o, const BoundingBox& box, const std::string& name,
                     const SurfaceMeasures* measures)
    : min_(o.size_min), max_(o.size_max), gradation_(o.gradation) {
  if (!(min_ >= 0) || !(max_ >= 0) || !std::isfinite(min_) || !std::isfinite(max_))
    throw Error(ExitCode::usage, "--size-min and --size-max must be finite and not negative");
  if (min_ > 0 && max_ > 0 && min_ > max_)
    throw Error(ExitCode::usage, "--size-min " + number(min_) + " is larger than --size-max " + number(max_));
  if (!(gradation_ >= 1) || !std::isfinite(gradation_))
    throw Error(ExitCode::usage, "--gradation must be a finite number of at least 1");
  if (!(o.curvature_angle >= 0 && o.curvature_angle < 180) || !(o.cells_across >= 0) || !std::isfinite(o.cells_across))
    throw Error(ExitCode::usage, "--curvature-angle must be in [0, 180) and --cells-across not negative");
  global_ = clip(global_size(size, o.fraction, box));
  add_surface_sources(o, measures);
  uniform_ = o.user.points.empty() && curvature_size_.empty() && thickness_size_.empty() && narrow_size_.empty();
  if (o.user.points.empty()) return;
  if (o.user.size.size() != o.user.points.size())
    throw Error(ExitCode::unreadable_input, name + ": the size field has " + std::to_string(o.user.size.size()) +
                                                " sizes for " + std::to_string(o.user.points.size()) + " points");
  for (double v : o.user.size)
    if (!(v > 0) || !std::isfinite(v))
      throw Error(ExitCode::unreadable_input,
                  name + ": the size field holds the size " + number(v) + " (sizes must be positive and finite)");
  // The user's samples must reach the whole part: its bounding box within theirs, to a millionth of the diagonal.
  BoundingBox reach;
  for (const Point& p : o.user.points) reach.add(p);
  const double slack = 1e-6 * box.diagonal();
  for (int k = 0; k < 3; ++k)
    if (box.min[k] < reach.min[k] - slack || box.max[k] > reach.max[k] + slack)
      throw Error(ExitCode::invalid_geometry, name + ": the size field does not cover the part (its points reach [" +
                                                  number(reach.min[k]) + ", " + number(reach.max[k]) + "] along " +
                                                  "xyz"[k] + ", the part [" + number(box.min[k]) + ", " +
                                                  number(box.max[k]) + "])");
  user_size_ = o.user.size;
  nearest_user_ = std::make_unique<NearestPoints>(o.user.points);
}

void SizeField::add_surface_sources(const SizeOptions& o, const SurfaceMeasures* m) {
  if (!m || (o.curvature_angle <= 0 && o.cells_across <= 0)) return;
  const double floor = defaults::finest_fraction * global_;
  const std::size_t n = m->points.size();
  if (o.curvature_angle > 0) {
    const double angle = o.curvature_angle * pi / 180;
    curvature_size_.assign(n, HUGE_VAL);
    for (std::size_t v = 0; v < n; ++v)
      if (m->curvature[v] > 0) curvature_size_[v] = std::max(floor, angle / m->curvature[v]);
  }
  if (o.cells_across > 0) {
    thickness_size_.assign(n, HUGE_VAL);
    for (std::size_t v = 0; v < n; ++v)
      if (std::isfinite(m->thickness[v])) thickness_size_[v] = std::max(floor, m->thickness[v] / o.cells_across);
    if (m->narrow.size() == n) {
      narrow_size_.assign(n, HUGE_VAL);
      for (std::size_t v = 0; v < n; ++v)
        if (std::isfinite(m->narrow[v])) narrow_size_[v] = std::max(floor, m->narrow[v]);
    }
  }
  // A source nowhere under the global size never decides (smallest() keeps the global size on ties): dropped, so
  // that a field which is the global size everywhere leaves the meshes as a uniform size makes them, bit for bit.
  for (std::vector<double>* sizes : {&curvature_size_, &thickness_size_, &narrow_size_})
    if (std::none_of(sizes->begin(), sizes->end(), [&](double h) { return h < global_; })) sizes->clear();
  if (curvature_size_.empty() && thickness_size_.empty() && narrow_size_.empty()) return;
  nearest_surface_ = std::make_unique<NearestPoints>(m->points);
}

SizeField::~SizeField() = default;

double SizeField::clip(double h) const {
  if (max_ > 0) h = std::min(h, max_);
  if (min_ > 0) h = std::max(h, min_);
  return h;
}

std::pair<double, SizeSource> SizeField::smallest(const Point& p, bool on_surface) const {
  std::pair<double, SizeSource> best{global_, SizeSource::global};
  auto take = [&](double h, SizeSource s) {
    if (h < best.first) best = {h, s};
  };
  if (nearest_user_) take(user_size_[static_cast<std::size_t>(nearest_user_->nearest(p))], SizeSource::user);
  if (nearest_surface_) {
    const auto v = static_cast<std::size_t>(nearest_surface_->nearest(p));
    if (on_surface && !curvature_size_.empty()) take(curvature_size_[v], SizeSource::curvature);
    if (!thickness_size_.empty()) take(thickness_size_[v], SizeSource::thickness);
    if (on_surface && !narrow_size_.empty()) take(narrow_size_[v], SizeSource::narrow_face);
  }
  return best;
}

double SizeField::at(const Point& p, bool on_surface) const {
  if (uniform_) return global_;
  return clip(smallest(p, on_surface).first);
}

SizeSource SizeField::source(const Point& p, bool on_surface) const {
  return uniform_ ? SizeSource::global : smallest(p, on_surface).second;
}

void grade_sizes(const std::vector<Point>& points, const std::vector<int>& offset, const std::vector<int>& neighbours,
                 double g, std::vector<double>& size) {
  using Entry = std::pair<double, int>;  // (size, node): the smallest first, ties by index
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (int v = 0; v < static_cast<int>(size.size()); ++v) queue.push({size[v], v});
  std::vector<char> done(size.size(), 0);
  while (!queue.empty()) {
    const auto [h, v] = queue.top();
    queue.pop();
    if (done[v] || h > size[v]) continue;
    done[v] = 1;
    for (int k = offset[v]; k < offset[v + 1]; ++k) {
      const int w = neighbours[k];
      const double bound = h + (g - 1) * norm(points[w] - points[v]);
      if (bound < size[w]) size[w] = bound, queue.push({bound, w});
    }
  }
}

double size_from_boundary(const SizeOptions& o, double h, double cubes_at_h, double remeshed_at) {
  if (!o.from_boundary || !(remeshed_at > 0) || !(remeshed_at < h * (1 - 1e-9))) return 0;
  const double ratio = h / remeshed_at;
  return cubes_at_h * ratio * ratio * ratio <= defaults::size_from_boundary_max_cubes ? remeshed_at : 0;
}

double size_for_min_cubes(const SizeOptions& o, double h, double cubes_at_h) {
  if (!(o.min_cubes > 0) || !(cubes_at_h > 0) || !(cubes_at_h < o.min_cubes)) return 0;
  return h * std::cbrt(cubes_at_h / o.min_cubes);
}

}  // namespace hexdom
