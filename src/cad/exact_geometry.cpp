// The model as the pipeline's ExactGeometry: points put on a face (ShapeAnalysis_Surface's nearest (u, v)), on an
// edge the faces share (two, or more where solids meet), or on a vertex several faces share.
#include <BRepBndLib.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GeomLProp_SLProps.hxx>
#include <Geom_Curve.hxx>
#include <Geom_Surface.hxx>
#include <ShapeAnalysis_Curve.hxx>
#include <ShapeAnalysis_Surface.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Vertex.hxx>
#include <algorithm>
#include <cmath>
#include <mutex>

#include "cad/internal.hpp"

namespace hexdom::cad {

namespace {

gp_Pnt to_occ(const Point& p) { return gp_Pnt(p[0], p[1], p[2]); }
Point from_occ(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }

// The indices, in `map`, of the sub-shapes of `kind` in `shape`, sorted.
std::vector<int> indices_in(const TopoDS_Shape& shape, TopAbs_ShapeEnum kind, const TopTools_IndexedMapOfShape& map) {
  std::vector<int> ids;
  for (TopExp_Explorer e(shape, kind); e.More(); e.Next()) ids.push_back(map.FindIndex(e.Current()));
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

std::vector<int> common(const std::vector<int>& a, const std::vector<int>& b) {
  std::vector<int> c;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(c));
  return c;
}

class CadGeometry final : public ExactGeometry {
 public:
  explicit CadGeometry(Model m) : m_(std::move(m)) {
    Bnd_Box box;
    BRepBndLib::Add(m_.shape, box);
    precision_ = 1e-9 * std::sqrt(box.SquareExtent());
    const int nf = m_.faces.Extent(), ne = m_.edges.Extent();
    surface_.resize(nf + 1), face_edges_.resize(nf + 1), face_vertices_.resize(nf + 1);
    last_uv_.resize(nf + 1), known_uv_.assign(nf + 1, 0);
    for (int f = 1; f <= nf; ++f) {
      const TopoDS_Face& face = TopoDS::Face(m_.faces(f));
      surface_[f] = new ShapeAnalysis_Surface(BRep_Tool::Surface(face));
      face_vertices_[f] = indices_in(face, TopAbs_VERTEX, m_.vertices);
      for (int e : indices_in(face, TopAbs_EDGE, m_.edges))
        if (!BRep_Tool::Degenerated(TopoDS::Edge(m_.edges(e)))) face_edges_[f].push_back(e);
    }
    curve_.resize(ne + 1), range_.resize(ne + 1);
    for (int e = 1; e <= ne; ++e) {
      const TopoDS_Edge& edge = TopoDS::Edge(m_.edges(e));
      if (!BRep_Tool::Degenerated(edge)) curve_[e] = BRep_Tool::Curve(edge, range_[e][0], range_[e][1]);
    }
  }

  Point project(const Point& p, const std::vector<int>& patches) const override {
    std::vector<int> faces;
    for (int f : patches)
      if (f >= 1 && f < static_cast<int>(surface_.size())) faces.push_back(f);
    std::sort(faces.begin(), faces.end());
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
    if (faces.empty()) return p;
    // ShapeAnalysis_Surface caches what it has computed: one caller at a time.
    const std::lock_guard<std::mutex> lock(mutex_);
    try {
      if (faces.size() == 1) {
        const gp_Pnt2d uv = surface_[faces[0]]->ValueOfUV(to_occ(p), precision_);
        return from_occ(surface_[faces[0]]->Value(uv));
      }
      // An edge every face has (two faces, or more where solids meet along it), else a vertex they all have.
      std::vector<int> vertices = face_vertices_[faces[0]], edges = face_edges_[faces[0]];
      for (std::size_t k = 1; k < faces.size(); ++k)
        vertices = common(vertices, face_vertices_[faces[k]]), edges = common(edges, face_edges_[faces[k]]);
      if (!edges.empty()) return nearest_on_edges(p, edges);
      return vertices.empty() ? p : nearest_vertex(p, vertices);
    } catch (const Standard_Failure&) {
      return p;
    }
  }

