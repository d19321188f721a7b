// The model's faces triangulated by BRepMesh and joined into one Surface: the nodes of a shared edge are the edge's
// own (one set for all its faces), those of a CAD vertex the vertex's, so the surface is closed by construction and
// each face is a patch.
#include <BRepBndLib.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <Poly_PolygonOnTriangulation.hxx>
#include <Poly_Triangulation.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Vertex.hxx>
#include <cmath>
#include <map>

#include "cad/internal.hpp"
#include "core/topology.hpp"
#include "hexdom/error.hpp"

namespace hexdom::cad {

namespace {

class Joiner {
 public:
  Joiner(const Model& m, Surface& s, const std::string& path)
      : m_(m), s_(s), path_(path), vertex_(m.vertices.Extent() + 1, -1), edge_(m.edges.Extent() + 1) {}

  void add_face(int index) {
    const TopoDS_Face& face = TopoDS::Face(m_.faces(index));
    TopLoc_Location where;
    const Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(face, where);
    if (tri.IsNull() || tri->NbTriangles() == 0) fail("face " + std::to_string(index) + " could not be triangulated");
    const gp_Trsf move = where.Transformation();
    std::vector<int> global(static_cast<std::size_t>(tri->NbNodes()) + 1, -1);
    for (TopExp_Explorer e(face, TopAbs_EDGE); e.More(); e.Next())
      on_edge(TopoDS::Edge(e.Current()), tri, move, global);
    for (int i = 1; i <= tri->NbNodes(); ++i)
      if (global[i] < 0) global[i] = add_point(tri->Node(i).Transformed(move));
    const bool reversed = face.Orientation() == TopAbs_REVERSED;
    for (int t = 1; t <= tri->NbTriangles(); ++t) {
      int a = 0, b = 0, c = 0;
      tri->Triangle(t).Get(a, b, c);
      if (reversed) std::swap(b, c);
      const Triangle x{global[a], global[b], global[c]};
      if (x[0] == x[1] || x[1] == x[2] || x[0] == x[2]) continue;  // at a degenerate edge (a sphere's pole)
      s_.triangles.push_back(x);
      s_.patch.push_back(index);
    }
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(ExitCode::invalid_geometry, path_ + ": " + what);
  }
  // A point at the coordinates of one made before is that one: solids fused by OpenCASCADE may keep two vertices (and
  // edges) at one place, one for a face left as it was and one for the faces it split.
  int add_point(const gp_Pnt& p) {
    const Point q{p.X(), p.Y(), p.Z()};
    const auto [it, fresh] = at_.emplace(q, static_cast<int>(s_.points.size()));
    if (fresh) s_.points.push_back(q);
    return it->second;
  }
  int vertex(const TopoDS_Vertex& v) {
    int& g = vertex_[m_.vertices.FindIndex(v)];
    if (g < 0) g = add_point(BRep_Tool::Pnt(v));
    return g;
  }
  // The face's nodes along `edge` given the edge's points: its end vertices', and its inner nodes', the same for
  // every face that has the edge.
  void on_edge(const TopoDS_Edge& edge, const Handle(Poly_Triangulation) & tri, const gp_Trsf& move,
               std::vector<int>& global) {
    TopLoc_Location where;
    const Handle(Poly_PolygonOnTriangulation) polygon = BRep_Tool::PolygonOnTriangulation(edge, tri, where);
    if (polygon.IsNull()) return;
    const TColStd_Array1OfInteger& nodes = polygon->Nodes();
    const int n = nodes.Length();
    const int first = nodes.Lower();
    std::vector<int>& inner = edge_[m_.edges.FindIndex(edge)];
    const bool degenerate = BRep_Tool::Degenerated(edge);
    if (inner.empty()) {
      inner.push_back(vertex(TopExp::FirstVertex(edge)));
      for (int k = 1; k + 1 < n; ++k)
        inner.push_back(degenerate ? inner.front() : add_point(tri->Node(nodes(first + k)).Transformed(move)));
      inner.push_back(vertex(TopExp::LastVertex(edge)));
    } else if (static_cast<int>(inner.size()) != n) {
      fail("the triangulations of the faces at edge " + std::to_string(m_.edges.FindIndex(edge)) + " do not match");
    }
    for (int k = 0; k < n; ++k) {
      int& g = global[nodes(first + k)];
      if (g >= 0 && g != inner[k] && !degenerate)
        fail("the triangulation of a face meets edge " + std::to_string(m_.edges.FindIndex(edge)) + " twice");
      g = inner[k];
    }
  }

