// Internal to src/recombine: the tet mesh's adjacency, candidate cells, their conflicts, the selection.
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/faces.hpp"
#include "core/topology.hpp"
#include "hexdom/mixed_mesh.hpp"
#include "hexdom/recombine.hpp"
#include "hexdom/tet_mesh.hpp"

namespace hexdom::recombination {

// Vertex-to-vertex and vertex-to-tet adjacency (CSR, sorted), and the face queries the enumeration needs.
class Adjacency {
 public:
  explicit Adjacency(const TetMesh& mesh);
  const TetMesh& mesh() const { return mesh_; }
  const int* neighbours_begin(int v) const { return nbr_.data() + nbr_off_[v]; }
  const int* neighbours_end(int v) const { return nbr_.data() + nbr_off_[v + 1]; }
  const int* tets_begin(int v) const { return tet_.data() + tet_off_[v]; }
  const int* tets_end(int v) const { return tet_.data() + tet_off_[v + 1]; }
  // The first of v's tets are those whose smallest vertex is v (ascending; the others follow, ascending): a cell's
  // tets are found by visiting each tet once, at its smallest vertex.
  const int* lowest_tets_end(int v) const { return tet_.data() + tet_off_[v] + lowest_[v]; }
  bool edge(int a, int b) const;
  bool face(int a, int b, int c) const;  // a triangle of some tet

 private:
  const TetMesh& mesh_;
  std::vector<int> nbr_off_, nbr_, tet_off_, tet_, lowest_;
  // Every tet face (a < b < c) stored as (b, c) under a, sorted: a face query is one binary search.
  std::vector<int> face_off_;
  std::vector<std::pair<int, int>> face_;
};

// A candidate's tets, behind one pointer: the hex candidates are stored without them (most are never chosen), and
// two empty vectors were 48 of a candidate's 104 bytes, the recombination's largest array. Copies are deep.
class CandidateTets {
 public:
  struct Lists {
    std::vector<int> tets;     // the tets it is made of (flat tets on its quad faces excluded)
    std::vector<int> slivers;  // flat tets lying on one of its quad faces (shared with a neighbour without conflict)
  };
  CandidateTets() = default;
  CandidateTets(const CandidateTets& o) : p_(o.p_ ? std::make_unique<Lists>(*o.p_) : nullptr) {}
  CandidateTets(CandidateTets&&) noexcept = default;
  CandidateTets& operator=(const CandidateTets& o) {
    if (this != &o) p_ = o.p_ ? std::make_unique<Lists>(*o.p_) : nullptr;
    return *this;
  }
  CandidateTets& operator=(CandidateTets&&) noexcept = default;
  ~CandidateTets() = default;
  const std::vector<int>& tets() const { return p_ ? p_->tets : empty(); }
  const std::vector<int>& slivers() const { return p_ ? p_->slivers : empty(); }
  Lists& edit() {
    if (!p_) p_ = std::make_unique<Lists>();
    return *p_;
  }

