// Candidate hexahedra and prisms: vertex-based enumeration with early pruning, then an exact tiling check.
#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>

#include "hexdom/heap.hpp"
#include "hexdom/quality.hpp"
#include "internal.hpp"

namespace hexdom::recombination {

Adjacency::Adjacency(const TetMesh& mesh) : mesh_(mesh) {
  // Flat buffers (tet_mesh.hpp), not a vector per vertex: at a million points those were 0.8 GB of temporaries.
  const std::size_t n = mesh.points.size();
  // Each vertex's tets with it as their smallest vertex first, then the others.
  auto lowest = [&](int t) { return *std::min_element(mesh.tets[t].begin(), mesh.tets[t].end()); };
  group_by_vertex(
      n,
      [&](auto&& emit) {
        for (int t = 0; t < static_cast<int>(mesh.tets.size()); ++t) emit(lowest(t), t);
        for (int t = 0; t < static_cast<int>(mesh.tets.size()); ++t)
          for (int a : mesh.tets[t])
            if (a != lowest(t)) emit(a, t);
      },
      tet_off_, tet_);
  lowest_.assign(n, 0);
  for (int t = 0; t < static_cast<int>(mesh.tets.size()); ++t) ++lowest_[lowest(t)];
  vertex_neighbours(mesh, nbr_off_, nbr_);
  // Faces: at their smallest vertex, as the pair of the other two.
  group_by_vertex(
      n,
      [&](auto&& emit) {
        for (const Tet& t : mesh.tets)
          for (int k = 0; k < 4; ++k) {
            std::array<int, 3> f{t[(k + 1) % 4], t[(k + 2) % 4], t[(k + 3) % 4]};
            std::sort(f.begin(), f.end());
            emit(f[0], std::make_pair(f[1], f[2]));
          }
      },
      face_off_, face_);
  pack_sorted_unique_runs(face_, face_off_);
}

bool Adjacency::edge(int a, int b) const { return std::binary_search(neighbours_begin(a), neighbours_end(a), b); }

bool Adjacency::face(int a, int b, int c) const {
  if (a > b) std::swap(a, b);
  if (b > c) std::swap(b, c);
  if (a > b) std::swap(a, b);
  return std::binary_search(face_.begin() + face_off_[a], face_.begin() + face_off_[a + 1], std::make_pair(b, c));
}

namespace {

double corner(const std::vector<Point>& p, int o, int a, int b, int c) {
  const Vec3 e1 = p[a] - p[o], e2 = p[b] - p[o], e3 = p[c] - p[o];
  const double l = norm(e1) * norm(e2) * norm(e3);
  return l > 0 ? det3(e1, e2, e3) / l : -1.0;
}

// The places of a tet's vertices among the cell's first n, as bits; 0 when one is not the cell's.
unsigned places_of(const std::array<int, 8>& v, int n, const Tet& tet) {
  unsigned m = 0;
  for (int x : tet) {
    int k = 0;
    while (k < n && v[k] != x) ++k;
    if (k == n) return 0;
    m |= 1u << k;
  }
  return m;
}

// A tet whose places are those of one quad face of the cell: flat on it, not one of the cell's tets.
bool flat_on_a_quad(const CellTopology& topo, unsigned places) {
  for (int f = 0; f < topo.faces; ++f)
    if (topo.face[f].size == 4 && face_places(topo.face[f]) == places) return true;
  return false;
}

// Sorted intersection of neighbour lists, restricted to vertices above `floor`, into `out` (no allocation once
// the buffers have grown).
void common(const Adjacency& adj, std::initializer_list<int> of, int floor, std::vector<int>& out,
            std::vector<int>& scratch) {
  auto it = of.begin();
  out.assign(std::upper_bound(adj.neighbours_begin(*it), adj.neighbours_end(*it), floor), adj.neighbours_end(*it));
  for (++it; it != of.end(); ++it) {
    scratch.resize(out.size());
    const auto end = std::set_intersection(out.begin(), out.end(), adj.neighbours_begin(*it), adj.neighbours_end(*it),
                                           scratch.begin());
    scratch.resize(static_cast<std::size_t>(end - scratch.begin()));
    out.swap(scratch);
  }
}

// Runs `per_vertex(v0, out)` for every vertex in parallel blocks and concatenates the results in vertex order, so
// that the candidate list does not depend on the thread count.
template <class F>
std::vector<Candidate> for_each_vertex(int n, const F& per_vertex) {
  constexpr int block = 256;
  const int blocks = (n + block - 1) / block;
  std::vector<std::vector<Candidate>> found(static_cast<std::size_t>(blocks));
  tbb::parallel_for(0, blocks, [&](int b) {
    for (int v0 = b * block; v0 < std::min(n, (b + 1) * block); ++v0) per_vertex(v0, found[b]);
    found[b].shrink_to_fit();
  });
  // Concatenated into storage of the exact size, each block freed once moved: the candidates are the
  // recombination's largest data, and growing the result by doubling while every block was alive tripled them.
  std::size_t total = 0;
  for (const auto& f : found) total += f.size();
  std::vector<Candidate> out;
  out.reserve(total);
  for (std::size_t b = 0; b < found.size(); ++b) {
    out.insert(out.end(), std::make_move_iterator(found[b].begin()), std::make_move_iterator(found[b].end()));
    std::vector<Candidate>().swap(found[b]);
    // The blocks live in the threads' heaps, whose freed pages stay in the process: given back as they go, the
    // candidates are held once, not twice, at the end (a quarter of the peak at a million cells).
    if (b % 256 == 255) give_back_freed_memory();
  }
  give_back_freed_memory();
  return out;
}

}  // namespace

bool make_candidate(const Adjacency& adj, CellType type, const std::array<int, 8>& v, const CandidateOptions& o,
                    Candidate& out) {
  const std::vector<Point>& p = adj.mesh().points;
  const int n = node_count(type);
  const CellTopology& topo = topology(type);
  const double q = scaled_jacobian(p, type, v.data());
  if (q < o.min_quality) return false;
  const FoldLimit warp(o.max_warp_degrees);
  for (int f = 0; f < topo.faces; ++f) {
    const auto& lf = topo.face[f];
    if (lf.size == 4 && quad_folds_more_than(p, v[lf.v[0]], v[lf.v[1]], v[lf.v[2]], v[lf.v[3]], warp)) return false;
  }
  // Positive corners do not make a warped hex positive inside: its Jacobian's Bernstein bound must be too.
  if (type == CellType::hex && !(hex_jacobian_lower_bound(p, v.data()) > 0)) return false;
  // The tets with all four vertices among the cell's: each counted once, at its smallest vertex, and known by the
  // mask of its vertices' places in the cell (the cell's vertices are distinct), as are its faces.
  CandidateTets::Lists& lists = out.lists.edit();
  lists.tets.clear();
  lists.slivers.clear();
  // How many of the tets have each face; the faces met, in order (3 of 8 places: 56 at most).
  std::array<unsigned char, 256> count{};
  unsigned met[56];
  int met_count = 0;
  for (int k = 0; k < n; ++k)
    for (const int* t = adj.tets_begin(v[k]); t != adj.lowest_tets_end(v[k]); ++t) {
      const unsigned m = places_of(v, n, adj.mesh().tets[*t]);
      if (m == 0) continue;
      if (flat_on_a_quad(topo, m)) {
        lists.slivers.push_back(*t);
        continue;
      }
      lists.tets.push_back(*t);
      for (unsigned rest = m; rest; rest &= rest - 1) {
        const unsigned face = m & ~(rest & -rest);
        if (count[face]++ == 0) met[met_count++] = face;
      }
    }
  if (lists.tets.empty()) return false;
  // A cell lies in one solid: its tets (and the flat ones on its faces) of one region.
  if (!adj.mesh().region.empty()) {
    const int region = adj.mesh().region[lists.tets[0]];
    for (const auto* list : {&lists.tets, &lists.slivers})
      for (int t : *list)
        if (adj.mesh().region[t] != region) return false;
  }
  // The union of the tets must be bounded by exactly the cell's faces: one triangle for each triangular face, the
  // two triangles of one diagonal for each quad. Then the tets tile the cell.
  int boundary = 0;
  for (int i = 0; i < met_count; ++i) {
    if (count[met[i]] > 2) return false;
    boundary += count[met[i]] == 1;
  }
  auto has = [&](int a, int b, int c) { return count[(1u << a) | (1u << b) | (1u << c)] == 1; };
  int expected = 0;
  for (int f = 0; f < topo.faces; ++f) {
    const auto& lf = topo.face[f];
    const int a = lf.v[0], b = lf.v[1], c = lf.v[2];
    if (lf.size == 3) {
      if (!has(a, b, c)) return false;
      expected += 1;
    } else {
      const int d = lf.v[3];
      if (!((has(a, b, c) && has(a, c, d)) || (has(a, b, d) && has(b, c, d)))) return false;
      expected += 2;
    }
  }
  if (boundary != expected) return false;
  out.type = type;
  out.v = v;
  out.quality = q;
  out.volume = cell_volume(p, type, v.data());
  return true;
}

// Around v0: for each pair (a, b) of its higher neighbours, the vertices c > v0 such that v0-a-c-b is a quad of
// the mesh (both triangles of one diagonal are tet faces). A hex corner at v0 needs three such quads, a prism
// corner two, so the enumeration below only combines these short lists.
class QuadsAround {
 public:
  // `only` (optional, per higher neighbour): the pairs to look at; the others get no quad and no triangle.
  void build(const Adjacency& adj, int v0, const std::vector<char>* only = nullptr) {
    nb_ = std::upper_bound(adj.neighbours_begin(v0), adj.neighbours_end(v0), v0);
    k_ = static_cast<int>(adj.neighbours_end(v0) - nb_);
    off_.assign(static_cast<std::size_t>(k_ * k_ + 1), 0);
    list_.clear();
    // The tet faces at v0 between its higher neighbours, from the tets around it: the quad tests below ask for
    // them for every pair and every opposite vertex, and each was a binary search in the whole face list.
    at_v0_.assign(static_cast<std::size_t>(k_ * k_), 0);
    for (const int* t = adj.tets_begin(v0); t != adj.tets_end(v0); ++t) {
      int higher[3], h = 0;
      for (int x : adj.mesh().tets[*t])
        if (x > v0) higher[h++] = index_of(x);
      for (int a = 0; a < h; ++a)
        for (int b = a + 1; b < h; ++b) at_v0_[higher[a] * k_ + higher[b]] = at_v0_[higher[b] * k_ + higher[a]] = 1;
    }
    triangle_.assign(static_cast<std::size_t>(k_ * k_), 0);
    for (int i = 0; i < k_; ++i)
      for (int j = 0; j < k_; ++j) {
        if (j > i && (!only || ((*only)[i] && (*only)[j]))) {
          const bool diagonal_ij = at_v0_[i * k_ + j];  // v0, i, j a tet face
          triangle_[i * k_ + j] = triangle_[j * k_ + i] = diagonal_ij;
          // v0-i-c-j is a quad when both triangles of one diagonal are tet faces: (v0, i, c) and (v0, c, j), or
          // (v0, i, j) and (i, c, j). Without the second diagonal, c is a higher
          // neighbour of v0 (ascending, as the common neighbours are): no list intersection is needed.
          if (!diagonal_ij) {
            for (int ic = 0; ic < k_; ++ic)
              if (at_v0_[i * k_ + ic] && at_v0_[ic * k_ + j]) list_.push_back(nb_[ic]);
          } else {
            common(adj, {nb_[i], nb_[j]}, v0, tmp_, scratch_);
            for (int c : tmp_) {
              const int ic = index_of(c);
              if ((ic >= 0 && at_v0_[i * k_ + ic] && at_v0_[ic * k_ + j]) || adj.face(nb_[i], c, nb_[j]))
                list_.push_back(c);
            }
          }
        }
        off_[i * k_ + j + 1] = static_cast<int>(list_.size());
      }
  }
  int size() const { return k_; }
  int neighbour(int i) const { return nb_[i]; }
  // The index of x among v0's higher neighbours, -1 if it is not one.
  int index_of(int x) const {
    const int* it = std::lower_bound(nb_, nb_ + k_, x);
    return it != nb_ + k_ && *it == x ? static_cast<int>(it - nb_) : -1;
  }
  // The higher neighbours of v0 (before build(): the same ones) as indices: 1 where x shares a listed tet with v0.
  static void neighbours_in(const Adjacency& adj, int v0, const std::vector<int>& tets, std::vector<char>& out) {
    const int* nb = std::upper_bound(adj.neighbours_begin(v0), adj.neighbours_end(v0), v0);
    out.assign(static_cast<std::size_t>(adj.neighbours_end(v0) - nb), 0);
    for (int t : tets)
      for (int x : adj.mesh().tets[t])
        if (x > v0) out[static_cast<std::size_t>(std::lower_bound(nb, adj.neighbours_end(v0), x) - nb)] = 1;
  }
  bool triangle(int i, int j) const { return triangle_[i * k_ + j]; }  // v0, i, j a tet face
  // The quads' fourth vertices for neighbours i and j (either order).
  const int* list() const { return list_.data(); }  // every pair's fourth vertices, one after the other
  std::size_t listed() const { return list_.size(); }
  std::pair<const int*, const int*> opposite(int i, int j) const {
    if (i > j) std::swap(i, j);
    return {list_.data() + off_[i * k_ + j], list_.data() + off_[i * k_ + j + 1]};
  }

