// The size field h(x): the target edge length at every point of the part. Sources, combined by taking the minimum,
// then clipped to [size_min, size_max]: the global size (absolute, or a fraction of the bounding-box diagonal) and
// a user field (point samples of `size`, from any mesh file). The stages sample it where they place points: the
// feature curves and the boundary's 2D insertion, the background mesh's nodes (graded there, so that sizes change
// smoothly), and through them the 3D insertion.
#pragma once
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "hexdom/defaults.hpp"
#include "hexdom/features.hpp"
#include "hexdom/geometry.hpp"
#include "hexdom/surface.hpp"

namespace hexdom {

class NearestPoints;

// A user size field: `size` at each of `points` (the nodes of any mesh: tets, hexes or points alone).
struct SizeSamples {
  std::vector<Point> points;
  std::vector<double> size;
};

struct SizeOptions {
  double fraction = 0.0;  // with no absolute size: h = fraction * diagonal; 0: 1 / defaults::size_divisor
  double size_min = 0.0;  // every h at least this; 0: no floor
  double size_max = 0.0;  // every h at most this; 0: no ceiling
  double gradation = defaults::gradation;              // h(y) <= h(x) + (gradation - 1) |x - y| on the background mesh
  double curvature_angle = defaults::curvature_angle;  // degrees: h <= R * angle on the surface; 0: off
  double cells_across = defaults::cells_across;        // h <= wall thickness / this, and h <= a narrow face's
                                                       // width; 0: off
  SizeSamples user;                                    // --size-field: empty for none
  // The part meshed at the size its boundary was remeshed at, when that is finer than h (defaults.hpp).
  bool from_boundary = defaults::size_from_boundary;
  // A default h made finer for a part that holds fewer cubes of it than this (defaults.hpp); 0: off.
  double min_cubes = defaults::min_cubes;
};

// The size a part is meshed at instead of h when its boundary was remeshed whole at `remeshed_at`, finer than h (0:
// h stays): the volume's points at h against a boundary at h/4 make a layer of tetrahedra as deep as a thin part is
// (knot1: 34.9 % of the volume in hexahedra at h, 72.8 % at its boundary's h/4, with fewer cells). Only while the
// part at that size holds at most defaults::size_from_boundary_max_cubes (from `cubes_at_h`, volume / h^3).
double size_from_boundary(const SizeOptions& o, double h, double cubes_at_h, double remeshed_at);

// The size at which a part holding `cubes_at_h` cubes of h holds o.min_cubes, when that is finer than h (0: h stays).
double size_for_min_cubes(const SizeOptions& o, double h, double cubes_at_h);

// The global size: `size` when positive, else `fraction` of `box`'s diagonal (0: 1 / defaults::size_divisor).
// Throws Error(usage) when that is not a positive finite number.
double global_size(double size, double fraction, const BoundingBox& box);

// What the automatic sources measure on the input surface, per vertex: the largest curvature (1 / radius, 0 where
// flat; model_curvature, measured for the curvature source only) and the wall thickness along the inward normal
// (InsideTest::wall_thickness).
struct SurfaceMeasures {
  std::vector<Point> points;
  std::vector<double> curvature, thickness;
  std::vector<double> narrow;  // narrow_face_widths: used with the thickness source
};
std::vector<double> vertex_curvature(const Surface& surface, const FeatureGraph& features);
// On a CAD model (Surface::exact), the model's own curvature at each vertex: the largest over the faces of its
// triangles; vertex_curvature otherwise, and where the model cannot measure it.
std::vector<double> model_curvature(const Surface& surface, const FeatureGraph& features);
// Per vertex, how narrow its smooth patch is: on a feature curve, the distance to the nearest vertex of another curve
// of the same patch that shares no corner with it; spread over the surface with `gradation`; infinite elsewhere.
std::vector<double> narrow_face_widths(const Surface& surface, const FeatureGraph& features, double gradation);

// Which source sets h at a point.
enum class SizeSource { global, user, curvature, thickness, narrow_face };
constexpr int size_source_count = 5;
const char* size_source_name(SizeSource s);

class SizeField {
 public:
  // `size` > 0: the global size; else the fraction of `box`'s diagonal. Throws Error(usage) for a non-positive or
  // non-finite size, size_min > size_max or a gradation below 1; Error(invalid_geometry) when the user samples do
  // not cover `box` (`name` names the part in that message).
  // `measures`: needed by the curvature and thickness sources (ignored when both are off).
  SizeField(double size, const SizeOptions& options, const BoundingBox& box, const std::string& name = "surface",
            const SurfaceMeasures* measures = nullptr);
  ~SizeField();
  SizeField(const SizeField&) = delete;
  SizeField& operator=(const SizeField&) = delete;

  double global() const { return global_; }  // the global size, clipped
  // No source but the global size: every h(x) is global().
  bool uniform() const { return uniform_; }
  // h(p): the minimum of the sources at p, clipped; `on_surface`: p is on the boundary, where the curvature source
  // applies (inside, the gradation carries it).
  double at(const Point& p, bool on_surface = false) const;
  SizeSource source(const Point& p, bool on_surface = false) const;  // the source of that minimum
  double gradation() const { return gradation_; }

 private:
  double clip(double h) const;
  void add_surface_sources(const SizeOptions& options, const SurfaceMeasures* measures);
  std::pair<double, SizeSource> smallest(const Point& p, bool on_surface) const;
  double global_ = 0, min_ = 0, max_ = 0, gradation_ = 1;
  bool uniform_ = true;
  std::vector<double> user_size_;
  std::vector<double> curvature_size_, thickness_size_, narrow_size_;  // per surface vertex; empty when off
  std::unique_ptr<NearestPoints> nearest_user_, nearest_surface_;
};

// Lowers `size` (per node of a graph given by CSR `offset`, `neighbours`) until h(y) <= h(x) + (g - 1) |x - y| for
// every edge: Dijkstra from the smallest sizes, so each node takes the least bound over all paths.
void grade_sizes(const std::vector<Point>& points, const std::vector<int>& offset, const std::vector<int>& neighbours,
                 double g, std::vector<double>& size);

}  // namespace hexdom
