// The faces of a set of cells, matched by their vertices: the one piece of code that stats, conformity checks and
// recombination use to see which cells touch, which faces are on the boundary and which quads hang.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "hexdom/mixed_mesh.hpp"

namespace hexdom {

// A face's key, as CellFace::key has it: its `size` vertices (3 or 4; a tetrahedron's four corners too) sorted, -1
// after a triangle's three.
std::array<int, 4> face_key(const int* v, int size);
inline std::array<int, 4> face_key(int a, int b, int c) {
  const int v[3] = {a, b, c};
  return face_key(v, 3);
}

struct CellFace {
  std::array<int, 4> key;    // sorted vertex ids, -1 padded for triangles
  std::array<int, 4> nodes;  // the face as the cell orients it (outward)
  int cell;
  std::uint8_t size;
};

// All faces of all cells, sorted by key then cell: faces with equal keys are adjacent. With `quads_only`, the quad
// faces alone, in the same order (a quad's key never equals a triangle's).
std::vector<CellFace> collect_faces(const std::vector<Cell>& cells, bool quads_only = false);

struct FaceMatching {
  std::vector<CellFace> boundary;       // faces with one cell (hanging pairs and hanging quads excluded)
  std::vector<CellFace> hanging_quads;  // a quad with one cell, matched by two one-cell triangles across a diagonal
  std::size_t interior = 0;             // faces shared by exactly two cells
  std::size_t non_manifold = 0;         // faces shared by more than two cells
};
FaceMatching match_faces(const std::vector<Cell>& cells);

// The faces two cells of different regions share (a part of several solids), each once, as the cell of the lower
// region orients it (outward from that cell). None when every cell is in one region.
std::vector<CellFace> faces_between_regions(const std::vector<Cell>& cells);

}  // namespace hexdom
