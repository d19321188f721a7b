// The 3D frame field (the paper's sections 3.2-3.3): a background tet mesh, a frame per node (boundary frames from
// the cross field, interior ones from the nearest boundary node), smoothed by rotation averaging, and the scalar
// smoothness of every node.
#pragma once
#include <functional>
#include <vector>

#include "hexdom/cross_field.hpp"
#include "hexdom/defaults.hpp"
#include "hexdom/features.hpp"
#include "hexdom/frame.hpp"
#include "hexdom/progress.hpp"
#include "hexdom/tet_mesh.hpp"

namespace hexdom {

enum class SmoothnessEstimator {
  minimal_rotation,  // 1 - mean d(F_i, F_j) / (pi/4), d the smallest rotation over the 24 symmetries (default)
  paper              // the same with the paper's two-rotation estimate alpha1 + alpha2
};

// How interior frames start before smoothing.
enum class FrameInit {
  nearest,    // the nearest boundary node's frame (the paper's section 3.2)
  smoothest,  // grown from the boundary, the smoothest boundary regions first (docs/algorithms.md)
  flat        // grown so from the flat regions of the boundary only (frames and sizes); with none, the principal axes
};

struct FrameFieldOptions {
  double size = 0.0;  // target edge length h; 0: bounding-box diagonal / defaults::size_divisor
  // The background mesh's tets are bounded by the volume of a regular tet of this edge, in units of h: 1.1 gives a
  // quarter fewer nodes than 1.0 and half a point more hexes on average over 24 cases (docs/benchmarks.md); coarser
  // loses the paper's case.
  double background_edge = 1.1;
  int iterations = defaults::smooth_iterations;  // smoothing sweeps at most (the paper: 20)
  double tolerance = 1e-4;                       // stop when the largest rotation of a sweep is below this (radians)
  // A node turns only by more than this (radians). Smaller turns move no point (1e-6 h at distance h) but spread
  // through the whole field, costing visits and making an aligned region's smoothness 1 - 1e-9 instead of 1.
  double min_rotation = 1e-6;
  double smooth_threshold = 0.85;  // neighbours at least this smooth get weight 1 ...
  double low_weight = 1e-3;        // ... the others this (Gmsh's values)
  SmoothnessEstimator estimator = SmoothnessEstimator::minimal_rotation;
  FrameInit init = FrameInit::flat;
  double init_bin = 0.05;  // smoothest: boundary smoothness compared in steps of this, then distance decides
  double flat_bin = 0.1;   // flat: the same, the top step [0.9, 1] one
  // flat: a boundary node is on a flat region where the normal turns by less than this over one cell (radians;
  // 0.05: a sphere of radius 20 h is flat, one of 10 h is not), in a region of at least this many such nodes (a
  // face some 10 cells across).
  double flat_turn = 0.05;
  int flat_region_nodes = 100;
  // Per surface vertex: the target spacing there (boundary_spacing of a resampled boundary). Interior nodes take the
  // size of the boundary node their frame came from. Empty: `size` everywhere.
  std::vector<double> boundary_size;
  // The size field (at a point, on the boundary or not): every node's size lowered to it, then graded by
  // `gradation` (empty: as above).
  std::function<double(const Point&, bool on_boundary)> size_at;
  double gradation = defaults::gradation;
  StageProgress progress;                  // after each smoothing sweep
  StageProgress background_progress;       // after each of TetGen's steps on the background mesh
  std::function<void()> smoothing_begins;  // between the background mesh and the first sweep
};

struct FrameFieldStats {
  std::size_t nodes = 0, boundary_nodes = 0, colours = 0;
  int sweeps = 0;
  std::size_t visits = 0;  // node visits over all sweeps (FrameSmoother skips the nodes whose inputs are unchanged)
  double last_max_rotation = 0;                // radians
  double energy_before = 0, energy_after = 0;  // sum over edges of d^2
  double smoothness_min = 0, smoothness_mean = 0;
  double seconds_background = 0, seconds_smoothing = 0;
};

struct FrameField {
  TetMesh mesh;                         // the background mesh
  std::vector<Quaternion> frame;        // per node
  std::vector<double> smoothness;       // per node, in [0, 1]
  std::vector<double> size;             // per node: the target edge length there
  std::vector<char> boundary;           // per node: on the surface (frame fixed)
  std::vector<int> offset, neighbours;  // node adjacency (CSR)
  std::vector<int> reverse;             // per CSR entry v -> w: the index of the entry w -> v
  std::vector<int> colour;              // interior nodes: independent sets swept in parallel; -1 on the boundary
  FrameFieldStats stats;
};

// Background mesh, boundary frames, interior initialisation, smoothing, smoothness.
FrameField build_frame_field(const Surface& surface, const FeatureGraph& features, const SurfaceCrossField& cross,
                             const FrameFieldOptions& options);

// Gauss-Seidel sweeps over the colours (src/frame_smoothing.cpp). Between sweeps it remembers what changed: a node
// whose frame, neighbours' frames and weight classes are all as they were at its last visit would choose again not
// to move, so it is not visited — the same field bit for bit as visiting every node, for the cost of the part of
// the field still moving. The field must not be changed by anything else between its sweeps.
class FrameSmoother {
 public:
  FrameSmoother(FrameField& field, const FrameFieldOptions& options);
  double sweep();  // the smoothness, then one sweep; returns the largest rotation (radians)
  std::size_t visited() const { return visited_; }  // nodes visited by the last sweep

 private:
  void update_weights();
  bool must_visit(int v) const;
  FrameField& f_;
  const FrameFieldOptions& o_;
  std::vector<std::vector<int>> by_colour_;
  std::vector<double> distance_;                         // per CSR entry, as frame_smoothness
  std::vector<int> visited_at_, moved_at_, changed_at_;  // phases (one per colour pass); -1: never
  std::vector<char> heavy_;                              // weight class: smoothness >= threshold
  int phase_ = 0, smoothness_phase_ = -1;
  std::size_t visited_ = 0;
};

// The pieces, for tests and benchmarks: one sweep from scratch (a new FrameSmoother's first), the smoothness of
// every node, the field energy.
double smoothing_sweep(FrameField& field, const FrameFieldOptions& options);
std::vector<double> frame_smoothness(const FrameField& field, SmoothnessEstimator estimator);
double frame_energy(const FrameField& field);
// Sum over edges of (c_u + c_v) d^2 with the weights of the current smoothness: what each sweep lowers.
double weighted_frame_energy(const FrameField& field, const FrameFieldOptions& options);

}  // namespace hexdom
