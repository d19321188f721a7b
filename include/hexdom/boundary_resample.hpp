// Boundary resampling (the end of the paper's section 3.4): feature curves sampled at spacing h, then points on
// each smooth patch laid along the cross field by the same smoothness-ordered (or frontal) insertion as in the
// volume, then a new triangulation of exactly those points, patch by patch in a parametrisation (planar patches:
// their plane; disk-like patches: Floater's mean-value map, CGAL). Watertight by construction: patches share the
// sampled curves.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "hexdom/cross_field.hpp"
#include "hexdom/defaults.hpp"
#include "hexdom/features.hpp"
#include "hexdom/point_insertion.hpp"
#include "hexdom/surface.hpp"

namespace hexdom {

struct ResampleOptions {
  double size = 0.0;  // h (required)
  Insertion mode = Insertion::smooth;
  std::uint64_t seed = 0;
  // The size field: the spacing at a point, where it is below `size` (empty: `size` everywhere).
  std::function<double(const Point&)>
      size_at;  // as InsertionOptions::seed: ties in the queue by a hash of it instead of by age
  double exclusion =
      defaults::surface_exclusion;   // kept points at least this * h apart (L-infinity in the cross's frame)
  double max_volume_change = 0.005;  // relative: a resampled boundary enclosing more or less than this is refused
  double max_deviation = 0.2;        // input vertices farther than this * h from the new faces become points too
  double max_kept_area = 0.5;  // patches that cannot be resampled keep their input; past this share of the area, all do
  // When set, what is kept is then remeshed isotropically at h (halved while the volume moves too much, three times at
  // most, docs/algorithms.md); unset, it stays at the input's resolution.
  bool remesh_kept = false;
  // Per triangle of the surface, the face of its exact geometry (Surface::exact) it lies on; empty: none. With
  // `face_uv`, a patch on one face is laid out in that face's own (u, v) (the paper's way): its points put on the face
  // itself, triangulated in its parameter plane and flipped to Delaunay on the surface. Off by default: on the STEP
  // parts CGAL's maps of the triangles give more hexahedra (docs/benchmarks.md, "Each face in its own (u, v)").
  std::vector<int> model_face;
  bool face_uv = false;
};

struct ResampledBoundary {
  bool resampled = false;        // false: nothing could be resampled; `surface` is then the input (or remeshed)
  std::string why_not;           // why not, naming the patch; when resampled, which patches kept their input and why
  std::size_t kept_patches = 0;  // patches that kept their input triangles (not a disk, an invalid triangulation...)
  double kept_area = 0;          // their share of the surface's area
  // Of those, remeshed isotropically (remesh_kept): then no triangle keeps its input, and `surface` differs from the
  // input even when `resampled` is false.
  bool remeshed = false;
  double remesh_size = 0;                // the edge length it was remeshed at
  std::size_t added_input_vertices = 0;  // input vertices made points (max_deviation)
  double min_step = 1;         // the smallest step taken on a bending curve or a curved patch, in units of h (1: none)
  Point min_step_at{0, 0, 0};  // where it was taken
  Surface surface;             // with `patch` per triangle: the feature patch it lies in
  std::vector<double> smoothness;  // per vertex (2D cross-field smoothness there)
  std::vector<int> order;          // per vertex: insertion order (curve points first, -1 for them)
  std::size_t curve_points = 0, patch_points = 0;
  std::size_t seams = 0;  // cuts that opened curved patches with several border loops into disks (patch_cuts.hpp)
  // Slivers of the resampled surface (resample/open_caps.hpp): caps flipped open, needles' short edges collapsed.
  std::size_t caps_opened = 0, needles_collapsed = 0;
  std::size_t face_maps = 0;      // patches mapped by their CAD face's own (u, v) (ResampleOptions::model_face)
  std::size_t surface_flips = 0;  // edges of those flipped to Delaunay on the surface
};

// The fraction of triangles that pair into quads whose corner angles are all within 45-135 degrees (two triangles
// across an edge, on one patch): greedy by how square the quad is, then one pass of augmenting paths of length 3.
// Not a maximum matching (no Blossom in Debian's C++ packages), a lower bound of it.
double quad_pairing_ratio(const Surface& surface);

// The spacing the resampled boundary actually has, per vertex: along the feature curves (split into whole numbers of
// segments, so a little off h) the mean length of the adjacent curve segments; elsewhere that of the nearest curve
// vertex; h where there is no curve. The volume points are laid at this spacing so that their lattice ends on the
// boundary's grid instead of drifting by the rounding of every curve.
std::vector<double> boundary_spacing(const Surface& surface, const FeatureGraph& features, double h);

// Where the boundary's own edges are much shorter than h (remeshed finer where a wall is thin or a radius small, or
// an input kept as it is), the spacing lowered to their mean length at each vertex (never under h / 16): the volume
// points then meet the boundary at its spacing instead of in slivers between its fine triangles and a lattice at h.
void follow_fine_edges(const Surface& surface, double h, std::vector<double>& spacing);

// How close the resampled boundary stays to the input and how well it pairs into quads, for `hexdom surface`.
struct ResampleMeasures {
  double input_to_new = 0, new_to_input = 0;  // largest vertex-to-surface distances, in units of h
  double min_angle = 0;                       // degrees
  int genus = 0;
  double pairing = 0, input_pairing = 0;  // quad_pairing_ratio of the new surface and of the input
};
ResampleMeasures measure_resampling(const Surface& input, const ResampledBoundary& resampled, double h);

// The warning when the spacing went below h somewhere (min_step < 1): how far and where, in one line.
std::string spacing_note(const ResampledBoundary& resampled);

ResampledBoundary resample_boundary(const Surface& surface, const FeatureGraph& features,
                                    const SurfaceCrossField& cross, const ResampleOptions& options);

// Every vertex of a surface made from an exact geometry put on it: on the face of its triangles' patch, on the edge
// two faces share, at the vertex more share (a chord error's move, far under the triangles' size). `group_of`: per
// patch of the surface, the geometry's face. Returns the largest move.
double snap_to_geometry(Surface& surface, const ExactGeometry& geometry, const std::vector<int>& group_of);

// A remeshed boundary made to follow the input within `max_deviation` * `size`: where input vertices lie farther
// from it (a scan's ears and claws, thinner than the size it was remeshed at, come out rounded), the triangles near
// them remeshed again at half the size, three times at most, each time kept only if still a valid solid of the same
// topology, with no smaller corner, and enclosing a volume no farther from the input's than before or than
// `max_volume_change`. `input_patch`: the input's smooth patch per triangle. Returns the rounds taken.
int fit_remeshing(Surface& remeshed, const Surface& input, const std::vector<int>& input_patch, double size,
                  double max_deviation, double max_volume_change);

// A surface remeshed isotropically at `target` edge length (CGAL, the feature curves kept) and, when it has an exact
// geometry, put back on it; patches and names as the input's. For CAD input: BRepMesh's triangles follow each face's
// parameter lines, long and thin on curved faces, and the resampling maps such patches into poorer point layouts.
Surface remesh_on_geometry(const Surface& surface, const FeatureGraph& features, double target);

}  // namespace hexdom