  double curvature(const Point& p, int patch) const override {
    if (patch < 1 || patch >= static_cast<int>(surface_.size())) return -1;
    const std::lock_guard<std::mutex> lock(mutex_);
    try {
      // The points come face by face, each near the last: Newton from the last one's (u, v), the full search
      // (a grid over the face, most of the time on a B-spline) only where that lands further than 1e-6 of the part.
      const gp_Pnt at = to_occ(p);
      gp_Pnt2d& uv = last_uv_[patch];
      uv = known_uv_[patch] ? surface_[patch]->NextValueOfUV(uv, at, precision_, 1e3 * precision_)
                            : surface_[patch]->ValueOfUV(at, precision_);
      known_uv_[patch] = 1;
      GeomLProp_SLProps props(surface_[patch]->Surface(), uv.X(), uv.Y(), 2, precision_);
      if (!props.IsCurvatureDefined()) return -1;
      return std::max(std::fabs(props.MaxCurvature()), std::fabs(props.MinCurvature()));
    } catch (const Standard_Failure&) {
      return -1;
    }
  }

  const CadInfo& info() const override { return m_.info; }

  bool parameters(const Point& p, int face, std::array<double, 2>& uv, bool from_uv) const override {
    if (face < 1 || face >= static_cast<int>(surface_.size())) return false;
    const std::lock_guard<std::mutex> lock(mutex_);
    try {
      // Newton from the given (u, v); the full search (ValueOfUV) where that lands further than 1e-6 of the part.
      const gp_Pnt2d at =
          from_uv ? surface_[face]->NextValueOfUV(gp_Pnt2d(uv[0], uv[1]), to_occ(p), precision_, 1e3 * precision_)
                  : surface_[face]->ValueOfUV(to_occ(p), precision_);
      uv = {at.X(), at.Y()};
      return true;
    } catch (const Standard_Failure&) {
      return false;
    }
  }

  Point point_at(int face, const std::array<double, 2>& uv) const override {
    if (face < 1 || face >= static_cast<int>(surface_.size())) return {0, 0, 0};
    return from_occ(surface_[face]->Surface()->Value(uv[0], uv[1]));
  }

  bool tangents(int face, const std::array<double, 2>& uv, Vec3& along_u, Vec3& along_v) const override {
    if (face < 1 || face >= static_cast<int>(surface_.size())) return false;
    try {
      gp_Pnt at;
      gp_Vec du, dv;
      surface_[face]->Surface()->D1(uv[0], uv[1], at, du, dv);
      along_u = {du.X(), du.Y(), du.Z()}, along_v = {dv.X(), dv.Y(), dv.Z()};
      return norm(cross(along_u, along_v)) > 0;
    } catch (const Standard_Failure&) {
      return false;
    }
  }

  std::array<double, 2> periods(int face) const override {
    if (face < 1 || face >= static_cast<int>(surface_.size())) return {0, 0};
    const Handle(Geom_Surface)& g = surface_[face]->Surface();
    return {g->IsUPeriodic() ? g->UPeriod() : 0.0, g->IsVPeriodic() ? g->VPeriod() : 0.0};
  }

 private:
  Point nearest_vertex(const Point& p, const std::vector<int>& vertices) const {
    Point best = p;
    double d = HUGE_VAL;
    for (int v : vertices) {
      const Point q = from_occ(BRep_Tool::Pnt(TopoDS::Vertex(m_.vertices(v))));
      if (norm(q - p) < d) d = norm(q - p), best = q;
    }
    return best;
  }
  Point nearest_on_edges(const Point& p, const std::vector<int>& edges) const {
    Point best = p;
    double d = HUGE_VAL;
    ShapeAnalysis_Curve project;
    for (int e : edges) {
      if (curve_[e].IsNull()) continue;
      gp_Pnt on;
      double t = 0;
      const double here =
          project.Project(curve_[e], to_occ(p), precision_, on, t, range_[e][0], range_[e][1], Standard_False);
      if (here < d) d = here, best = from_occ(on);
    }
    return best;
  }

  Model m_;
  double precision_ = 0;
  std::vector<Handle(ShapeAnalysis_Surface)> surface_;  // per face, from 1
  std::vector<std::vector<int>> face_edges_, face_vertices_;
  std::vector<Handle(Geom_Curve)> curve_;  // per edge, from 1 (none for a degenerate edge)
  std::vector<std::array<double, 2>> range_;
  mutable std::vector<gp_Pnt2d> last_uv_;  // per face, the last point's (u, v) a curvature was asked at
  mutable std::vector<char> known_uv_;
  mutable std::mutex mutex_;
};

}  // namespace

std::shared_ptr<const ExactGeometry> exact_geometry(Model model) {
  return std::make_shared<CadGeometry>(std::move(model));
}

}  // namespace hexdom::cad
