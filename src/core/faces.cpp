#include "core/faces.hpp"

#include <algorithm>

#include <tbb/parallel_sort.h>

namespace hexdom {

std::vector<CellFace> collect_faces(const std::vector<Cell>& cells, bool quads_only) {
  // Counted first: a hex-dominant mesh has nearly six faces a cell, and a vector grown past a guess holds both its
  // old and new buffers at once (the peak of the whole run at 180 k cells).
  std::size_t count = 0;
  for (const Cell& c : cells) {
    const CellTopology& t = topology(c.type);
    for (int f = 0; f < t.faces; ++f) count += !quads_only || t.face[f].size == 4;
  }
  std::vector<CellFace> faces;
  faces.reserve(count);
  for (int c = 0; c < static_cast<int>(cells.size()); ++c) {
    const CellTopology& t = topology(cells[c].type);
    for (int f = 0; f < t.faces; ++f) {
      if (quads_only && t.face[f].size != 4) continue;
      CellFace face{{-1, -1, -1, -1}, {-1, -1, -1, -1}, c, static_cast<std::uint8_t>(t.face[f].size)};
      for (int k = 0; k < face.size; ++k) face.nodes[k] = face.key[k] = cells[c].v[t.face[f].v[k]];
      std::sort(face.key.begin(), face.key.begin() + face.size);
      faces.push_back(face);
    }
  }
  // A total order (no two faces of one cell share a key): the parallel sort gives the one result on any thread count.
  tbb::parallel_sort(faces.begin(), faces.end(), [](const CellFace& a, const CellFace& b) {
    return a.key != b.key ? a.key < b.key : a.cell < b.cell;
  });
  return faces;
}

std::array<int, 4> face_key(const int* v, int size) {
  std::array<int, 4> k{v[0], v[1], v[2], size == 4 ? v[3] : -1};
  // Insertion sort of three or four: std::sort over a runtime length makes GCC warn of bounds it cannot see.
  for (int i = 1; i < size; ++i)
    for (int j = i; j > 0 && k[j] < k[j - 1]; --j) std::swap(k[j], k[j - 1]);
  return k;
}

FaceMatching match_faces(const std::vector<Cell>& cells) {
  const std::vector<CellFace> faces = collect_faces(cells);
  std::vector<CellFace> single;
  FaceMatching m;
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j].key == faces[i].key) ++j;
    const std::size_t n = j - i;
    if (n == 1)
      single.push_back(faces[i]);
    else if (n == 2)
      ++m.interior;
    else
      ++m.non_manifold;
    i = j;
  }
  // A one-cell quad is hanging when both triangles of one of its diagonal splits are one-cell faces too.
  auto find = [&](const std::array<int, 4>& key) {
    auto it = std::lower_bound(single.begin(), single.end(), key,
                               [](const CellFace& f, const std::array<int, 4>& k) { return f.key < k; });
    return it != single.end() && it->key == key ? it - single.begin() : std::ptrdiff_t{-1};
  };
  std::vector<char> covered(single.size(), 0);
  for (std::size_t i = 0; i < single.size(); ++i) {
    const CellFace& q = single[i];
    if (q.size != 4) continue;
    const auto& v = q.nodes;
    const std::array<std::array<int, 4>, 2> split[2] = {{face_key(v[0], v[1], v[2]), face_key(v[0], v[2], v[3])},
                                                        {face_key(v[0], v[1], v[3]), face_key(v[1], v[2], v[3])}};
    for (const auto& s : split) {
      const auto t0 = find(s[0]), t1 = find(s[1]);
      if (t0 >= 0 && t1 >= 0) {
        covered[i] = covered[t0] = covered[t1] = 1;
        m.hanging_quads.push_back(q);
        break;
      }
    }
  }
  for (std::size_t i = 0; i < single.size(); ++i)
    if (!covered[i]) m.boundary.push_back(single[i]);
  return m;
}

std::vector<CellFace> faces_between_regions(const std::vector<Cell>& cells) {
  std::vector<CellFace> out;
  if (std::all_of(cells.begin(), cells.end(), [&](const Cell& c) { return c.region == cells[0].region; })) return out;
  const std::vector<CellFace> faces = collect_faces(cells);
  for (std::size_t i = 0; i + 1 < faces.size(); ++i) {
    const CellFace &a = faces[i], &b = faces[i + 1];
    if (a.key == b.key && cells[a.cell].region != cells[b.cell].region)
      out.push_back(cells[a.cell].region < cells[b.cell].region ? a : b);
  }
  return out;
}

}  // namespace hexdom
