// Internal to src/cad: the model as read and healed, and the steps read_cad goes through (in this order):
//   read_model         (read_model.cpp)   the file through OpenCASCADE's reader for its format, its length unit and
//                                         its face and solid names;
//   heal_model         (heal_model.cpp)   ShapeFix, sewing when faces are left free, shells closed into solids, the
//                                         counts and the volume; a model that is not closed solids refused;
//   triangulate_model  (triangulate.cpp)  BRepMesh, one triangulation per face joined along the shared edges;
//   exact_geometry     (exact_geometry.cpp) the model as the ExactGeometry the pipeline projects on.
#pragma once
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Shape.hxx>
#include <memory>
#include <string>

#include "hexdom/cad.hpp"

namespace hexdom::cad {

struct Model {
  TopoDS_Shape shape;
  TopTools_IndexedMapOfShape faces, edges, vertices, solids;  // numbered from 1 once healed
  // Names given in the file: by the face or solid they were read on (faces may be replaced by healing; see
  // heal_model), then by index.
  std::vector<std::pair<TopoDS_Shape, std::string>> named;
  GroupNames face_names, solid_names;
  CadInfo info;
};

// Error(unreadable_input) "path: ..." for a file that cannot be read or that holds no shape.
Model read_model(const std::string& path, CadFormat format);
// Error(invalid_geometry) for free faces, open shells, solids sharing faces.
void heal_model(Model& model, const std::string& path);
Surface triangulate_model(const Model& model, const CadOptions& options, const std::string& path);
std::shared_ptr<const ExactGeometry> exact_geometry(Model model);

}  // namespace hexdom::cad
