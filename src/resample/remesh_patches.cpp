#include "resample/remesh_patches.hpp"

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cmath>
#include <map>

#include "core/nearest.hpp"
#include "hexdom/defaults.hpp"
#include "hexdom/error.hpp"

namespace hexdom::resampling {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using VertexIndex = Mesh::Vertex_index;
using FaceIndex = Mesh::Face_index;
using EdgeIndex = Mesh::Edge_index;

Mesh surface_mesh(const Surface& s) {
  Mesh m;
  m.reserve(s.points.size(), 3 * s.triangles.size() / 2, s.triangles.size());
  for (const Point& p : s.points) m.add_vertex(Kernel::Point_3(p[0], p[1], p[2]));
  for (const Triangle& t : s.triangles)
    if (m.add_face(VertexIndex(t[0]), VertexIndex(t[1]), VertexIndex(t[2])) == Mesh::null_face())
      throw Error(ExitCode::meshing_failed, "the surface is not manifold where it is to be remeshed");
  return m;
}

// The corners of the feature curves, which the remeshing must not move: not two feature edges at a vertex, or two
// turning sharply.
void fix_corners(const Mesh& m, Mesh::Property_map<EdgeIndex, bool> feature,
                 Mesh::Property_map<VertexIndex, bool> fixed) {
  const double turn = std::cos(defaults::corner_angle * M_PI / 180.0);
  for (VertexIndex v : m.vertices()) {
    std::vector<Kernel::Point_3> ends;
    for (auto h : CGAL::halfedges_around_target(m.halfedge(v), m))
      if (feature[m.edge(h)]) ends.push_back(m.point(m.source(h)));
    if (ends.empty()) continue;
    if (ends.size() != 2) {
      fixed[v] = true;
      continue;
    }
    const auto a = m.point(v) - ends[0], b = ends[1] - m.point(v);
    const double la = std::sqrt(a.squared_length()), lb = std::sqrt(b.squared_length());
    if (la > 0 && lb > 0 && (a * b) / (la * lb) < turn) fixed[v] = true;
  }
}

// Every vertex that moved put back exactly on the input: on the nearest input feature edge when it is on a feature,
// else on the nearest input triangle. The remeshing's own projection leaves the vertices of its last collapses and
// those sliding along a constraint on the chords between them; and a constrained vertex is not always where it was
// (the repair of the needles collapses onto either end), so a vertex is judged by where it is, not by its flag.
void project_onto_input(const Surface& s, const std::vector<int>& patch, const Surface& base, Mesh& m,
                        Mesh::Property_map<EdgeIndex, bool> feature) {
  using Seg = Kernel::Segment_3;
  std::vector<Seg> segs;
  auto at = [&](int v) { return Kernel::Point_3(s.points[v][0], s.points[v][1], s.points[v][2]); };
  std::map<std::array<int, 2>, int> first_patch;
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const Triangle& x = s.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const std::array<int, 2> e{std::min(x[k], x[(k + 1) % 3]), std::max(x[k], x[(k + 1) % 3])};
      const auto [it, fresh] = first_patch.emplace(e, patch[t]);
      if (!fresh && it->second != patch[t]) segs.emplace_back(at(e[0]), at(e[1]));
    }
  }
  using SegTree = CGAL::AABB_tree<
      CGAL::AABB_traits<Kernel, CGAL::AABB_segment_primitive<Kernel, std::vector<Seg>::const_iterator>>>;
  const NearestOnTriangles on_triangles(s.points, s.triangles);
  SegTree on_segments(segs.begin(), segs.end());
  if (!segs.empty()) on_segments.accelerate_distance_queries();
  for (VertexIndex v : m.vertices()) {
    const auto& x = m.point(v);
    if (v.idx() < base.points.size() && x.x() == base.points[v.idx()][0] && x.y() == base.points[v.idx()][1] &&
        x.z() == base.points[v.idx()][2])
      continue;
    bool on_feature = false;
    for (auto h : CGAL::halfedges_around_target(m.halfedge(v), m)) on_feature |= feature[m.edge(h)];
    if (on_feature && !segs.empty()) {
      m.point(v) = on_segments.closest_point(x);
    } else {
      const Point c = on_triangles.closest({x.x(), x.y(), x.z()});
      m.point(v) = Kernel::Point_3(c[0], c[1], c[2]);
    }
  }
}

}  // namespace

Surface remesh_patches(const Surface& s, const RemeshRequest& request) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  Mesh m = surface_mesh(s);
  auto patch = m.add_property_map<FaceIndex, int>("f:patch", -1).first;
  auto feature = m.add_property_map<EdgeIndex, bool>("e:feature", false).first;
  auto fixed = m.add_property_map<VertexIndex, bool>("v:fixed", false).first;
  const std::size_t nt = s.triangles.size();
  std::vector<char> near_selected(s.points.size(), 0);
  for (std::size_t t = 0; t < nt; ++t) {
    patch[FaceIndex(t)] = request.patch[t];
    if (request.selected[t])
      for (int v : s.triangles[t]) near_selected[v] = 1;
  }
  std::vector<FaceIndex> faces;
  for (std::size_t t = 0; t < nt; ++t) {
    const Triangle& x = s.triangles[t];
    if (near_selected[x[0]] || near_selected[x[1]] || near_selected[x[2]])
      faces.push_back(FaceIndex(t));
    else
      for (int v : x) fixed[VertexIndex(v)] = true;
  }
  for (EdgeIndex e : m.edges()) {
    const auto h = m.halfedge(e);
    feature[e] = patch[m.face(h)] != patch[m.face(m.opposite(h))];
  }
  fix_corners(m, feature, fixed);
  PMP::isotropic_remeshing(faces, request.target, m,
                           CGAL::parameters::number_of_iterations(request.iterations)
                               .edge_is_constrained_map(feature)
                               .vertex_is_constrained_map(fixed)
                               .face_patch_map(patch)
                               .protect_constraints(false)
                               .relax_constraints(true));
  // The needles and caps left where a corner or a short feature edge stopped the collapses: flipped or collapsed
  // where that keeps the features (CGAL's experimental repair, its thresholds: caps over 160 degrees, needles four
  // times longer than wide, collapses up to half the target).
  std::vector<FaceIndex> remeshed;
  for (FaceIndex f : m.faces())
    for (VertexIndex v : CGAL::vertices_around_face(m.halfedge(f), m))
      if (!fixed[v]) {
        remeshed.push_back(f);
        break;
      }
  PMP::experimental::remove_almost_degenerate_faces(
      remeshed, m, std::cos(160.0 * M_PI / 180.0), 4.0, 0.5 * request.target,
      CGAL::parameters::edge_is_constrained_map(feature).vertex_is_constrained_map(fixed));
  project_onto_input(*request.input, request.input_patch, s, m, feature);
  m.collect_garbage();
  Surface out;
  out.points.reserve(m.number_of_vertices());
  for (VertexIndex v : m.vertices()) {
    const auto& p = m.point(v);
    out.points.push_back({p.x(), p.y(), p.z()});
  }
  for (FaceIndex f : m.faces()) {
    Triangle t;
    int k = 0;
    for (VertexIndex v : CGAL::vertices_around_face(m.halfedge(f), m)) t[k++] = static_cast<int>(v.idx());
    out.triangles.push_back(t);
    out.patch.push_back(patch[f]);
  }
  return out;
}

}  // namespace hexdom::resampling
