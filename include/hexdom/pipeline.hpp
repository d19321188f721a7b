// The in-memory API: one function per command, plain data in and out, no file touched. The only module that knows
// the order of the stages. `hexdom/pipeline_files.hpp` wraps each function as read, call, write.
#pragma once
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "hexdom/boundary_resample.hpp"
#include "hexdom/cross_field.hpp"
#include "hexdom/defaults.hpp"
#include "hexdom/features.hpp"
#include "hexdom/frame_field.hpp"
#include "hexdom/mixed_mesh.hpp"
#include "hexdom/optimize.hpp"
#include "hexdom/point_insertion.hpp"
#include "hexdom/recombine.hpp"
#include "hexdom/size_field.hpp"
#include "hexdom/stats.hpp"
#include "hexdom/tet_mesh.hpp"
#include "hexdom/validate.hpp"

namespace hexdom {

// The timed stages, in pipeline order. Their names are the keys of the reports' "timings".
enum class Stage {
  read,
  validate,
  features_and_cross_field,
  size_field,
  features,
  cross_field,
  boundary_resampling,
  background_mesh,
  smoothing,
  point_insertion,
  tetrahedralize,
  recombine,
  optimization,
  statistics,
  measures,
};
const char* stage_name(Stage s);

struct StageTime {
  Stage stage;
  double seconds;
};
using Timings = std::vector<StageTime>;
double seconds_of(const Timings& timings, Stage stage);  // 0 when the stage did not run
double total_seconds(const Timings& timings);

// Progress, for the CLI to show or not: (message, -1) when a stage begins, (message, fraction in [0, 1]) as a long
// stage (smoothing, point insertion, recombination) goes on.
using Progress = std::function<void(const std::string& message, double fraction)>;

// ---- hexdom mesh: a closed surface in, a hex-dominant volume mesh out ----
// resample: along the cross field, what cannot be resampled kept as it is; remesh: the same, what cannot be resampled
// remeshed isotropically at h (ResampleOptions::remesh_kept); keep: the input as it is.
enum class BoundaryMode { resample, remesh, keep };
// resampled: along the cross field; partly remeshed: where that failed, remeshed isotropically at h; remeshed:
// remeshed whole; partly resampled: the patches that failed keep their input (remeshing off or failed); kept: the
// input as it is.
enum class BoundaryOutcome { resampled, partly_remeshed, remeshed, partly_resampled, kept };
// "resampled", "partly remeshed", "remeshed", "partly resampled", "kept"
const char* boundary_outcome_name(BoundaryOutcome b);
BoundaryOutcome boundary_outcome(const ResampledBoundary& b);

struct MeshOptions {
  double size = 0.0;   // target edge length h; 0: sizing.fraction of the bounding-box diagonal
  SizeOptions sizing;  // the rest of the size field: a fraction of the diagonal, clipping, gradation, a user field
  // remesh: the boundary resampled along the cross field, what cannot be remeshed at h (where that fails too, the
  // input's triangles); resample: without the remeshing; keep: the input's triangles are the boundary.
  BoundaryMode boundary = BoundaryMode::remesh;
  bool face_uv = false;  // a CAD model's faces resampled in their own (u, v) (ResampleOptions::face_uv)
  double feature_angle = defaults::feature_angle;  // degrees
  double max_cells = defaults::max_cells;          // a global size estimated to make more cells is refused
  FrameFieldOptions frames;                        // its size is set from `size`
  InsertionOptions insertion;
  RecombineOptions recombine;
  OptimizeOptions optimize;
  // Boundary groups merged and named (--group): ids as the output names them without it.
  std::vector<GroupMerge> groups;
  // Called with the boundary and the inserted points just before TetGen (benchmarks time TetGen alone on them).
  std::function<void(const Surface& boundary, const std::vector<Point>& interior)> before_tetgen;
};

// What a mesh run of a validated surface will take, known before it starts: the global h, the volume in cubes of
// side h (what --max-cells limits), the cells (each cube making some: tetrahedra and pyramids where hexahedra cannot
// go; and a boundary that keeps the input's triangles, cells along them) and the peak memory. The factors are fits over
// the real parts (docs/benchmarks.md, "Estimates"); a size field that refines
// (--size-field, --curvature-angle, --cells-across) makes more than estimated.
struct MeshEstimate {
  double size = 0;
  double cubes = 0;
  double cells = 0;
  double memory_bytes = 0;
};
MeshEstimate estimate_mesh(const SurfaceReport& surface, const MeshOptions& options);

struct MeshResult {
  MixedMesh mesh;
  MeshStats stats;
  SurfaceReport surface;  // the input's validation
  double size = 0.0;      // the global h actually used
  MeshEstimate estimate;  // what was expected before the run
  // The size field over the background mesh's nodes: smallest, mean and largest h, and per source (SizeSource) the
  // share of the nodes where it is the smallest (the nodes' sizes may be lower still: the boundary's spacing, the
  // gradation).
  double size_min = 0, size_mean = 0, size_max = 0;
  std::array<double, size_source_count> size_share{};
  std::size_t steiner_points = 0;
  std::size_t inserted_points = 0;
  // A CAD input: the boundary's largest move onto the model before the volume was meshed, and the mesh's boundary
  // vertices put on it at the end.
  double snap_before = 0;
  SnapStats snap;
  std::string cad_note;  // why a CAD model's own triangulation was kept instead of one remeshed at h
  BoundaryOutcome boundary = BoundaryOutcome::kept;
  std::string resample_note;        // why the boundary, or some of its patches, kept the input triangles
  std::string size_note;            // the global size clipped to the part's bounding-box diagonal, or taken finer
  double boundary_size = 0;         // the size a boundary remeshed whole was remeshed at (0: it was not)
  bool at_boundary_size = false;    // the volume meshed at boundary_size (--size-from-boundary on), not at h
  double thinnest_wall = HUGE_VAL;  // of the input, in units of h (InsideTest::thinnest_wall)
  Point thinnest_wall_at{0, 0, 0};
  double thinnest_wall_cells = HUGE_VAL;  // its thickness over the size field's h there: cells across it
  FrameFieldStats frames;
  RecombineStats recombination;
  OptimizeStats optimization;
  Timings timings;
  // Per point of `mesh` (the paper's Fig. 5(d)): when it joined (0 for the boundary seeds, k for the k-th inserted
  // point) and the frame-field smoothness there; NaN for points TetGen or the recombination added.
  std::vector<double> point_order, point_smoothness;
};

// The quality floor (docs/benchmarks.md): the volume within 0.5 % of the input's, at most 0.5 % of the cells below a
// scaled Jacobian of 0.1, none below 0.02.
bool meets_quality_floor(const MeshResult& r);
// The figures the floor judges, with the hex ratio, for the notes: "61.2 % of the volume in hexahedra, 0.62 % of the
// cells below 0.1, worst 0.012, volume -0.31 %".
std::string floor_figures(const MeshResult& r);
// Whether `finer` (a mesh at the boundary's size short of the floor) is no poorer than `at_h`: its volume within
// the rule, at most the share of cells below 0.1 that one has or the floor's, a worst cell at least 0.9 of its or
// the floor's, whichever is lower.
bool no_poorer(const MeshResult& finer, const MeshResult& at_h);
// Of two meshes of one part, whether `preferred` is kept over `other`: the one on the quality floor; both on it, the
// one with more of the volume in hexahedra; neither, `preferred` unless poorer (no_poorer).
bool kept_over(const MeshResult& preferred, const MeshResult& other);

// Validates `surface` (a refused one throws Error(invalid_geometry) with "`name`: why"), then runs every stage.
MeshResult mesh(const Surface& surface, const MeshOptions& options, const Progress& progress = {},
                const std::string& name = "surface");

// ---- hexdom field: the surface cross field and the smoothed 3D frame field ----
struct FieldOptions {
  double feature_angle = defaults::feature_angle;
  FrameFieldOptions frames;  // frames.size 0: size_fraction of the bounding-box diagonal, or its default share
  double size_fraction = 0;  // 0: the diagonal / defaults::size_divisor (as MeshOptions::sizing.fraction)
};
struct FieldResult {
  Surface surface;  // as validated (orientation repaired)
  SurfaceReport report;
  FeatureGraph features;
  SurfaceCrossField cross;
  FrameField field;
  Timings timings;
};
FieldResult field(const Surface& surface, const FieldOptions& options, const Progress& progress = {},
                  const std::string& name = "surface");

// ---- hexdom surface: the boundary resampled along the cross field ----
// A boundary that cannot be resampled is not an error here (`result.resampled` is false, `result.why_not` says why).
struct SurfaceOptions {
  double feature_angle = defaults::feature_angle;
  ResampleOptions resample;  // resample.size 0: size_fraction of the bounding-box diagonal, or its default share
  double size_fraction = 0;  // 0: the diagonal / defaults::size_divisor (as MeshOptions::sizing.fraction)
};
struct SurfaceResult {
  ResampleOptions options;  // as used (the size filled in)
  ResampledBoundary result;
  ResampleMeasures measures;  // of the new surface, or of the input when it is kept (distances 0)
  Timings timings;
};
SurfaceResult resample(const Surface& surface, const SurfaceOptions& options, const std::string& name = "surface");

// ---- hexdom recombine: anyone's tet mesh in, the recombined mesh out ----
struct RecombineRunOptions {
  RecombineOptions recombine;
  OptimizeOptions optimize;  // held to recombine's min_quality and max_warp_degrees
};
struct RecombineResult {
  MixedMesh mesh;
  MeshStats stats;
  RecombineStats recombination;
  OptimizeStats optimization;
  Timings timings;
};
RecombineResult recombine_tets(const TetMesh& tets, const RecombineRunOptions& options, const Progress& progress = {});

}  // namespace hexdom