  const Model& m_;
  Surface& s_;
  const std::string& path_;
  std::map<Point, int> at_;             // every point by its coordinates
  std::vector<int> vertex_;             // per CAD vertex, its point
  std::vector<std::vector<int>> edge_;  // per CAD edge, its points from its first vertex to its last
};

// The cosine of the largest corner above which a triangle is a cap: BRepMesh joins three nodes of one straight edge
// into a flat triangle (frame.step: 2269 triangles under 1 degree, areas of 1e-16), on which TetGen makes flat tets.
constexpr double cap_cos = -0.985;  // 170 degrees

// Each cap's longest edge flipped, within its face, when that makes two triangles better than it (repeated while
// caps are left and flips are made; each flip removes a cap and makes none as flat).
void flip_caps(Surface& s) {
  for (int pass = 0; pass < 8; ++pass) {
    const std::map<Edge, std::vector<int>> at = triangles_at_edges(s.triangles);
    std::vector<char> touched(s.triangles.size(), 0);
    std::size_t flips = 0;
    for (std::size_t t = 0; t < s.triangles.size(); ++t) {
      if (touched[t]) continue;
      const Triangle x = s.triangles[t];
      int k = -1;  // the corner of the largest angle, opposite the longest edge
      for (int j = 0; j < 3; ++j) {
        const Vec3 u = s.points[x[(j + 1) % 3]] - s.points[x[j]], w = s.points[x[(j + 2) % 3]] - s.points[x[j]];
        if (norm(u) > 0 && norm(w) > 0 && dot(u, w) < cap_cos * norm(u) * norm(w)) k = j;
      }
      if (k < 0) continue;
      const int c = x[k], a = x[(k + 1) % 3], b = x[(k + 2) % 3];
      const auto it = at.find(edge_of(a, b));
      if (it == at.end() || it->second.size() != 2) continue;
      const int u = it->second[0] == static_cast<int>(t) ? it->second[1] : it->second[0];
      if (touched[u] || s.patch[u] != s.patch[t]) continue;
      int d = -1;
      for (int v : s.triangles[u])
        if (v != a && v != b) d = v;
      // t = (c, a, b) runs a -> b; its neighbour runs b -> a: (b, a, d) up to rotation. The flip: (c, a, d), (c, d, b).
      const Triangle t1{c, a, d}, t2{c, d, b};
      // Judged against the neighbour's normal: a cap's own is noise.
      const Vec3 n = area_normal(s, s.triangles[u]), n1 = area_normal(s, t1), n2 = area_normal(s, t2);
      const double l1 = norm(n1), l2 = norm(n2), l = norm(n);
      if (dot(n1, n) < 0.5 * l1 * l || dot(n2, n) < 0.5 * l2 * l) continue;
      if (std::min(l1, l2) <= norm(area_normal(s, x))) continue;
      s.triangles[t] = t1, s.triangles[u] = t2;
      touched[t] = touched[u] = 1, ++flips;
    }
    if (flips == 0) return;
  }
}

// Per face, the solids on either side of its triangles (Surface::patch_solids), when some solids share faces: a
// face's triangles are oriented as its first occurrence (the one the map holds), outward from that solid; a solid
// that has the face the other way round is in front of them.
void sides_of_faces(const Model& m, Surface& s) {
  if (m.solids.Extent() < 2) return;
  std::vector<std::array<int, 2>> sides(static_cast<std::size_t>(m.faces.Extent()) + 1, {-1, -1});
  bool shared = false;
  for (int solid = 1; solid <= m.solids.Extent(); ++solid)
    for (TopExp_Explorer e(m.solids(solid), TopAbs_FACE); e.More(); e.Next()) {
      const int f = m.faces.FindIndex(e.Current());
      if (f <= 0) continue;
      const bool out_of = e.Current().Orientation() == m.faces(f).Orientation();
      int& side = sides[static_cast<std::size_t>(f)][out_of ? 0 : 1];
      if (side >= 0 && side != solid - 1) continue;  // a face a solid has twice (inside it): left as it is
      side = solid - 1;
      shared = shared || (sides[f][0] >= 0 && sides[f][1] >= 0);
    }
  if (!shared) return;  // solids apart: one region
  s.patch_solids = std::move(sides);
  for (const auto& [region, name] : m.solid_names) s.region_names[region] = name;
}

}  // namespace

Surface triangulate_model(const Model& m, const CadOptions& o, const std::string& path) {
  Bnd_Box box;
  BRepBndLib::Add(m.shape, box);
  const double diagonal = std::sqrt(box.SquareExtent());
  Surface s;
  try {
    BRepMesh_IncrementalMesh mesher(m.shape, o.deflection * diagonal, false, o.angle, false);
    if (!mesher.IsDone()) throw Error(ExitCode::invalid_geometry, path + ": the model could not be triangulated");
    Joiner join(m, s, path);
    for (int f = 1; f <= m.faces.Extent(); ++f) join.add_face(f);
  } catch (const Standard_Failure& e) {
    throw Error(ExitCode::invalid_geometry,
                path + ": OpenCASCADE could not triangulate the model (" + e.GetMessageString() + ")");
  }
  flip_caps(s);
  sides_of_faces(m, s);
  for (int f = 1; f <= m.faces.Extent(); ++f) {
    const auto it = m.face_names.find(f);
    s.patch_names[f] = it != m.face_names.end() ? it->second : "face_" + std::to_string(f);
  }
  return s;
}

}  // namespace hexdom::cad
