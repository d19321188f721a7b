#include "hexdom/inside.hpp"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <boost/variant/get.hpp>

#include <algorithm>
#include <cmath>

namespace hexdom {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using KPoint = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<KPoint>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;
}  // namespace

struct InsideTest::Impl {
  Mesh mesh;
  Tree tree;  // one tree serves both queries
  std::unique_ptr<CGAL::Side_of_triangle_mesh<Mesh, Kernel>> side;
};

InsideTest::InsideTest(const Surface& s) : impl_(std::make_unique<Impl>()) {
  std::vector<Mesh::Vertex_index> v;
  v.reserve(s.points.size());
  for (const Point& p : s.points) v.push_back(impl_->mesh.add_vertex(KPoint(p[0], p[1], p[2])));
  // The surface was validated (closed, manifold, oriented) before it got here, so every face adds.
  for (const Triangle& t : s.triangles) impl_->mesh.add_face(v[t[0]], v[t[1]], v[t[2]]);
  impl_->tree.insert(faces(impl_->mesh).first, faces(impl_->mesh).second, impl_->mesh);
  impl_->tree.build();
  impl_->tree.accelerate_distance_queries();
  impl_->side = std::make_unique<CGAL::Side_of_triangle_mesh<Mesh, Kernel>>(impl_->tree);
}

InsideTest::~InsideTest() = default;

bool InsideTest::inside(const Point& p) const {
  return (*impl_->side)(KPoint(p[0], p[1], p[2])) == CGAL::ON_BOUNDED_SIDE;
}

InsideTest::Wall InsideTest::thinnest_wall() const {
  const std::vector<double> t = wall_thickness();
  const Mesh& m = impl_->mesh;
  Wall wall;
  for (const auto v : m.vertices())
    if (t[v.idx()] < wall.thickness)
      wall.thickness = t[v.idx()], wall.at = {m.point(v).x(), m.point(v).y(), m.point(v).z()};
  return wall;
}

std::vector<double> InsideTest::wall_thickness() const {
  const Mesh& m = impl_->mesh;
  std::vector<double> thickness(m.number_of_vertices(), HUGE_VAL);
  const auto box = impl_->tree.bbox();
  const double hair = 1e-6 * std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                       CGAL::square(box.zmax() - box.zmin()));
  for (const auto v : m.vertices()) {
    // The angle-blind area-weighted normal: pointing out on a closed, outward-oriented surface.
    Kernel::Vector_3 n(0, 0, 0);
    // Skipped: the faces around its neighbours, which include its own (a sliver's far corner or a crack of the
    // input is no wall).
    std::vector<Mesh::Face_index> own;
    for (const auto w : CGAL::vertices_around_target(m.halfedge(v), m))
      for (const auto f : CGAL::faces_around_target(m.halfedge(w), m))
        if (f != Mesh::null_face()) own.push_back(f);
    for (const auto f : CGAL::faces_around_target(m.halfedge(v), m)) {
      if (f == Mesh::null_face()) continue;
      const auto h = m.halfedge(f);
      n = n + CGAL::cross_product(m.point(m.target(h)) - m.point(m.source(h)),
                                  m.point(m.target(m.next(h))) - m.point(m.source(h)));
    }
    if (n.squared_length() == 0) continue;
    // From a hair inside: a face through the vertex that is not one of its own (a T-junction of the input, a sliver's
    // far corner on it) would be a wall of thickness zero.
    const Kernel::Vector_3 inward = -n / std::sqrt(n.squared_length());
    const KPoint start = m.point(v) + hair * inward;
    const Kernel::Ray_3 ray(start, inward);
    const auto hit = impl_->tree.first_intersection(
        ray, [&](Mesh::Face_index f) { return std::find(own.begin(), own.end(), f) != own.end(); });
    if (!hit) continue;
    const KPoint* q = boost::get<KPoint>(&hit->first);
    if (!q) continue;  // along a face: no wall across
    const double d = std::sqrt(CGAL::to_double(CGAL::squared_distance(*q, m.point(v))));
    if (!(d > 2 * hair)) continue;
    thickness[v.idx()] = d;
  }
  return thickness;
}

double InsideTest::distance(const Point& p) const {
  return std::sqrt(CGAL::to_double(impl_->tree.squared_distance(KPoint(p[0], p[1], p[2]))));
}

double InsideTest::farthest(const std::vector<Point>& points) const {
  double worst = 0;
  for (const Point& p : points) worst = std::max(worst, distance(p));
  return worst;
}

}  // namespace hexdom
