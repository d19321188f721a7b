// A patch's map to the plane, for the boundary resampling: its own plane when flat, else Floater's mean-value map
// of the disk (CGAL) onto a circle or a square.
#include "resample/patch_map.hpp"

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Surface_mesh_parameterization/Circular_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Mean_value_coordinates_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Square_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>

#include "resample/patch_cuts.hpp"

namespace hexdom::resampling {

namespace {

// The border's corners for a square map: the curve corners nearest to the quarters of the border's length, from
// the first; empty when the border has fewer than four.
std::vector<Mesh::Vertex_index> square_corners(const Mesh& mesh, Mesh::Halfedge_index border,
                                               const std::vector<char>& is_corner, const std::vector<int>& global) {
  std::vector<Mesh::Vertex_index> ring;
  std::vector<double> at{0.0};
  for (Mesh::Halfedge_index he : CGAL::halfedges_around_face(border, mesh)) {
    ring.push_back(mesh.source(he));
    at.push_back(at.back() +
                 std::sqrt(CGAL::squared_distance(mesh.point(mesh.source(he)), mesh.point(mesh.target(he)))));
  }
  std::vector<std::size_t> corner_at;
  for (std::size_t i = 0; i < ring.size(); ++i)
    if (is_corner[global[ring[i].idx()]]) corner_at.push_back(i);
  std::vector<Mesh::Vertex_index> square;
  if (corner_at.size() >= 4) {
    const double start = at[corner_at[0]], length = at.back();
    square.push_back(ring[corner_at[0]]);
    std::size_t last = 0;
    for (int q = 1; q < 4; ++q) {
      const double target = start + q * length / 4;
      std::size_t best = last + 1;
      for (std::size_t c = last + 1; c + (4 - q) <= corner_at.size(); ++c)
        if (std::fabs(at[corner_at[c]] - target) < std::fabs(at[corner_at[best]] - target)) best = c;
      square.push_back(ring[corner_at[best]]);
      last = best;
    }
  }
  return square;
}

}  // namespace

double angle_error(const Mesh& mesh, const Mesh::Property_map<Mesh::Vertex_index, P2>& map) {
  double e = 0;
  for (auto fh : mesh.faces()) {
    std::array<Mesh::Vertex_index, 3> c;
    int k = 0;
    for (auto vd : CGAL::vertices_around_face(mesh.halfedge(fh), mesh)) c[k++] = vd;
    for (int i = 0; i < 3; ++i) {
      const auto a = c[i], b = c[(i + 1) % 3], d = c[(i + 2) % 3];
      const K::Vector_3 u3 = mesh.point(b) - mesh.point(a), w3 = mesh.point(d) - mesh.point(a);
      const K::Vector_2 u2 = map[b] - map[a], w2 = map[d] - map[a];
      const double t3 = std::atan2(std::sqrt(CGAL::cross_product(u3, w3).squared_length()), u3 * w3);
      const double t2 = std::atan2(std::fabs(u2.x() * w2.y() - u2.y() * w2.x()), u2 * w2);
      e += std::fabs(t3 - t2);
    }
  }
  return e;
}

bool turns_one_way(const Mesh& mesh, const Mesh::Property_map<Mesh::Vertex_index, P2>& map) {
  int positive = 0, other = 0;
  for (auto fh : mesh.faces()) {
    std::array<P2, 3> c;
    int k = 0;
    for (auto vd : CGAL::vertices_around_face(mesh.halfedge(fh), mesh)) c[k++] = map[vd];
    (CGAL::orientation(c[0], c[1], c[2]) == CGAL::POSITIVE ? positive : other) += 1;
  }
  return positive == 0 || other == 0;
}

std::string map_patch(const Surface& s, const std::vector<int>& tris, const std::vector<char>& is_corner, PatchMap& out,
                      int face) {
  // Local mesh of the patch.
  std::map<int, int>& local = out.local;
  std::vector<int>& global = out.global;
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vh;
  for (int t : tris)
    for (int v : s.triangles[t])
      if (local.emplace(v, static_cast<int>(global.size())).second) {
        global.push_back(v);
        vh.push_back(mesh.add_vertex(P3(s.points[v][0], s.points[v][1], s.points[v][2])));
      }
  for (int t : tris)
    mesh.add_face(vh[local[s.triangles[t][0]]], vh[local[s.triangles[t][1]]], vh[local[s.triangles[t][2]]]);
  std::vector<P2>& uv = out.uv;
  uv.assign(global.size(), P2(0, 0));
  std::vector<Mesh::Halfedge_index> borders;
  CGAL::Polygon_mesh_processing::extract_boundary_cycles(mesh, std::back_inserter(borders));
  const long chi = static_cast<long>(mesh.number_of_vertices()) - static_cast<long>(mesh.number_of_edges()) +
                   static_cast<long>(mesh.number_of_faces());
  const bool disk = borders.size() == 1 && chi == 1;
  // A CAD face in its own (u, v), as the paper meshes it: the points are laid on the face and triangulated in its
  // parameter plane, then flipped to Delaunay on the surface (surface_delaunay.cpp), so that the plane's distortion
  // (a cone's angle scales with its radius) does not decide the triangles. A face's parameter domain holds its
  // holes, but a periodic one unwraps consistently only over a disk (the seams have cut its curved patches into
  // disks). The maps below where the face's parametrisation folds or is singular in the patch.
  if (face >= 1 && s.exact) {
    const std::array<double, 2> periods = s.exact->periods(face);
    auto face_uv = mesh.add_property_map<Mesh::Vertex_index, P2>("v:uv_face").first;
    if ((disk || (periods[0] == 0 && periods[1] == 0)) && face_map(s, mesh, global, face, face_uv, out.chart)) {
      for (std::size_t i = 0; i < global.size(); ++i) uv[i] = face_uv[vh[i]];
      return {};
    }
    out.chart = FaceChart{};
  }
  // Else its plane when flat, or the mean-value map of a disk onto a circle.
  const bool planar = patch_is_planar(s, tris);
  if (planar) {
    Vec3 mean{0, 0, 0};
    for (int t : tris) {
      const Triangle& x = s.triangles[t];
      mean = mean + area_normal(s, x);
    }
    const Vec3 nbar = unit(mean);
    const Vec3 e1 = unit(std::fabs(nbar[0]) < 0.9 ? cross(nbar, Vec3{1, 0, 0}) : cross(nbar, Vec3{0, 1, 0}));
    const Vec3 e2 = cross(nbar, e1);
    for (std::size_t i = 0; i < global.size(); ++i)
      uv[i] = P2(dot(s.points[global[i]], e1), dot(s.points[global[i]], e2));
  } else {
    if (!disk) return "is curved and not a disk (" + std::to_string(borders.size()) + " border loops)";
    namespace SMP = CGAL::Surface_mesh_parameterization;
    auto uvmap = mesh.add_property_map<Mesh::Vertex_index, P2>("v:uv").first;
    // The border on a square when it has four corners or more (its straight runs stay straight: on a circle, three
    // consecutive border points always make an ear, and two pieces sharing a seam would both take it), else on a
    // circle. Corners: the curve corners nearest to the quarters of the border's length.
    const std::vector<Mesh::Vertex_index> square = square_corners(mesh, borders[0], is_corner, global);
    // Both borders when there are four corners, the one whose map keeps the triangles' angles better wins: the
    // triangulation is Delaunay in the parameter plane, so angle distortion there is bad triangles on the surface.
    using Circle = SMP::Circular_border_arc_length_parameterizer_3<Mesh>;
    SMP::Mean_value_coordinates_parameterizer_3<Mesh, Circle> on_circle;
    SMP::Error_code status = SMP::parameterize(mesh, on_circle, borders[0], uvmap);
    if (square.size() == 4) {
      auto square_map = mesh.add_property_map<Mesh::Vertex_index, P2>("v:uv_square").first;
      using Square = SMP::Square_border_arc_length_parameterizer_3<Mesh>;
      SMP::Mean_value_coordinates_parameterizer_3<Mesh, Square> on_square(
          Square(square[0], square[1], square[2], square[3]));
      if (SMP::parameterize(mesh, on_square, borders[0], square_map) == SMP::OK &&
          (status != SMP::OK || angle_error(mesh, square_map) < angle_error(mesh, uvmap))) {
        for (auto vd : mesh.vertices()) uvmap[vd] = square_map[vd];
        status = SMP::OK;
      }
    }
    // The least-squares conformal map with a free border (Lévy et al.; CGAL's LSCM): a developable patch (a strip
    // of a cylinder or a cone, the pieces a seam cuts a hole's side into) unrolls with no distortion at all, where a
    // fixed circle or square squeezes a long strip into a fan of slivers. Taken when it keeps the angles clearly
    // better (half the error: where both are good, as on the half-sphere, 0.0177 rad per corner either way, the
    // fixed border stays) and folds no triangle (it is not guaranteed injective).
    {
      auto lscm_map = mesh.add_property_map<Mesh::Vertex_index, P2>("v:uv_lscm").first;
      SMP::LSCM_parameterizer_3<Mesh> lscm;
      if (SMP::parameterize(mesh, lscm, borders[0], lscm_map) == SMP::OK) {
        if (turns_one_way(mesh, lscm_map) &&
            (status != SMP::OK || angle_error(mesh, lscm_map) < 0.5 * angle_error(mesh, uvmap))) {
          for (auto vd : mesh.vertices()) uvmap[vd] = lscm_map[vd];
          status = SMP::OK;
        }
      }
    }
    if (status != SMP::OK) return "could not be parametrised";
    for (std::size_t i = 0; i < global.size(); ++i) uv[i] = uvmap[vh[i]];
  }
  return {};
}

CurveSegments curve_segments(const Surface& s, const std::vector<int>& chain, double length, double h) {
  const bool closed = chain.front() == chain.back();
  int n = std::max(closed ? 3 : 1, static_cast<int>(std::lround(length / h)));
  double turning = 0;
  for (std::size_t i = 1; i + 1 < chain.size() + (closed ? 1 : 0); ++i) {
    const std::size_t j = i + 1 < chain.size() ? i + 1 : 1;
    turning += std::acos(std::clamp(
        dot(unit(s.points[chain[i]] - s.points[chain[i - 1]]), unit(s.points[chain[j]] - s.points[chain[i]])), -1.0,
        1.0));
  }
  if (turning > 0 && length > 0) {
    const double step = std::max(0.5 * h, std::sqrt(1.2 * h * length / turning));
    if (step < length / n) return {std::max(n, static_cast<int>(std::ceil(length / step))), true};
  }
  return {n, false};
}

std::vector<double> patch_curvature(const Surface& s, const std::vector<int>& tris, const PatchMap& map) {
  const std::size_t n = map.global.size();
  std::vector<Vec3> normal(n, Vec3{0, 0, 0});
  for (int t : tris) {
    const Triangle& x = s.triangles[t];
    const Vec3 a = area_normal(s, x);  // twice the area
    for (int v : x) normal[map.local.at(v)] = normal[map.local.at(v)] + a;
  }
  for (Vec3& m : normal) m = unit(m);
  std::vector<double> kappa(n, 0.0);
  for (int t : tris)
    for (int k = 0; k < 3; ++k) {
      const int a = s.triangles[t][k], b = s.triangles[t][(k + 1) % 3];
      const int la = map.local.at(a), lb = map.local.at(b);
      const double length = norm(s.points[b] - s.points[a]);
      if (!(length > 0)) continue;
      const double angle = std::acos(std::clamp(dot(normal[la], normal[lb]), -1.0, 1.0));
      kappa[la] = std::max(kappa[la], angle / length);
      kappa[lb] = std::max(kappa[lb], angle / length);
    }
  return kappa;
}

}  // namespace hexdom::resampling