 private:
  static const std::vector<int>& empty() {
    static const std::vector<int> none;
    return none;
  }
  std::unique_ptr<Lists> p_;
};

struct Candidate {
  CellType type;
  std::array<int, 8> v;
  double quality;
  double volume;
  CandidateTets lists;
  const std::vector<int>& tets() const { return lists.tets(); }
  const std::vector<int>& slivers() const { return lists.slivers(); }
};

struct CandidateOptions {
  double min_quality;
  double max_warp_degrees;
};

// Every hexahedron (and prism) whose volume is exactly tiled by tets of the mesh, each found once:
// vertex-based enumeration as in Pellerin, Johnen, Verhetsel & Remacle, pruned by corner quality.
// The hexes come without their tet lists (make_candidate gives them back).
std::vector<Candidate> hex_candidates(const Adjacency& adj, const CandidateOptions& o);
// Prisms made of tets none of which is marked in `used` (empty: all): the hexes chosen first take most of the mesh,
// and a prism on one of their tets could never be chosen — skipping them keeps the candidates few.
std::vector<Candidate> prism_candidates(const Adjacency& adj, const CandidateOptions& o,
                                        const std::vector<char>& used = {});

// Is this labelled cell exactly tiled by tets of the mesh (and of good enough quality)? Fills tets/slivers.
bool make_candidate(const Adjacency& adj, CellType type, const std::array<int, 8>& v, const CandidateOptions& o,
                    Candidate& out);

// The places of a face's vertices in its cell, as bits.
inline unsigned face_places(const LocalFace& f) {
  unsigned m = 0;
  for (int j = 0; j < f.size; ++j) m |= 1u << f.v[j];
  return m;
}

// Two cells that can both be in one conforming mesh: their shared vertices form nothing, a common vertex, a
// common edge, or a common face of the same kind.
bool compatible(const Candidate& a, const Candidate& b);

// Which candidates conflict (share a tet, or touch in a way no conforming mesh allows), asked candidate by
// candidate: the candidates at each vertex are indexed, the pairs are never stored.
class Conflicts {
 public:
  struct Scratch {  // reused between queries: marks and counts per candidate
    std::vector<unsigned> stamp;
    std::vector<int> count;
    unsigned generation = 0;
  };
  explicit Conflicts(const std::vector<Candidate>& candidates);
  std::size_t size() const { return c_.size(); }
  std::size_t vertex_count() const { return off_.size() - 1; }
  const Candidate& operator[](int i) const { return c_[i]; }
  bool conflict(int i, int j) const;
  // Every candidate in conflict with i, ascending.
  void neighbours(int i, Scratch& s, std::vector<int>& out) const {
    neighbours_where(i, s, out, [](int) { return true; });
  }
  // Only the candidates j with keep(j) (tested before the costlier conflict test).
  template <class Keep>
  void neighbours_where(int i, Scratch& s, std::vector<int>& out, Keep keep) const {
    gather(
        i, s, out, [&](int v) { return std::pair(at_.data() + off_[v], at_.data() + off_[v + 1]); }, keep);
  }
  // The core: among the candidates that lists(v) gives at each vertex v of i (a [begin, end) pointer pair).
  // With first_only, it stops at the first conflict found.
  template <class Lists, class Keep>
  void gather(int i, Scratch& s, std::vector<int>& out, Lists lists, Keep keep, bool first_only = false) const;

 private:
  const std::vector<Candidate>& c_;
  std::vector<std::size_t> off_;  // candidates at vertex v: at_[off_[v] .. off_[v+1])
  std::vector<int> at_;
};

template <class Lists, class Keep>
void Conflicts::gather(int i, Scratch& s, std::vector<int>& out, Lists lists, Keep keep, bool first_only) const {
  out.clear();
  if (s.stamp.size() < c_.size()) s.stamp.assign(c_.size(), 0), s.count.assign(c_.size(), 0), s.generation = 0;
  if (++s.generation == 0) std::fill(s.stamp.begin(), s.stamp.end(), 0), s.generation = 1;
  const Candidate& x = c_[i];
  for (int k = 0; k < node_count(x.type); ++k) {
    const auto [begin, end] = lists(x.v[k]);
    for (const int* p = begin; p != end; ++p) {
      const int j = *p;
      if (j == i || !keep(j)) continue;
      if (s.stamp[j] != s.generation) s.stamp[j] = s.generation, s.count[j] = 0;
      // Fewer than two common vertices: nothing can clash. Tested once, at the second.
      if (++s.count[j] == 2 && conflict(i, j)) {
        out.push_back(j);
        if (first_only) return;
      }
    }
  }
  std::sort(out.begin(), out.end());
}

// The conflicts of the candidates asked for lately, in a table by candidate index modulo its size: a selection move
// asks for the same few candidates' conflicts several times (taken out, put in, and back when it is undone). The same
// lists as Conflicts::neighbours; one is valid until the next call.
class RecentNeighbours {
 public:
  explicit RecentNeighbours(const Conflicts& g, std::size_t slots = 1024) : g_(g), key_(slots, -1), list_(slots) {}
  const std::vector<int>& of(int i) {
    const std::size_t slot = static_cast<std::size_t>(i) % key_.size();
    if (key_[slot] != i) g_.neighbours(i, scratch_, list_[slot]), key_[slot] = i;
    return list_[slot];
  }

 private:
  const Conflicts& g_;
  std::vector<int> key_;
  std::vector<std::vector<int>> list_;
  Conflicts::Scratch scratch_;
};

// The chosen candidates at each vertex, kept up to date as the selection changes: a candidate's chosen
// conflicts are then found among a few cells per vertex.
class ChosenAt {
 public:
  explicit ChosenAt(const Conflicts& g) : g_(g), at_(g.vertex_count()) {}
  void add(int i) {
    for (int k = 0; k < node_count(g_[i].type); ++k) at_[g_[i].v[k]].push_back(i);
  }
  void remove(int i) {
    for (int k = 0; k < node_count(g_[i].type); ++k) {
      std::vector<int>& l = at_[g_[i].v[k]];
      l.erase(std::find(l.begin(), l.end(), i));
    }
  }
  // The chosen candidates in conflict with i (with first_only, one at most).
  void conflicts_of(int i, Conflicts::Scratch& s, std::vector<int>& out, bool first_only = false) const {
    g_.gather(
        i, s, out, [&](int v) { return std::pair(at_[v].data(), at_[v].data() + at_[v].size()); },
        [](int) { return true; }, first_only);
  }

