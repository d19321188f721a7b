// Cell measures: exact volumes (trilinear hexes, bilinear quad faces) and the minimum scaled Jacobian.
// Hot-loop code used by recombination too, so it works on a point array and a node list, not on a mesh object.
#pragma once
#include <cmath>
#include <vector>

#include "hexdom/mixed_mesh.hpp"

namespace hexdom {

// Integral of x·n over a planar triangle (3 nodes) or a bilinear quad (4 nodes), x measured from `origin`,
// n the un-normalised normal of the counter-clockwise order. Exact (2×2 Gauss on the bilinear patch).
double face_flux(const std::vector<Point>& pts, const int* v, int size, const Point& origin);

// Signed volume of the region bounded by the cell's faces (= the trilinear map's volume for a hex).
double cell_volume(const std::vector<Point>& pts, CellType type, const int* v);

// Minimum over the cell's corners of det(e1,e2,e3)/(|e1||e2||e3|), scaled so the ideal element gives 1
// (regular tet, equilateral right prism, equilateral pyramid, cube), clamped to [-1, 1].
// Negative or zero: the cell is inverted or degenerate at that corner.
double scaled_jacobian(const std::vector<Point>& pts, CellType type, const int* v);

// scaled_jacobian of a cell while one of its vertices (the node at `slot`) moves, the same to the bit with that
// vertex at x: the corners away from it are measured once, and the edges that do not end at it. For searches that
// try many places of one vertex (the optimization's moves, the closing's star centres) over a cell whose other
// vertices stay where they were when it was made.
class MovingVertexQuality {
 public:
  MovingVertexQuality(const std::vector<Point>& pts, CellType type, const int* v, int slot);
  double at(const Point& x) const;

 private:
  struct Corner {
    int moving;  // -1: not at the moving vertex (q is its value), 0: at it, 1..3: its edge to it
    double q;
    int node[4];  // the corner's nodes, as the cell's topology lists them
    Vec3 e[3];    // the edges that do not move, with their lengths
    double length[3];
  };
  Point p_[8];
  int nodes_ = 0, slot_ = 0, corners_ = 0;
  double scale_ = 1;
  Corner corner_[8];
};

// How far a quad face a-b-c-d folds: the angle in degrees between the normals of its two triangles, the larger over
// its two diagonals (0 when planar, 180 when degenerate).
double quad_fold_degrees(const std::vector<Point>& pts, int a, int b, int c, int d);
// A fold limit in degrees with its cosine, computed once for the many quads tested against it.
struct FoldLimit {
  FoldLimit(double limit_degrees) : degrees(limit_degrees), cosine(std::cos(limit_degrees * pi / 180.0)) {}
  double degrees, cosine;
};
// quad_fold_degrees(pts, a, b, c, d) > limit.degrees, mostly without its arc cosines.
bool quad_folds_more_than(const std::vector<Point>& pts, int a, int b, int c, int d, const FoldLimit& limit);

// A lower bound of a hex's Jacobian determinant over the whole cell: the smallest of its 27 Bernstein coefficients
// (det J of the trilinear map is of degree 2 in each parameter; Johnen, Remacle & Geuzaine). Positive: the hex is
// valid everywhere, not only at its corners, which a warped hex can fail to be.
double hex_jacobian_lower_bound(const std::vector<Point>& pts, const int* v);

// Of zero volume: |volume| below 1e-12 of the cube of the cell's own bounding-box diagonal — flat to the precision
// of its coordinates, whatever its size beside the part's (`hexdom stats`, the solver check, TetGen's flat tets).
bool zero_volume(const std::vector<Point>& pts, CellType type, const int* v, double volume);

inline double cell_volume(const MixedMesh& m, const Cell& c) { return cell_volume(m.points, c.type, c.v.data()); }
inline double scaled_jacobian(const MixedMesh& m, const Cell& c) {
  return scaled_jacobian(m.points, c.type, c.v.data());
}

}  // namespace hexdom
