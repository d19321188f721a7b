// Which candidates conflict: sharing a tet, or faces that could not meet in a conforming mesh. Answered on demand
// from the candidates at each vertex; no graph is stored (at a million cells it had 111 M edges and was the peak).
#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "internal.hpp"

namespace hexdom::recombination {

namespace {

// Bit j of mx set when x's j-th vertex is also one of y's, bit i of my when y's i-th is one of x's.
void shared_masks(const Candidate& x, const Candidate& y, unsigned& mx, unsigned& my) {
  mx = my = 0;
  const int nx = node_count(x.type), ny = node_count(y.type);
  for (int j = 0; j < nx; ++j)
    for (int i = 0; i < ny; ++i)
      if (x.v[j] == y.v[i]) mx |= 1u << j, my |= 1u << i;
}

// Set bits of a mask of up to 8 vertices (the build targets plain x86-64, where __builtin_popcount is a call).
int bits(unsigned m) {
  int n = 0;
  for (; m; m &= m - 1) ++n;
  return n;
}

std::array<int, 4> sorted_face(const Candidate& c, const LocalFace& f) {
  std::array<int, 4> a{-1, -1, -1, -1};
  for (int j = 0; j < f.size; ++j) a[j] = c.v[f.v[j]];
  std::sort(a.begin(), a.end());  // -1 padding sorts first on both sides
  return a;
}

// Does every face of x meet y's vertices in nothing, a vertex, an edge, or the whole face (that y has too)?
// mx, my: the shared-vertex masks of x and of y.
bool faces_meet_cleanly(const Candidate& x, unsigned mx, const Candidate& y, unsigned my) {
  const CellTopology& tx = topology(x.type);
  const CellTopology& ty = topology(y.type);
  for (int f = 0; f < tx.faces; ++f) {
    const LocalFace& lf = tx.face[f];
    const unsigned s = mx & face_places(lf);
    const int k = bits(s);
    if (k <= 1) continue;
    if (k == lf.size) {
      // The whole face: y must have the same face (same vertices, same kind).
      const std::array<int, 4> a = sorted_face(x, lf);
      bool found = false;
      for (int g = 0; g < ty.faces && !found; ++g)
        found = ty.face[g].size == lf.size && (my & face_places(ty.face[g])) == face_places(ty.face[g]) &&
                sorted_face(y, ty.face[g]) == a;
      if (!found) return false;
    } else if (lf.size == 4) {
      if (k == 3) return false;  // a quad half-shared
      const unsigned d0 = (1u << lf.v[0]) | (1u << lf.v[2]), d1 = (1u << lf.v[1]) | (1u << lf.v[3]);
      if (s == d0 || s == d1) return false;  // its diagonal, an edge of y
    }
  }
  return true;
}

}  // namespace

bool compatible(const Candidate& a, const Candidate& b) {
  unsigned ma, mb;
  shared_masks(a, b, ma, mb);
  return faces_meet_cleanly(a, ma, b, mb) && faces_meet_cleanly(b, mb, a, ma);
}

Conflicts::Conflicts(const std::vector<Candidate>& c) : c_(c) {
  std::size_t vertex_count = 0;
  for (const Candidate& x : c)
    for (int k = 0; k < node_count(x.type); ++k) vertex_count = std::max<std::size_t>(vertex_count, x.v[k] + 1);
  group_by_vertex(
      vertex_count,
      [&](auto&& emit) {  // ascending within each vertex
        for (std::size_t i = 0; i < c.size(); ++i)
          for (int k = 0; k < node_count(c[i].type); ++k) emit(c[i].v[k], static_cast<int>(i));
      },
      off_, at_);
}

bool Conflicts::conflict(int i, int j) const {
  // Sharing a tet needs no test of its own: four vertices of a hex or a prism that are not one of its faces always
  // put three on one of its quads or two on a quad's diagonal, which compatible() refuses (and a tet on a face is
  // a flat one, not in `tets`). The tests compare both definitions on overlapping candidates.
  return i != j && !compatible(c_[i], c_[j]);
}

std::vector<int> chosen_conflict_counts(const Conflicts& g, const ChosenAt& at) {
  std::vector<int> tight(g.size(), 0);
  tbb::enumerable_thread_specific<std::pair<Conflicts::Scratch, std::vector<int>>> scratch;
  tbb::parallel_for(tbb::blocked_range<int>(0, static_cast<int>(g.size()), 4096),
                    [&](const tbb::blocked_range<int>& r) {
                      auto& [s, hits] = scratch.local();
                      for (int v = r.begin(); v != r.end(); ++v) {
                        at.conflicts_of(v, s, hits);
                        tight[v] = static_cast<int>(hits.size());
                      }
                    });
  return tight;
}

ConflictGraph conflict_graph(const std::vector<Candidate>& c) {
  const Conflicts conflicts(c);
  Conflicts::Scratch s;
  std::vector<int> row;
  ConflictGraph g;
  g.off.assign(1, 0);
  for (std::size_t i = 0; i < c.size(); ++i) {
    conflicts.neighbours(static_cast<int>(i), s, row);
    g.adj.insert(g.adj.end(), row.begin(), row.end());
    g.off.push_back(g.adj.size());
  }
  return g;
}

}  // namespace hexdom::recombination
