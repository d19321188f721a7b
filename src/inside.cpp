#include "hexdom/inside.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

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

double InsideTest::distance(const Point& p) const {
  return std::sqrt(CGAL::to_double(impl_->tree.squared_distance(KPoint(p[0], p[1], p[2]))));
}

}  // namespace hexdom
