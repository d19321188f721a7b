// Internal to src/resample: one attempt at resampling the boundary, with some patches keeping their input, and the
// named steps it goes through (resample_patches calls them in this order):
//   sample_curves (resample_curves.cpp)     the feature curves cut into near-equal segments of about h;
//   keep_patch / resample_patch             per patch: its input triangles, or points laid along the cross field in
//     (resample_patch.cpp)                  its parametrisation and a constrained triangulation of them;
//   accept_attempt (resample_accept.cpp)    the whole checked: topology, validity, volume (and who moved it).
#pragma once
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "core/nearest.hpp"
#include "core/topology.hpp"
#include "hexdom/boundary_resample.hpp"
#include "resample/patch_map.hpp"

namespace hexdom::resampling {

using Tri3 = K::Triangle_3;
using TriIt = std::vector<Tri3>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<K, TriIt>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

// The share of the volume tolerance a whole boundary may use when it is judged against the solid's own volume (a
// remeshing; a CAD model's resampling): the mesh's cells move it a little further, peeled slivers and the
// optimization's slides (hinge: +0.44 % on its remeshed triangles, +0.52 % in its cells; linkrods.step -0.50 % on
// its resampled triangles, -0.51 % in its cells).
constexpr double whole_volume_share = 0.85;

struct CurvePoint {
  Point p;
  int a, b;  // the input edge it lies on (a == b at an input vertex; -1 for a point laid on a patch)
  double t;  // position along it
};

struct Segment {
  int a, b;                  // new points
  std::vector<int> patches;  // that the curve borders: two, or more where solids share a face
  bool resampled;            // false: an input edge (the curve borders a kept patch)
  bool borders(int p) const { return std::find(patches.begin(), patches.end(), p) != patches.end(); }
};

struct Attempt {
  Attempt(const Surface& surface, const FeatureGraph& features, const SurfaceCrossField& cross,
          const ResampleOptions& options, const std::vector<char>& kept)
      : s(surface),
        f(features),
        field(cross),
        o(options),
        keep(kept),
        h(options.size),
        edge_tris(triangles_at_edges(surface.triangles)),
        nearest_vertex(surface.points) {
    out.surface = surface;
  }

  const Surface& s;
  const FeatureGraph& f;
  const SurfaceCrossField& field;
  const ResampleOptions& o;
  const std::vector<char>& keep;  // per patch (numbered after the seams): keeps its input triangles
  const double h;
  const std::map<Edge, std::vector<int>> edge_tris;  // which patches a curve separates
  const NearestPoints nearest_vertex;                // of the input

  ResampledBoundary out;
  std::vector<CurvePoint> points;  // curve points first, then patch points
  std::map<int, int> at_vertex;    // input vertex -> new point
  std::vector<Segment> segments;   // of the curves
  std::vector<double> smooth;      // per point past the curves' (these: 1)
  std::vector<int> order;          // per point: its insertion order, -1 for curve and input points
  int inserted = 0;
  std::vector<Triangle> result;
  std::vector<int> result_patch;
  // Patches found unusable (resampled is then false); those whose map failed (no map, or a border that crosses
  // itself or two points at one place in it) also in `unmapped`: the caller cuts those into charts, keeps the
  // others, and tries again.
  std::vector<int> failed, unmapped;

  // The new point at input vertex v, made on first use.
  int vertex_point(int v) {
    const auto [it, fresh] = at_vertex.emplace(v, static_cast<int>(points.size()));
    if (fresh) points.push_back({s.points[v], v, v, 0.0});
    return it->second;
  }
  // The same, labelled (smoothness, order) when new: for points made after the curves.
  int labelled_vertex_point(int v) {
    const std::size_t before = points.size();
    const int id = vertex_point(v);
    if (points.size() > before) smooth.push_back(field.smoothness[v]), order.push_back(-1);
    return id;
  }
  void fail(int p, const std::string& why) {
    if (failed.empty()) out.why_not = why;
    failed.push_back(p);
  }
};

void sample_curves(Attempt& a);
void keep_patch(Attempt& a, int p, const std::vector<int>& tris);
void resample_patch(Attempt& a, int p, const std::vector<int>& tris);
// The surface of every patch's triangles, checked; `out.resampled` when it passes.
void accept_attempt(Attempt& a);

}  // namespace hexdom::resampling
