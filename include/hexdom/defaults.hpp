// Every default of the pipeline, defined once: the option structs initialise from these, and the command line's
// help and the docs quote them. Why each value was chosen is in docs/algorithms.md.
#pragma once

namespace hexdom::defaults {

// Size: the target edge length h is the bounding-box diagonal divided by this when no size is given.
inline constexpr double size_divisor = 25.0;
// The most cells a global size may ask for (estimated as the part's volume / h^3, a hexahedron's count); a smaller
// size is refused before any work unless --max-cells raises this.
inline constexpr double max_cells = 2e7;
// The estimate before a run (estimate_mesh): cells per cube of side h in the volume and per input triangle (a kept
// boundary brings its triangles' cells), the peak memory as a base (more for OpenCASCADE) plus bytes per cell; fits
// over the real parts at their default sizes, rounded up (docs/benchmarks.md, "Estimates").
inline constexpr double estimate_cells_per_cube = 2.0;
inline constexpr double estimate_cells_per_triangle = 1.0;
inline constexpr double estimate_base_bytes = 80e6;
inline constexpr double estimate_cad_bytes = 40e6;
inline constexpr double estimate_bytes_per_cell = 5e3;

// Size field: neighbouring sizes differ by at most (gradation - 1) times their distance. Curvature: h <= R * angle
// (degrees) on curved regions; thickness: h <= t / cells_across, one cell across a wall thinner than h by default
// (no sliver spanning it; docs/algorithms.md section 3 says why not more). 0 switches a source off. Neither automatic
// source goes below finest_fraction of the global size (the curvature of a noisy scan is noise at its triangles'
// scale).
inline constexpr double gradation = 1.3;
inline constexpr double curvature_angle = 0.0;
inline constexpr double cells_across = 1.0;
inline constexpr double finest_fraction = 0.05;
// `--size-from-boundary on` (the default): a boundary remeshed whole at a finer size than h (its resampling at h moved
// the volume past the tolerance, or crossed itself) sets the part's size when the part at that size is estimated to
// hold at most this many cubes (volume / h^3): the volume's points at h against a boundary at h/4 or h/8 make a layer
// of tetrahedra as deep as a thin part (docs/algorithms.md, section 3).
inline constexpr bool size_from_boundary = true;
inline constexpr double size_from_boundary_max_cubes = 2e5;
// With no size given: a part holding fewer cubes of h than this (volume / h^3) and not meshed at its boundary's size
// is meshed at the size that makes this many too, and that mesh kept unless poorer than at h. A few hundred cubes
// are mostly the layer under the boundary, where hexahedra do not fit (pinion: 39.4 % of the volume in hexahedra at
// h, 66.0 % at this floor; docs/algorithms.md, section 3).
inline constexpr double min_cubes = 2000;

// CAD input: the model triangulated (BRepMesh) at this chord error, a fraction of the bounding-box diagonal, and
// this angle between neighbouring normals (radians); then remeshed isotropically at this share of h before the
// boundary is resampled.
inline constexpr double cad_deflection = 5e-4;
inline constexpr double cad_angle = 0.25;
inline constexpr double cad_remesh_share = 0.5;

// Features: an edge is sharp when its two normals differ by more than this (degrees); a feature curve turning by
// more than `corner_angle` at a vertex makes a corner there.
inline constexpr double feature_angle = 35.0;
inline constexpr double corner_angle = 45.0;

// Point insertion: kept points at least exclusion * h apart (L-infinity in the point's frame). Gmsh's values for
// the smoothness-ordered queue and the frontal one; the boundary's 2D insertion uses its own.
inline constexpr double exclusion_smooth = 0.61;
inline constexpr double exclusion_frontal = 0.70;
inline constexpr double surface_exclusion = 0.7;

// Frame field: the paper's 20 smoothing sweeps at most.
inline constexpr int smooth_iterations = 20;

// Recombination: the smallest scaled Jacobian of a candidate cell, the largest fold of its quad faces (degrees), the
// swap passes after the greedy selection, the iterated search's rounds per hex candidate, and the quality the cells
// closing a quad face must reach unless the tets they replace were worse.
inline constexpr double min_quality = 0.3;
inline constexpr double max_warp_degrees = 45.0;
inline constexpr int local_search_passes = 1;
inline constexpr int iterated_search_rounds = 4;
// Selections again with the hexahedra the conformity gave back left out (their quads could not be closed): one more
// keeps more hexahedra on every real part and fewer poor cells on the paper's case, for 1.4-1.8 times the
// recombination's time; a second adds a few hexes more (docs/benchmarks.md, "A selection without the hexes given
// back").
inline constexpr int reselections = 1;
inline constexpr double closing_quality = 0.1;

// Optimization after the recombination: sweeps over the vertices near poor cells, in each of at most two rounds of
// flips, sweeps and collapses (the second while a cell is under 0.1).
inline constexpr int optimize_sweeps = 3;
inline constexpr int optimize_rounds = 2;

// Pictures.
inline constexpr int picture_width = 1200, picture_height = 900;

}  // namespace hexdom::defaults
