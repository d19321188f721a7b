#include "resample/remesh_patches.hpp"

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/tangential_relaxation.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <tuple>

#include "core/nearest.hpp"
#include "hexdom/defaults.hpp"
#include "hexdom/error.hpp"

namespace hexdom::resampling {

namespace {

// A patch under this share of target² is joined to a neighbour before remeshing (a triangle of the target size has
// 0.43 target²).
constexpr double small_patch_area = 0.05;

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

// The feature edges as a readable property map that answers false for an edge the mesh does not have (the null one).
struct FeatureOrNone {
  using key_type = EdgeIndex;
  using value_type = bool;
  using reference = bool;
  using category = boost::readable_property_map_tag;
  const Mesh* mesh;
  Mesh::Property_map<EdgeIndex, bool> feature;
  friend bool get(const FeatureOrNone& m, EdgeIndex e) { return e.idx() < m.mesh->num_edges() && m.feature[e]; }
};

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

// Every vertex that moved put back exactly on the input: on the input's feature edges between the same two patches
// when it is on a feature, else on the input triangles of its own patch. The remeshing's own projection leaves the
// vertices of its last collapses and those sliding along a constraint on the chords between them; and a constrained
// vertex is not always where it was (the repair of the needles collapses onto either end), so a vertex is judged by
// where it is, not by its flag. Its own patch, not the nearest triangle of any: across a wall thinner than the
// remeshing's steps the nearest input point can be on the other side, and the two sides would cross.
void project_onto_input(const Surface& s, const std::vector<int>& patch, const Surface& base, Mesh& m,
                        Mesh::Property_map<FaceIndex, int> face_patch, Mesh::Property_map<EdgeIndex, bool> feature) {
  using Seg = Kernel::Segment_3;
  using SegTree = CGAL::AABB_tree<
      CGAL::AABB_traits<Kernel, CGAL::AABB_segment_primitive<Kernel, std::vector<Seg>::const_iterator>>>;
  using PatchPair = std::array<int, 2>;
  auto pair_of = [](int a, int b) { return PatchPair{std::min(a, b), std::max(a, b)}; };
  auto at = [&](int v) { return Kernel::Point_3(s.points[v][0], s.points[v][1], s.points[v][2]); };
  std::map<PatchPair, std::vector<Seg>> segs;
  std::map<std::array<int, 2>, int> first_patch;
  std::map<int, std::vector<Triangle>> triangles;
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const Triangle& x = s.triangles[t];
    triangles[patch[t]].push_back(x);
    for (int k = 0; k < 3; ++k) {
      const std::array<int, 2> e{std::min(x[k], x[(k + 1) % 3]), std::max(x[k], x[(k + 1) % 3])};
      const auto [it, fresh] = first_patch.emplace(e, patch[t]);
      if (!fresh && it->second != patch[t]) segs[pair_of(it->second, patch[t])].emplace_back(at(e[0]), at(e[1]));
    }
  }
  std::map<PatchPair, SegTree> on_segments;
  for (auto& [pair, list] : segs) {
    SegTree& tree = on_segments[pair];
    tree.insert(list.begin(), list.end());
    tree.accelerate_distance_queries();
  }
  std::map<int, NearestOnTriangles> on_triangles;
  for (const auto& [p, list] : triangles)
    on_triangles.emplace(std::piecewise_construct, std::forward_as_tuple(p), std::forward_as_tuple(s.points, list));
  for (VertexIndex v : m.vertices()) {
    const auto& x = m.point(v);
    if (v.idx() < base.points.size() && x.x() == base.points[v.idx()][0] && x.y() == base.points[v.idx()][1] &&
        x.z() == base.points[v.idx()][2])
      continue;
    // The patch pairs of the feature edges at the vertex (one on a curve; more only at a corner moved by a repair,
    // which goes on the nearest of them), and its patches.
    Kernel::Point_3 best = x;
    double best_distance = std::numeric_limits<double>::infinity();
    bool on_feature = false;
    for (auto h : CGAL::halfedges_around_target(m.halfedge(v), m)) {
      if (!feature[m.edge(h)] || m.is_border(m.edge(h))) continue;
      const auto it = on_segments.find(pair_of(face_patch[m.face(h)], face_patch[m.face(m.opposite(h))]));
      if (it == on_segments.end()) continue;
      on_feature = true;
      const Kernel::Point_3 c = it->second.closest_point(x);
      if (const double d = CGAL::squared_distance(c, x); d < best_distance) best = c, best_distance = d;
    }
    if (!on_feature)
      for (auto f : CGAL::faces_around_target(m.halfedge(v), m)) {
        const auto it = f == Mesh::null_face() ? on_triangles.end() : on_triangles.find(face_patch[f]);
        if (it == on_triangles.end()) continue;
        const Point c = it->second.closest({x.x(), x.y(), x.z()});
        const Kernel::Point_3 q(c[0], c[1], c[2]);
        if (const double d = CGAL::squared_distance(q, x); d < best_distance) best = q, best_distance = d;
      }
    m.point(v) = best;
  }
}

// Patches much smaller than a triangle of the target size joined to the neighbour they share their longest border
// with, smallest first: a sliver of a CAD triangulation or a scan is a patch of its own when its normal is off, and
// its border, kept as feature curves, would keep its corners a sliver apart and pull its vertices onto one point.
void join_small_patches(const Surface& s, double target, std::vector<int>& patch) {
  std::map<int, double> area;
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const Triangle& x = s.triangles[t];
    area[patch[t]] += 0.5 * norm(cross(s.points[x[1]] - s.points[x[0]], s.points[x[2]] - s.points[x[0]]));
  }
  std::vector<std::pair<double, int>> small;
  for (const auto& [p, a] : area)
    if (a < small_patch_area * target * target) small.emplace_back(a, p);
  if (small.empty()) return;
  std::sort(small.begin(), small.end());
  std::map<std::array<int, 2>, std::vector<std::size_t>> edge_faces;
  for (std::size_t t = 0; t < s.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = s.triangles[t][k], b = s.triangles[t][(k + 1) % 3];
      edge_faces[{std::min(a, b), std::max(a, b)}].push_back(t);
    }
  std::map<int, std::map<int, double>> border;  // patch -> neighbour patch -> length shared
  for (const auto& [e, fs] : edge_faces)
    if (fs.size() == 2 && patch[fs[0]] != patch[fs[1]]) {
      const double length = norm(s.points[e[1]] - s.points[e[0]]);
      border[patch[fs[0]]][patch[fs[1]]] += length;
      border[patch[fs[1]]][patch[fs[0]]] += length;
    }
  std::map<int, int> joined_to;
  auto final_patch = [&](int p) {
    for (auto it = joined_to.find(p); it != joined_to.end(); it = joined_to.find(p)) p = it->second;
    return p;
  };
  for (const auto& [a, p] : small) {
    (void)a;
    int best = -1;
    double longest = 0;
    for (const auto& [q, length] : border[p])
      if (final_patch(q) != p && length > longest) best = q, longest = length;
    if (best >= 0) joined_to[p] = final_patch(best);
  }
  for (int& x : patch) x = final_patch(x);
}

}  // namespace

