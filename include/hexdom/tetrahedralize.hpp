// TetGen on a closed surface: the background mesh of the frame field and the final tet mesh of the pipeline.
#pragma once
#include <cstddef>
#include <vector>

#include "hexdom/progress.hpp"
#include "hexdom/surface.hpp"
#include "hexdom/tet_mesh.hpp"

namespace hexdom {

struct TetgenOptions {
  bool keep_boundary = true;  // TetGen's Y: no Steiner point on the surface, its triangles are the mesh's faces
  bool refine = true;         // TetGen's q: add interior points until radius-edge ratio <= radius_edge
  double radius_edge = 1.414;
  double max_volume = 0.0;  // TetGen's a: upper bound on tet volume (0: none)
  // TetGen's own tetrahedralize() instead of hexdom's driver of its steps (src/tetgen_run.cpp: the same steps, with
  // the Delaunay recovery after -Y in slices, a third of the memory); for benchmarks that time "TetGen alone".
  bool stock_tetgen = false;
  std::vector<Point>
      interior_points;  // inserted as they are (isolated vertices of the PLC), e.g. the point insertion's output
  // TetGen's m: the target edge length at each surface point, which its refinement interpolates inside (empty:
  // none; then only max_volume and radius_edge bound the tets).
  std::vector<double> point_sizes;
  StageProgress progress;  // the share of TetGen's steps done, after each (not with stock_tetgen)
  // Per patch of the surface: its triangles stay the mesh's boundary faces as they are, no flat tet peeled off them
  // (a face another solid shares); empty: none.
  std::vector<char> kept_patches;
};

struct TetgenResult {
  TetMesh mesh;
  std::size_t steiner_points = 0;  // points TetGen added beyond the input and interior points
  std::size_t dropped_points = 0;  // interior points TetGen did not use (outside, or duplicates)
  std::size_t peeled_tets = 0;     // flat tets on the boundary removed (peel_flat_boundary_tets)
};

// Runs TetGen in a worker process (forked once, reused): TetGen 1.5 frees memory twice on its error paths, which
// would otherwise take the whole program down. Any failure becomes Error(meshing_failed), and the next call starts a
// new worker. Tets in cavities (regions the surface encloses
// from outside) are removed, so nested shells are holes.
TetgenResult tetrahedralize(const Surface& surface, const TetgenOptions& options);

// tetrahedralize() with the interior points; when TetGen fails on them (it aborts on some point nearly on a needle
// of a kept input's facets), again without those nearer the surface than a tenth of h, then a quarter, then half.
// `dropped`: how many were left out (0 when the first run did). The error of the last run when all fail.
TetgenResult tetrahedralize_near_boundary_dropped(const Surface& surface, const TetgenOptions& options, double h,
                                                  std::size_t* dropped);

// Forks TetGen's worker now, while the program is small: the worker's resident size counts the parent's pages it
// was forked with (tens of MB once the input is read and resampled). The first tetrahedralize() does it otherwise.
void start_tetgen_worker();

}  // namespace hexdom
