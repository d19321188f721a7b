// A part of several solids that share faces (Surface::patch_solids): the closed surface of each solid, and the
// outer one, taken out of the surface that holds every face once.
#pragma once
#include <array>
#include <map>
#include <vector>

#include "hexdom/mixed_mesh.hpp"
#include "hexdom/surface.hpp"
#include "hexdom/tet_mesh.hpp"
#include "hexdom/validate.hpp"

namespace hexdom {

// How many solids the surface bounds: 1 without patch_solids.
int region_count(const Surface& s);

// The closed surface of solid `region` (from 0), outward from it; -1: the part's outer surface (the faces with the
// outside on one side), outward. Its points are the ones its triangles use, in the order of first use; `triangle_of`,
// when given, gets each triangle's index in `s`. Patches, their names and the exact geometry are carried over.
Surface region_surface(const Surface& s, int region, std::vector<int>* triangle_of = nullptr);

// `patch_solids` renumbered for a surface whose patches are now numbered `patch` (one per triangle of `s`, whose
// patches are `s.patch`): a patch made of one face's triangles takes that face's sides.
std::vector<std::array<int, 2>> renumbered_sides(const Surface& s, const std::vector<int>& patch);

// The boundary triangles of `tets` on faces two solids share (by their patch in `boundary`) dropped: once every
// solid's tets are in one mesh, those faces are inside it. Returns them, by their sorted vertices, with their patch.
std::map<std::array<int, 3>, int> drop_shared_faces(const Surface& boundary, TetMesh& tets);

// The faces of `mesh` between cells of two solids that lie on `shared`'s triangles (a quad on two of them), each once,
// outward from the cell of the lower region, with the triangles' patch: the faces two solids share, as a group of
// their own in the output.
std::vector<BoundaryFace> faces_between_solids(const MixedMesh& mesh, const std::map<std::array<int, 3>, int>& shared);

// check_surface for a surface of several solids: each solid's closed surface and the outer one checked as a
// surface of one solid (nothing repaired: a solid whose triangles would need turning is refused); the counts are the
// whole surface's (each shared face once), the volume, area, box, components and genus the outer surface's. A
// refusal names the solid ("solid 2: ...") and `defective` lists triangles of `s`.
SurfaceReport check_regions(const Surface& s, const CheckOptions& options);

}  // namespace hexdom
