// The only module that knows the order of the stages: surface file in, volume mesh out.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "hexdom/boundary_resample.hpp"
#include "hexdom/cross_field.hpp"
#include "hexdom/features.hpp"
#include "hexdom/frame_field.hpp"
#include "hexdom/mixed_mesh.hpp"
#include "hexdom/optimize.hpp"
#include "hexdom/point_insertion.hpp"
#include "hexdom/recombine.hpp"
#include "hexdom/stats.hpp"
#include "hexdom/validate.hpp"

namespace hexdom {

struct MeshOptions {
  double size = 0.0;            // target edge length h; 0: the bounding-box diagonal / default_size_divisor
  bool resample_surface = true;  // boundary resampled along the cross field (false, or when that fails: the input's)
  double feature_angle = 35.0;  // degrees
  FrameFieldOptions frames;     // its size is set from `size`
  InsertionOptions insertion;
  RecombineOptions recombine;
  OptimizeOptions optimize;
  // Called with the boundary and the inserted points just before TetGen (benchmarks time TetGen alone on them).
  std::function<void(const Surface& boundary, const std::vector<Point>& interior)> before_tetgen;
};
constexpr double default_size_divisor = 25.0;

struct StageTime {
  std::string stage;
  double seconds;
};

struct MeshResult {
  MixedMesh mesh;
  MeshStats stats;
  SurfaceReport surface;
  double size = 0.0;  // the h actually used
  std::size_t steiner_points = 0;
  std::size_t inserted_points = 0;
  std::string boundary = "kept";  // "resampled", "partly resampled" (some patches kept their input) or "kept"
  std::string resample_note;  // why the boundary, or some of its patches, kept the input triangles
  double thinnest_wall = HUGE_VAL;  // of the input, in units of h (InsideTest::thinnest_wall)
  Point thinnest_wall_at{0, 0, 0};
  FrameFieldStats frames;
  RecombineStats recombination;
  OptimizeStats optimization;
  std::vector<StageTime> timings;
  // Per point of `mesh` (the paper's Fig. 5(d)): when it joined (0 for the boundary seeds, k for the k-th inserted
  // point) and the frame-field smoothness there; NaN for points TetGen or the recombination added.
  std::vector<double> point_order, point_smoothness;
};

// Progress, for the CLI to show or not: (message, -1) when a stage begins, (message, fraction in [0, 1]) as a long
// stage (smoothing, point insertion, recombination) goes on.
using Progress = std::function<void(const std::string& message, double fraction)>;

MeshResult mesh_file(const std::string& input, const MeshOptions& options, const Progress& progress = {});

// `hexdom field`: the surface cross field and the smoothed 3D frame field of a surface file.
struct FieldOptions {
  double feature_angle = 35.0;
  FrameFieldOptions frames;
};
struct FieldResult {
  Surface surface;
  SurfaceReport report;
  FeatureGraph features;
  SurfaceCrossField cross;
  FrameField field;
  std::vector<StageTime> timings;
};
FieldResult field_file(const std::string& input, const FieldOptions& options, const Progress& progress = {});
// Writes the background mesh with the frames (u, v, w), smoothness, size and boundary flag to `path` (.vtu), and
// the surface with its cross field next to it (`<stem>_surface.vtu`). Returns the second path.
std::string write_field(const FieldResult& field, const std::string& path);

// `hexdom surface`: the boundary resampled along the cross field, and how close and quad-friendly it is. A boundary
// that cannot be resampled is not an error here (`result.resampled` is false, `result.why_not` says why).
struct SurfaceRun {
  ResampleOptions options;  // the size actually used (0 in: the bounding-box diagonal / default_size_divisor)
  ResampledBoundary result;
  ResampleMeasures measures;  // when resampled
  std::vector<StageTime> timings;
};
SurfaceRun surface_file(const std::string& input, const ResampleOptions& options);

// `hexdom recombine`: a tet mesh file (anyone's) in, the recombined mesh out.
MeshResult recombine_file(const std::string& input, const RecombineOptions& options,
                          const OptimizeOptions& optimize = {}, const Progress& progress = {});

}  // namespace hexdom
