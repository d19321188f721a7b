// Healing a CAD model into closed solids: ShapeFix, sewing when faces are left free, closed shells made solids; the
// counts, the names carried onto the healed faces, the volume. A model that is still not closed solids is refused.
#include <BRepAlgoAPI_BuilderAlgo.hxx>
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepGProp.hxx>
#include <BRepLib.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <ShapeBuild_ReShape.hxx>
#include <ShapeFix_Shape.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Vertex.hxx>
#include <cmath>

#include "cad/internal.hpp"
#include "hexdom/error.hpp"

namespace hexdom::cad {

namespace {

std::string plural(std::size_t n, const std::string& what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

// Edges that bound one face only (a seam, which bounds its face twice, and a degenerate edge are not free).
std::size_t free_edges(const TopoDS_Shape& shape) {
  TopTools_IndexedDataMapOfShapeListOfShape faces_of;
  TopExp::MapShapesAndUniqueAncestors(shape, TopAbs_EDGE, TopAbs_FACE, faces_of);
  std::size_t n = 0;
  for (int i = 1; i <= faces_of.Extent(); ++i) {
    const TopoDS_Edge& e = TopoDS::Edge(faces_of.FindKey(i));
    const TopTools_ListOfShape& faces = faces_of(i);
    if (BRep_Tool::Degenerated(e)) continue;
    if (faces.Extent() == 1 && BRep_Tool::IsClosed(e, TopoDS::Face(faces.First()))) continue;
    n += faces.Extent() < 2;
  }
  return n;
}

// Faces of one solid that another solid has too.
std::size_t shared_faces(const TopoDS_Shape& shape) {
  TopTools_IndexedDataMapOfShapeListOfShape solids_of;
  TopExp::MapShapesAndUniqueAncestors(shape, TopAbs_FACE, TopAbs_SOLID, solids_of);
  std::size_t n = 0;
  for (int i = 1; i <= solids_of.Extent(); ++i) n += solids_of(i).Extent() > 1;
  return n;
}

double diagonal(const TopoDS_Shape& shape) {
  Bnd_Box box;
  BRepBndLib::Add(shape, box);
  return box.IsVoid() ? 0.0 : std::sqrt(box.SquareExtent());
}

// Closed shells outside any solid made solids, oriented outward.
TopoDS_Shape solids_of_shells(const TopoDS_Shape& shape) {
  TopTools_IndexedMapOfShape shells;
  TopExp::MapShapes(shape, TopAbs_SHELL, shells);
  BRep_Builder builder;
  TopoDS_Compound all;
  builder.MakeCompound(all);
  for (int i = 1; i <= shells.Extent(); ++i) {
    BRepBuilderAPI_MakeSolid make(TopoDS::Shell(shells(i)));
    if (!make.IsDone()) continue;
    TopoDS_Solid solid = make.Solid();
    BRepLib::OrientClosedSolid(solid);
    builder.Add(all, solid);
  }
  return all;
}

}  // namespace

void heal_model(Model& m, const std::string& path) {
  const auto refuse = [&](const std::string& why) { throw Error(ExitCode::invalid_geometry, path + ": " + why); };
  TopTools_IndexedMapOfShape faces_read;
  TopExp::MapShapes(m.shape, TopAbs_FACE, faces_read);
  if (faces_read.IsEmpty()) refuse("the model has no faces");
  try {
    ShapeFix_Shape fix(m.shape);
    fix.Perform();
    const TopoDS_Shape fixed = fix.Shape();
    for (auto& [shape, name] : m.named) shape = fix.Context()->Apply(shape);
    m.shape = fixed;
    std::size_t open = free_edges(m.shape);
    if (open > 0) {
      // Sewn at a tolerance from the model: its size, and the tolerances its own edges were written with.
      const double tolerance = std::max(1e-6 * diagonal(m.shape), BRep_Tool::MaxTolerance(m.shape, TopAbs_EDGE));
      BRepBuilderAPI_Sewing sewing(tolerance);
      sewing.Add(m.shape);
      sewing.Perform();
      for (auto& [shape, name] : m.named)
        if (sewing.IsModified(shape)) shape = sewing.Modified(shape);
      m.shape = sewing.SewedShape();
      const std::size_t left = free_edges(m.shape);
      char text[200];
      std::snprintf(text, sizeof text, "sewed the faces at tolerance %.3g: %zu free edges -> %zu", tolerance, open,
                    left);
      m.info.healing.push_back(text);
      open = left;
    }
    if (open > 0) refuse("not closed: " + plural(open, "free edge") + " after sewing (an open shell or free faces)");
    TopExp::MapShapes(m.shape, TopAbs_SOLID, m.solids);
    if (m.solids.IsEmpty()) {
      m.shape = solids_of_shells(m.shape);
      TopExp::MapShapes(m.shape, TopAbs_SOLID, m.solids);
      if (m.solids.IsEmpty()) refuse("the model has no solid and no closed shell");
      m.info.healing.push_back("made " + plural(static_cast<std::size_t>(m.solids.Extent()), "solid") +
                               " of closed shells");
    }
    // Solids written each with its own copy of the faces they share meet there only once they are fused.
    if (m.solids.Extent() > 1) {
      BRepAlgoAPI_BuilderAlgo fuse;
      TopTools_ListOfShape solids;
      for (int i = 1; i <= m.solids.Extent(); ++i) solids.Append(m.solids(i));
      fuse.SetArguments(solids);
      fuse.Build();
      if (fuse.IsDone()) m.shape = fuse.Shape();
      m.solids.Clear();
      TopExp::MapShapes(m.shape, TopAbs_SOLID, m.solids);
    }
    if (const std::size_t shared = shared_faces(m.shape); shared > 0)
      m.info.healing.push_back(plural(static_cast<std::size_t>(m.solids.Extent()), "solid") + " sharing " +
                               plural(shared, "face") + ": one mesh, a region each, conforming across them");
    GProp_GProps props;
    BRepGProp::VolumeProperties(m.shape, props);
    m.info.volume = props.Mass();
  } catch (const Standard_Failure& e) {
    refuse(std::string("OpenCASCADE could not heal the model (") + e.GetMessageString() + ")");
  }
  if (!(m.info.volume > 0)) refuse("the solids enclose no volume");
  TopExp::MapShapes(m.shape, TopAbs_FACE, m.faces);
  TopExp::MapShapes(m.shape, TopAbs_EDGE, m.edges);
  TopExp::MapShapes(m.shape, TopAbs_VERTEX, m.vertices);
  TopTools_IndexedMapOfShape shells;
  TopExp::MapShapes(m.shape, TopAbs_SHELL, shells);
  m.info.solids = static_cast<std::size_t>(m.solids.Extent());
  m.info.shells = static_cast<std::size_t>(shells.Extent());
  m.info.faces = static_cast<std::size_t>(m.faces.Extent());
  m.info.edges = static_cast<std::size_t>(m.edges.Extent());
  m.info.vertices = static_cast<std::size_t>(m.vertices.Extent());
  if (m.faces.Extent() != faces_read.Extent())
    m.info.healing.push_back("faces " + std::to_string(faces_read.Extent()) + " -> " +
                             std::to_string(m.faces.Extent()));
  for (const auto& [shape, name] : m.named) {
    if (shape.ShapeType() == TopAbs_FACE && m.faces.Contains(shape)) m.face_names[m.faces.FindIndex(shape)] = name;
    if (shape.ShapeType() == TopAbs_SOLID && m.solids.Contains(shape))
      m.solid_names[m.solids.FindIndex(shape) - 1] = name;
  }
}

}  // namespace hexdom::cad
