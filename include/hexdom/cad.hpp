// CAD models in (STEP, IGES, BREP through OpenCASCADE): read, healed, checked to be solids, triangulated face by face
// into a Surface whose patches are the model's faces, with the model kept for exact projection.
#pragma once
#include <string>

#include "hexdom/defaults.hpp"
#include "hexdom/surface.hpp"

namespace hexdom {

struct CadOptions {
  // The triangulation's chord error as a fraction of the bounding-box diagonal, and its angle between neighbouring
  // normals (radians): the surface the stages work on; the boundary of the mesh is put back on the model itself.
  double deflection = defaults::cad_deflection;
  double angle = defaults::cad_angle;
};

enum class CadFormat { step, iges, brep };

// Reads a STEP, IGES or BREP file (read_surface does so for .step/.stp, .iges/.igs, .brep). Patch k of the surface is
// the model's face k (OpenCASCADE's face order, from 1), named from the STEP face when it has a name; `exact` holds the
// model and its CadInfo. Throws Error(unreadable_input) for a file OpenCASCADE cannot read or that holds no shape,
// Error(invalid_geometry) for a model that is not closed solids (free faces, open shells: with the count).
Surface read_cad(const std::string& path, CadFormat format, const CadOptions& options = {});

}  // namespace hexdom
