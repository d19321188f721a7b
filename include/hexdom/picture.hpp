// Cut views of a mesh as PNG, rendered with VTK: the paper's Figs. 6, 8, 9 (cells coloured by type), Fig. 7
// (smoothness) and Fig. 5(d) (insertion order). Whole cells on one side of a plane are kept, so the cut is jagged
// as in the paper. Rendering needs an X display: when there is none, an Xvfb virtual framebuffer is started for the
// time of the rendering and stopped after.
#pragma once
#include <string>
#include <vector>

#include "hexdom/geometry.hpp"
#include "hexdom/mixed_mesh.hpp"
#include "hexdom/stats.hpp"

namespace hexdom {

// The plane of the cut: through the mesh's bounding-box centre, normal `normal`; the cells on its negative side
// (and the cells it crosses) are drawn, seen from the positive side.
struct CutPlane {
  Vec3 normal{1, 0, 0};
};
// "x", "y", "z" or "nx,ny,nz"; throws Error(usage) on anything else.
CutPlane parse_cut(const std::string& text);

struct PicturePanel {
  const MixedMesh* mesh = nullptr;
  std::string title;    // drawn at the top (e.g. "smooth insertion")
  std::string caption;  // drawn at the bottom (e.g. cut_caption(stats))
  // Empty: cells coloured by type as in the paper (hexahedra grey, tetrahedra yellow, prisms red, pyramids green)
  // with a legend. Else a scalar per point (or per cell, `per_cell`) in a perceptually uniform colour map (viridis:
  // dark blue low, yellow high) with a colour bar, NaN drawn grey.
  std::string scalar_name;
  std::vector<double> scalar;
  bool per_cell = false;
};

struct PictureOptions {
  int width = 1200, height = 900;  // of the whole image; several panels share it side by side
  CutPlane cut;
};

// The cells' scaled Jacobians: a picture coloured by quality (--picture-color quality).
std::vector<double> cell_qualities(const MixedMesh& mesh);

// The paper's caption (its Fig. 6): "N = <number of cells>   H# = <hex ratio by number>   Hvol = <by volume>".
std::string cut_caption(const MeshStats& stats);

// The paper's colours (RGB in [0, 1]), indexed by CellType; the tests look for them in the picture.
const std::array<std::array<double, 3>, cell_type_count>& cell_type_colours();

// Renders the panels side by side, each with its title above and its caption below the view of the mesh (never over
// it), and writes the PNG atomically. Throws Error(write_failed) with the reason when
// no way to render exists (no display and no Xvfb) or the file cannot be written.
void write_picture(const std::vector<PicturePanel>& panels, const PictureOptions& options, const std::string& png);

}  // namespace hexdom
