// read_cad: the steps of src/cad/internal.hpp in order.
#include "cad/internal.hpp"

namespace hexdom {

Surface read_cad(const std::string& path, CadFormat format, const CadOptions& options) {
  cad::Model model = cad::read_model(path, format);
  cad::heal_model(model, path);
  Surface s = cad::triangulate_model(model, options, path);
  s.exact = cad::exact_geometry(std::move(model));
  return s;
}

}  // namespace hexdom