 private:
  const Conflicts& g_;
  std::vector<std::vector<int>> at_;
};

// How many chosen candidates (those in `at`) each candidate conflicts with; counted in parallel, each count reading
// the chosen set only, so the same counts on any number of threads.
std::vector<int> chosen_conflict_counts(const Conflicts& g, const ChosenAt& at);

// The whole conflict graph in CSR form (neighbours of i: adj[off[i] .. off[i+1])), for small cases: the exact
// search and the tests.
struct ConflictGraph {
  std::vector<std::size_t> off;
  std::vector<int> adj;
  std::size_t edges() const { return adj.size() / 2; }
};
ConflictGraph conflict_graph(const std::vector<Candidate>& candidates);

// Maximum-weight independent set, greedy by weight (ties by index); `rejected` counts the candidates left out for
// a conflict. Then (1,2)-swaps, at most `passes` sweeps over the chosen ones.
std::vector<char> greedy_select(const Conflicts& g, const std::vector<double>& weight,
                                const std::vector<char>& forbidden, std::size_t* rejected = nullptr);
// `tight` (optional) gets, for the final set, each candidate's count of chosen conflicts.
std::size_t improve_by_swaps(const Conflicts& g, const std::vector<double>& weight, std::vector<char>& chosen,
                             const std::vector<char>& forbidden, int passes, std::vector<int>* tight = nullptr);
// Iterated local search from `chosen` (counts, not weights): `rounds` random perturbations, each kept unless it
// makes the set smaller (src/recombine/iterated_search.cpp). Returns how many were gained. `tight`: the counts of
// chosen conflicts of `chosen` if known (improve_by_swaps's), else empty.
std::size_t improve_by_iterated_search(const Conflicts& g, const std::vector<double>& weight, std::vector<char>& chosen,
                                       const std::vector<char>& forbidden, std::size_t rounds, std::uint64_t seed,
                                       std::vector<int> tight = {});
// Exact maximum-weight independent set by branch and bound, for small graphs (tests measure greedy against it).
std::vector<char> exact_select(const ConflictGraph& g, const std::vector<double>& weight);

using Key3 = std::array<int, 3>;  // a triangle's vertices, sorted
inline Key3 key3(int a, int b, int c) {
  Key3 k{a, b, c};
  std::sort(k.begin(), k.end());
  return k;
}
struct Key3Hash {
  std::size_t operator()(const Key3& k) const {
    std::uint64_t h = static_cast<std::uint64_t>(k[0]) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(k[1]) + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(k[2]) + 0x94D049BB133111EBull + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h);
  }
};
// Lookups only (never iterated), so the order of an unordered map cannot leak into the result.
template <class V>
using FaceMap = std::unordered_map<Key3, V, Key3Hash>;

// Pyramids from leftover tets (leftover_pyramids.cpp), greedily by quality, each tet once, each pyramid above the
// candidates' floor or, where the tets it replaces are worse, above the worst of them. First: two tets whose
// boundary triangles share an edge, lie on one patch, fold by at most the candidates' limit and whose fourth vertices
// are one — a pyramid on that boundary quad, one cell fewer and the same boundary; `boundary` maps input triangles to
// their patch. Returns how many.
std::size_t boundary_pyramids(std::vector<Cell>& cells, const std::vector<Point>& points, const FaceMap<int>& boundary,
                              const RecombineOptions& options);
// Then: four tets around an edge whose other vertices close a ring of four (folded at most the limit), an
// octahedron, made two pyramids on the ring — two cells fewer. Returns how many octahedra.
std::size_t octahedron_pyramids(std::vector<Cell>& cells, const std::vector<Point>& points,
                                const RecombineOptions& options);

// From the chosen cells and the remaining tets, a mesh whose every quad face is shared by two cells, on the
// boundary, or closed by a pyramid made of two tets; cells that cannot be closed are given back as tets.
MixedMesh conform(const Adjacency& adj, const std::vector<Candidate>& candidates, std::vector<char>& chosen,
                  const RecombineOptions& options, RecombineStats& stats);

// The boundary faces of a tet mesh (as match_faces gives them) just inside which a point is covered by more than
// one tet: 0 for a mesh that covers its domain once (src/recombine/covering.cpp).
std::size_t overlapping_boundary_pieces(const TetMesh& tets, const std::vector<CellFace>& boundary);

}  // namespace hexdom::recombination
