// Internal to src/io: our readers of the polygon-soup formats. Each checks every count against the bytes the file
// holds, every vertex index against the vertices read, and every coordinate for being finite, and throws
// Error(unreadable_input) naming the file, the problem and where it is.
#pragma once
#include <string>
#include <vector>

#include "hexdom/geometry.hpp"
#include "scanner.hpp"

namespace hexdom::detail {

struct PolygonSoup {
  std::vector<Point> points;
  std::vector<int> offset{0};  // polygon p's vertices are corners[offset[p] .. offset[p+1])
  std::vector<int> corners;
  void add_corner(Scanner& in, long long v) {
    if (v < 0 || v >= static_cast<long long>(points.size()))
      in.fail("a face refers to vertex " + std::to_string(v) + " of " + std::to_string(points.size()));
    corners.push_back(static_cast<int>(v));
  }
  void end_polygon(Scanner& in) {
    if (corners.size() - static_cast<std::size_t>(offset.back()) < 3) in.fail("a face with fewer than 3 vertices");
    offset.push_back(static_cast<int>(corners.size()));
  }
  std::size_t polygons() const { return offset.size() - 1; }
};

// STL, ASCII or binary; vertices welded on exact coordinates, numbered in order of first appearance.
PolygonSoup read_stl(Scanner& in);
// OBJ: `v` and `f` lines (v, v/vt, v/vt/vn, v//vn; negative indices count back); the rest is ignored.
PolygonSoup read_obj(Scanner& in);
// OFF and its variants (COFF, NOFF, STOFF, 4OFF: the extra values are skipped), ASCII.
PolygonSoup read_off(Scanner& in);
// PLY, ASCII or binary of either byte order: the vertex element's x, y, z and the face element's vertex_indices
// (or vertex_index) list; other elements and properties are skipped.
PolygonSoup read_ply(Scanner& in);

}  // namespace hexdom::detail
