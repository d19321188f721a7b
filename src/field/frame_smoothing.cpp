// The frame field's smoothing (the paper's section 3.3) and smoothness (3.2): Gauss-Seidel sweeps over colour
// classes, each node turned towards the weighted mean of the minimal rotations to its neighbours.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "hexdom/frame_field.hpp"

namespace hexdom {

namespace {

bool symmetric(SmoothnessEstimator e) { return e == SmoothnessEstimator::minimal_rotation; }

// The distance on CSR entry k (v -> w). The minimal rotation is symmetric and kept on the entry from the smaller
// node only; the paper's estimate is taken from each node's side.
void edge_distance(const FrameField& f, SmoothnessEstimator e, int v, int k, std::vector<double>& d) {
  const int w = f.neighbours[k];
  if (!symmetric(e))
    d[k] = paper_frame_distance(f.frame[v], f.frame[w]);
  else if (w > v)
    d[k] = frame_distance(f.frame[v], f.frame[w]);
}

double node_smoothness(const FrameField& f, SmoothnessEstimator e, int v, const std::vector<double>& d) {
  const int b = f.offset[v], end = f.offset[v + 1];
  if (b == end) return 1.0;
  double sum = 0;
  for (int k = b; k < end; ++k) sum += !symmetric(e) || f.neighbours[k] > v ? d[k] : d[f.reverse[k]];
  return std::clamp(1.0 - sum / (end - b) / (pi / 4), 0.0, 1.0);
}

// Blocks of nodes, not single ones: the per-task overhead was a tenth of the sweep.
template <class Body>
void for_nodes(int n, const Body& body) {
  tbb::parallel_for(tbb::blocked_range<int>(0, n, 512), [&](const tbb::blocked_range<int>& range) {
    for (int v = range.begin(); v != range.end(); ++v) body(v);
  });
}

}  // namespace

std::vector<double> frame_smoothness(const FrameField& f, SmoothnessEstimator estimator) {
  const int n = static_cast<int>(f.frame.size());
  std::vector<double> d(f.neighbours.size());
  for_nodes(n, [&](int v) {
    for (int k = f.offset[v]; k < f.offset[v + 1]; ++k) edge_distance(f, estimator, v, k, d);
  });
  std::vector<double> s(n, 1.0);
  for_nodes(n, [&](int v) { s[v] = node_smoothness(f, estimator, v, d); });
  return s;
}

double frame_energy(const FrameField& f) {
  double e = 0;
  for (int v = 0; v < static_cast<int>(f.frame.size()); ++v)
    for (int k = f.offset[v]; k < f.offset[v + 1]; ++k)
      if (f.neighbours[k] > v) {
        const double d = frame_distance(f.frame[v], f.frame[f.neighbours[k]]);
        e += d * d;
      }
  return e;
}

double weighted_frame_energy(const FrameField& f, const FrameFieldOptions& o) {
  double e = 0;
  auto c = [&](int v) { return f.smoothness[v] >= o.smooth_threshold ? 1.0 : o.low_weight; };
  for (int v = 0; v < static_cast<int>(f.frame.size()); ++v)
    for (int k = f.offset[v]; k < f.offset[v + 1]; ++k) {
      const int w = f.neighbours[k];
      if (w < v) continue;
      const double d = frame_distance(f.frame[v], f.frame[w]);
      e += (c(v) + c(w)) * d * d;
    }
  return e;
}

FrameSmoother::FrameSmoother(FrameField& field, const FrameFieldOptions& options) : f_(field), o_(options) {
  const int n = static_cast<int>(f_.frame.size());
  by_colour_.assign(f_.stats.colours, {});
  for (int v = 0; v < n; ++v)
    if (f_.colour[v] >= 0) by_colour_[f_.colour[v]].push_back(v);
  distance_.assign(f_.neighbours.size(), 0.0);
  visited_at_.assign(n, -1);
  moved_at_.assign(n, -1);
  changed_at_.assign(n, -1);
  heavy_.assign(n, 0);
}

// The smoothness, and the weight class it gives, of every node whose edges changed since the last time (all, the
// first time). A node whose class changes marks itself changed: its weight enters its neighbours' choices.
void FrameSmoother::update_weights() {
  const int n = static_cast<int>(f_.frame.size());
  const bool all = smoothness_phase_ < 0;
  const int since = smoothness_phase_;
  auto moved = [&](int v) { return all || moved_at_[v] > since; };
  for_nodes(n, [&](int v) {
    for (int k = f_.offset[v]; k < f_.offset[v + 1]; ++k)
      if (moved(v) || moved(f_.neighbours[k])) edge_distance(f_, o_.estimator, v, k, distance_);
  });
  f_.smoothness.resize(n, 1.0);
  for_nodes(n, [&](int v) {
    bool touched = moved(v);
    for (int k = f_.offset[v]; k < f_.offset[v + 1] && !touched; ++k) touched = moved(f_.neighbours[k]);
    if (!touched) return;
    f_.smoothness[v] = node_smoothness(f_, o_.estimator, v, distance_);
    const char heavy = f_.smoothness[v] >= o_.smooth_threshold;
    if (all || heavy != heavy_[v]) changed_at_[v] = phase_;
    heavy_[v] = heavy;
  });
  smoothness_phase_ = phase_;
}

// A node's choice depends on its frame, its neighbours' frames and the weight classes of both. It is made again
// only if one of them changed since its last visit, or it moved then (it may go on moving): otherwise it would
// choose not to move again. Stamps are phases (one per colour pass); the neighbours are of other colours, so their
// stamps are not written while this pass reads them.
bool FrameSmoother::must_visit(int v) const {
  const int last = visited_at_[v];
  if (last < 0 || moved_at_[v] == last || changed_at_[v] > last) return true;
  for (int k = f_.offset[v]; k < f_.offset[v + 1]; ++k) {
    const int w = f_.neighbours[k];
    if (moved_at_[w] > last || changed_at_[w] > last) return true;
  }
  return false;
}

double FrameSmoother::sweep() {
  update_weights();
  ++phase_;
  const FrameFieldOptions& o = o_;
  FrameField& f = f_;
  std::vector<double> rotation(f.frame.size(), 0.0);
  visited_ = 0;
  for (const auto& nodes : by_colour_) {
    std::vector<char> visit(nodes.size());
    for_nodes(static_cast<int>(nodes.size()), [&](int i) { visit[i] = must_visit(nodes[i]); });
    for (char x : visit) visited_ += x;
    for_nodes(static_cast<int>(nodes.size()), [&](int i) {
      if (!visit[i]) return;
      const int v = nodes[i];
      visited_at_[v] = phase_;
      // The paper's eq. (5): the weighted sum of the minimal rotations towards the neighbours, divided by the total
      // weight once that is above 1 (the plain sum would turn a node N times too far among smooth neighbours).
      // Among rough neighbours only (weights 1e-3) the node barely moves: what comes from a singularity spreads
      // slowly, as the paper intends.
      auto weight = [&](int w) { return heavy_[w] ? 1.0 : o.low_weight; };
      const double cv = weight(v);
      Vec3 sum{0, 0, 0};
      double total = 0, before = 0;
      for (int k = f.offset[v]; k < f.offset[v + 1]; ++k) {
        const int w = f.neighbours[k];
        const double c = weight(w);
        const Quaternion target = closest_representative(f.frame[v], f.frame[w]);
        const Vec3 r = rotation_vector(target * conjugate(f.frame[v]));
        sum = sum + c * r;
        total += c;
        before += (c + cv) * dot(r, r);  // |r| is the frame distance: the target is the closest representative
      }
      if (total <= 0) return;
      // Taken only if it lowers the node's share of the weighted energy sum over edges of (c_u + c_v) d(u, v)^2,
      // halved once if not: the weights are fixed for the sweep, the neighbours during the update, and nodes of one
      // colour are not adjacent, so every sweep lowers the weighted energy. (The unweighted energy may rise where a
      // rough node turns towards its smooth neighbours, which is what the weights are for.)
      auto local_energy = [&](const Quaternion& q) {
        double e = 0;
        for (int k = f.offset[v]; k < f.offset[v + 1]; ++k) {
          const int w = f.neighbours[k];
          const double d = frame_distance(q, f.frame[w]);
          e += (weight(w) + cv) * d * d;
        }
        return e;
      };
      Vec3 step = (1.0 / std::max(total, 1.0)) * sum;
      // Aligned with its neighbours already (most of a smooth field), or so nearly that the turn would move no point.
      if (dot(step, step) < o.min_rotation * o.min_rotation) return;
      for (int attempt = 0; attempt < 2; ++attempt, step = 0.5 * step) {
        const Quaternion moved = normalized(from_rotation_vector(step) * f.frame[v]);
        if (local_energy(moved) < before) {
          rotation[v] = norm(step);
          f.frame[v] = moved;
          moved_at_[v] = phase_;
          break;
        }
      }
    });
    ++phase_;
  }
  return rotation.empty() ? 0.0 : *std::max_element(rotation.begin(), rotation.end());
}

double smoothing_sweep(FrameField& f, const FrameFieldOptions& o) { return FrameSmoother(f, o).sweep(); }

}  // namespace hexdom
