// What `hexdom stats` reports of any mixed mesh (ours or Gmsh's): counts, hex ratios, quality, conformity.
#pragma once
#include <array>
#include <cstddef>
#include <string>

#include "hexdom/mixed_mesh.hpp"

namespace hexdom {

struct CellTypeStats {
  std::size_t count = 0;
  double volume = 0.0;
  double min_quality = 0.0;  // minimum scaled Jacobian (0 when count == 0)
  double mean_quality = 0.0;
  std::size_t inverted = 0;  // scaled Jacobian <= 0 at some corner
  // Ten bins of the scaled Jacobian over [0, 1] (inverted cells in the first): bin 0 holds the cells below 0.1, the
  // ones a solver's quality check flags.
  std::array<std::size_t, 10> quality_bins{};
};

struct MeshStats {
  std::size_t vertices = 0;
  std::size_t cells = 0;
  std::array<CellTypeStats, cell_type_count> by_type{};
  double volume = 0.0;            // sum of the cells' volumes
  double hex_ratio_number = 0.0;  // hexahedra / all 3D cells
  double hex_ratio_volume = 0.0;  // hexahedra volume / total volume
  std::size_t boundary_triangles = 0;
  std::size_t boundary_quads = 0;
  double boundary_volume = 0.0;  // volume enclosed by the boundary faces (divergence theorem)
  std::size_t interior_faces = 0;
  std::size_t non_manifold_faces = 0;  // faces shared by more than two cells
  std::size_t hanging_quads = 0;       // quad faces against two triangles
  std::size_t zero_volume_cells = 0;   // |volume| below 1e-12 of the cube of the cell's own bounding-box diagonal
  std::size_t inverted_cells = 0;

  bool conforming() const { return non_manifold_faces == 0 && hanging_quads == 0; }
  std::size_t cells_below_0_1() const {
    std::size_t n = 0;
    for (const CellTypeStats& t : by_type) n += t.quality_bins[0];
    return n;
  }
  // The smallest scaled Jacobian over the cells (1 with none: no cell scores above it).
  double worst_quality() const {
    double q = 1.0;
    for (const CellTypeStats& t : by_type)
      if (t.count > 0 && t.min_quality < q) q = t.min_quality;
    return q;
  }
  bool valid() const { return inverted_cells == 0 && zero_volume_cells == 0; }
};

MeshStats compute_stats(const MixedMesh& mesh);

// Why a mesh with these figures is not one a solver takes, "" when it is: inverted or zero-volume cells; and, when
// `conforming` is asked, faces shared by more than two cells, hanging quads, or cells whose volumes do not add up to
// the volume their boundary encloses (overlapping cells, or a hole) to `volume_tolerance` of it.
std::string mesh_defects(const MeshStats& s, bool conforming = true, double volume_tolerance = 1e-6);

}  // namespace hexdom