 private:
  const int* nb_ = nullptr;
  int k_ = 0;
  std::vector<int> off_, list_, tmp_, scratch_;
  std::vector<char> triangle_, at_v0_;
};

std::vector<Candidate> hex_candidates(const Adjacency& adj, const CandidateOptions& o) {
  const std::vector<Point>& p = adj.mesh().points;
  const FoldLimit warp(o.max_warp_degrees);
  return for_each_vertex(static_cast<int>(p.size()), [&](int v0, std::vector<Candidate>& out) {
    thread_local QuadsAround quads;
    thread_local std::vector<int> s6, scratch;
    thread_local std::vector<char> flat2, fold_flags, fold_done;
    thread_local Candidate c;
    quads.build(adj, v0);
    const int k = quads.size();
    // The three quads at v0 folded no more than make_candidate allows, each tested once per pair of neighbours
    // (the same call as make_candidate's, so the same value): most tuples fail on a fold, and found here they fail
    // before the loops below them.
    auto within_fold = [&](std::vector<char>& flat, const int* b, const int* e, auto&& folds) {
      flat.clear();
      for (const int* q = b; q != e; ++q) flat.push_back(!folds(*q));
      return std::find(flat.begin(), flat.end(), 1) != flat.end();
    };
    // Faces {0, 1, 5, 4} and {3, 0, 4, 7} depend on one pair of neighbours each, (i1, i4) and (i3, i4), met again
    // for every i3 and every i1: their flags are computed the first time (same calls, same values) and kept, one set
    // for the first face and one for each order of the second's pair. The flags of a pair with none within the
    // fold are not needed: nullptr.
    const std::size_t listed = quads.listed();
    fold_flags.assign(3 * listed, 0);
    fold_done.assign(static_cast<std::size_t>(2 * k * k), 0);  // 0: not yet; 1: none within the fold; 2: some
    auto within_fold_once = [&](int face, int i, int j, const int* b, const int* e, auto&& folds) -> const char* {
      const std::size_t at = static_cast<std::size_t>(face == 0 ? 0
                                                      : i < j   ? 1
                                                                : 2) *
                                 listed +
                             static_cast<std::size_t>(b - quads.list());
      char& done = fold_done[static_cast<std::size_t>(face * k * k + i * k + j)];
      if (!done) {
        bool any = false;
        for (const int* q = b; q != e; ++q) any |= (fold_flags[at + static_cast<std::size_t>(q - b)] = !folds(*q));
        done = any ? 2 : 1;
      }
      return done == 2 ? fold_flags.data() + at : nullptr;
    };
    // Each hex is found once: at its smallest vertex, with v1 the smallest of that corner's three neighbours
    // (the other two orders of a right-handed corner are rotations of the same hex; left-handed ones fail det > 0).
    for (int i1 = 0; i1 < k; ++i1)
      for (int i3 = i1 + 1; i3 < k; ++i3) {
        const auto [b2, e2] = quads.opposite(i1, i3);
        if (b2 == e2) continue;
        const int v1 = quads.neighbour(i1), v3 = quads.neighbour(i3);
        bool face_0321_tested = false;
        for (int i4 = i1 + 1; i4 < k; ++i4) {
          if (i4 == i3) continue;
          const auto [b5, e5] = quads.opposite(i1, i4);
          const auto [b7, e7] = quads.opposite(i3, i4);
          if (b5 == e5 || b7 == e7) continue;
          const int v4 = quads.neighbour(i4);
          if (corner(p, v0, v1, v3, v4) < o.min_quality) continue;
          // hex face {0, 3, 2, 1}, once per (v1, v3); then {0, 1, 5, 4} and {3, 0, 4, 7}
          if (!face_0321_tested) {
            face_0321_tested = true;
            if (!within_fold(flat2, b2, e2, [&](int v2) { return quad_folds_more_than(p, v0, v3, v2, v1, warp); }))
              break;
          }
          const char* flat5 = within_fold_once(0, i1, i4, b5, e5,
                                               [&](int v5) { return quad_folds_more_than(p, v0, v1, v5, v4, warp); });
          if (!flat5) continue;
          const char* flat7 = within_fold_once(1, i3, i4, b7, e7,
                                               [&](int v7) { return quad_folds_more_than(p, v3, v0, v4, v7, warp); });
          if (!flat7) continue;
          for (const int* q2 = b2; q2 != e2; ++q2) {
            const int v2 = *q2;
            if (v2 == v4 || !flat2[q2 - b2]) continue;
            for (const int* q5 = b5; q5 != e5; ++q5) {
              const int v5 = *q5;
              if (!flat5[q5 - b5] || v5 == v2 || v5 == v3 || corner(p, v1, v2, v0, v5) < o.min_quality) continue;
              for (const int* q7 = b7; q7 != e7; ++q7) {
                const int v7 = *q7;
                if (!flat7[q7 - b7] || v7 == v1 || v7 == v2 || v7 == v5) continue;
                if (corner(p, v3, v0, v2, v7) < o.min_quality || corner(p, v4, v7, v5, v0) < o.min_quality) continue;
                common(adj, {v2, v5, v7}, v0, s6, scratch);
                for (int v6 : s6) {
                  if (v6 == v1 || v6 == v3 || v6 == v4) continue;
                  // The four corners the loops above could not test yet, as scaled_jacobian tests them (the same
                  // vertex order, so the same values): most tuples fail here, before make_candidate's work.
                  if (corner(p, v6, v5, v7, v2) < o.min_quality || corner(p, v2, v3, v1, v6) < o.min_quality ||
                      corner(p, v5, v4, v6, v1) < o.min_quality || corner(p, v7, v6, v4, v3) < o.min_quality)
                    continue;
                  const std::array<int, 8> v{v0, v1, v2, v3, v4, v5, v6, v7};
                  // Kept without its tets: the selection does not ask for them (recombine() finds the chosen
                  // ones' again), and a million small lists would stay as freed, fragmented heap.
                  if (make_candidate(adj, CellType::hex, v, o, c))
                    out.push_back({c.type, c.v, c.quality, c.volume, {}});
                }
              }
            }
          }
        }
      }
  });
}

std::vector<Candidate> prism_candidates(const Adjacency& adj, const CandidateOptions& o,
                                        const std::vector<char>& used) {
  const std::vector<Point>& p = adj.mesh().points;
  const double corner_min = o.min_quality * std::sqrt(3.0) / 2.0;  // a prism corner's scaled Jacobian, unscaled
  const FoldLimit warp(o.max_warp_degrees);
  const double scale = topology(CellType::prism).jacobian_scale;
  return for_each_vertex(static_cast<int>(p.size()), [&](int v0, std::vector<Candidate>& out) {
    thread_local QuadsAround quads;
    thread_local std::vector<signed char> folds_0143;
    thread_local Candidate c;
    auto is_used = [&](int t) { return !used.empty() && used[t] != 0; };
    if (std::all_of(adj.tets_begin(v0), adj.tets_end(v0), is_used)) return;  // every tet around it is taken
    // A prism with a taken tet at v0 is refused anyway (its tets must all be free): found before its tiling.
    thread_local std::vector<int> used_here, free_here;
    used_here.clear();
    free_here.clear();
    for (const int* t = adj.tets_begin(v0); t != adj.tets_end(v0); ++t)
      (is_used(*t) ? used_here : free_here).push_back(*t);
    // Each edge of a prism at v0 is an edge of one of its tets, all free: its neighbours there share a free tet with
    // v0, and only their quads are looked for.
    thread_local std::vector<char> free_neighbour;
    QuadsAround::neighbours_in(adj, v0, free_here, free_neighbour);
    const CellTopology& topo = topology(CellType::prism);
    auto takes_a_used_tet = [&](const std::array<int, 8>& v) {
      for (int t : used_here)
        if (const unsigned m = places_of(v, 6, adj.mesh().tets[t]); m != 0 && !flat_on_a_quad(topo, m)) return true;
      return false;
    };
    quads.build(adj, v0, &free_neighbour);
    const int k = quads.size();
    // Found once: v0 the smallest vertex; at v0 the triangle neighbours (v1, v2) and the edge v3 are fixed by
    // the right-handed order.
    for (int i3 = 0; i3 < k; ++i3) {
      if (!free_neighbour[i3]) continue;
      for (int i1 = 0; i1 < k; ++i1) {
        if (i1 == i3) continue;
        const auto [b4, e4] = quads.opposite(i1, i3);
        if (b4 == e4) continue;
        // Face {0, 1, 4, 3} depends on i1, i3 and v4 only: its fold is tested once, when first needed, not once
        // per i2 (the same call, the same value). -1: not yet.
        folds_0143.assign(static_cast<std::size_t>(e4 - b4), -1);
        for (int i2 = 0; i2 < k; ++i2) {
          if (i2 == i1 || i2 == i3 || !quads.triangle(i1, i2)) continue;
          const auto [b5, e5] = quads.opposite(i2, i3);
          if (b5 == e5) continue;
          const int v1 = quads.neighbour(i1), v2 = quads.neighbour(i2), v3 = quads.neighbour(i3);
          if (corner(p, v0, v1, v2, v3) < corner_min) continue;
          for (const int* q4 = b4; q4 != e4; ++q4) {
            const int v4 = *q4;
            // Corner 1 and face {0, 1, 4, 3} as make_candidate tests them, before the loop over v5.
            if (v4 == v2 || corner(p, v1, v2, v0, v4) * scale < o.min_quality) continue;
            signed char& folds = folds_0143[static_cast<std::size_t>(q4 - b4)];
            if (folds < 0) folds = quad_folds_more_than(p, v0, v1, v4, v3, warp);
            if (folds) continue;
            for (const int* q5 = b5; q5 != e5; ++q5) {
              const int v5 = *q5;
              if (v5 == v1 || v5 == v4 || !adj.face(v3, v4, v5) || !adj.edge(v4, v5)) continue;
              const std::array<int, 8> v{v0, v1, v2, v3, v4, v5, -1, -1};
              if (!takes_a_used_tet(v) && make_candidate(adj, CellType::prism, v, o, c) &&
                  std::none_of(c.tets().begin(), c.tets().end(), is_used))
                out.push_back(c);
            }
          }
        }
      }
    }
  });
}

}  // namespace hexdom::recombination
