// The vertex moves' view of the mesh (optimize.cpp): what each vertex may do — move inside, slide on the surface or
// along a feature curve, or stay — and the per-vertex lists it is worked out from.
#pragma once
#include <array>
#include <cstddef>
#include <vector>

#include "core/faces.hpp"
#include "core/topology.hpp"
#include "hexdom/mixed_mesh.hpp"

namespace hexdom::optimization {

// Entries per vertex, flat (CSR): the cells around each vertex, or its boundary faces.
struct AroundVertex {
  template <class Each>
  AroundVertex(std::size_t vertices, const Each& each) {
    group_by_vertex(vertices, each, off, at);
  }
  std::size_t size(std::size_t v) const { return off[v + 1] - off[v]; }
  std::vector<std::size_t> off;
  std::vector<int> at;
};

AroundVertex cells_around(const MixedMesh& m);

enum class Mobility : char { fixed, inside, on_surface, on_curve };

// The un-normalised normal of a boundary face (a quad's from its diagonals).
Vec3 face_normal(const std::vector<Point>& p, const CellFace& f);

// Where the boundary faces at v look: their mean direction, and the least cosine of one of them to it.
struct Facing {
  Vec3 normal{0, 0, 0};
  double least_cos = 1.0;
};
Facing facing(const std::vector<Point>& p, const FaceMatching& faces, const AroundVertex& boundary_at, std::size_t v);

// Boundary faces further apart than this in direction are a feature: their vertex does not slide.
constexpr double smooth_degrees = 30.0;

// A feature curve straight through a vertex within this (degrees): the vertex slides along it; its faces turn no
// further than this either.
constexpr double straight_degrees = 10.0;

// The point of the polyline a, v, b nearest x.
Point on_polyline(const Point& a, const Point& v, const Point& b, const Point& x);

// What each vertex may do. Inside: on no face that only one cell has (found from the cells, not from `m.boundary`,
// so a mesh whose boundary list is missing cannot have its boundary moved). On the surface: every boundary face at it
// listed in `m.boundary` with one patch, within `smooth_degrees` of their mean direction, no hanging quad at it. On
// a curve: as curve_through says (`ends` given the curve's two neighbours), when `curves`: with an input surface to
// stay on that is not a CAD model's triangulation (whose straight edges only approximate the model's curves: the
// vertices are put on those after); a corner, or a vertex where the curve turns, stays.
std::vector<Mobility> mobility(const MixedMesh& m, const FaceMatching& faces, const AroundVertex& boundary_at,
                               std::vector<std::array<int, 2>>& ends, bool curves);

}  // namespace hexdom::optimization