std::vector<char> within_rings(const Surface& s, std::vector<char> selected, int rings) {
  std::vector<char> marked(s.points.size(), 0);
  for (int ring = 0; ring < rings; ++ring) {
    for (std::size_t t = 0; t < s.triangles.size(); ++t)
      if (selected[t])
        for (int v : s.triangles[t]) marked[v] = 1;
    for (std::size_t t = 0; t < s.triangles.size(); ++t)
      for (int v : s.triangles[t]) selected[t] |= marked[v];
  }
  return selected;
}

Surface remesh_patches(const Surface& s, const RemeshRequest& request) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  Mesh m = surface_mesh(s);
  auto patch = m.add_property_map<FaceIndex, int>("f:patch", -1).first;
  auto feature = m.add_property_map<EdgeIndex, bool>("e:feature", false).first;
  auto fixed = m.add_property_map<VertexIndex, bool>("v:fixed", false).first;
  const std::size_t nt = s.triangles.size();
  const std::vector<char> remeshed_faces = within_rings(s, request.selected, 1);
  std::vector<FaceIndex> faces;
  for (std::size_t t = 0; t < nt; ++t) {
    if (remeshed_faces[t])
      faces.push_back(FaceIndex(t));
    else
      for (int v : s.triangles[t]) fixed[VertexIndex(v)] = true;
  }
  std::vector<int> joined = request.patch;
  join_small_patches(s, request.target, joined);
  for (std::size_t t = 0; t < nt; ++t) patch[FaceIndex(t)] = joined[t];
  for (EdgeIndex e : m.edges()) {
    const auto h = m.halfedge(e);
    feature[e] = patch[m.face(h)] != patch[m.face(m.opposite(h))];
  }
  fix_corners(m, feature, fixed);
  try {
    PMP::isotropic_remeshing(faces, request.target, m,
                             CGAL::parameters::number_of_iterations(request.iterations)
                                 .edge_is_constrained_map(feature)
                                 .vertex_is_constrained_map(fixed)
                                 .face_patch_map(patch)
                                 .protect_constraints(false)
                                 .relax_constraints(true)
                                 .number_of_relaxation_steps(request.relax_after ? 0 : 1));
  } catch (const std::out_of_range&) {
    // CGAL 5.5 looks up a patch it did not index when a flip reaches a face beside the selection on a patch of its
    // own (Incremental_remesher::check_normals): the selection is given up, not the run.
    throw Error(ExitCode::meshing_failed, "the remeshing reached a patch outside its selection");
  }
  if (request.relax_after) {
    std::vector<VertexIndex> free;
    for (VertexIndex v : m.vertices())
      if (!fixed[v]) free.push_back(v);
    PMP::tangential_relaxation(free, m,
                               CGAL::parameters::number_of_iterations(request.iterations)
                                   .edge_is_constrained_map(FeatureOrNone{&m, feature})
                                   .vertex_is_constrained_map(fixed)
                                   .relax_constraints(true));
  }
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
  // The input's small patches joined as the remeshed surface's were: a vertex over one is put back on it, not on the
  // border of the patch it joined (femur's spikes drew several vertices onto one point).
  std::vector<int> input_joined = request.input_patch;
  join_small_patches(*request.input, request.target, input_joined);
  project_onto_input(*request.input, input_joined, s, m, patch, feature);
  PMP::remove_degenerate_faces(m);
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
