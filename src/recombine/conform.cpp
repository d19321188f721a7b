// Conformity: every quad face of a chosen cell is shared with another quad, lies on the boundary, or is closed.
// Closing, in order of preference: the two tets behind the quad share their fourth vertex (they are a pyramid);
// or the tets behind a group of open quads form a cavity that one of its own vertices, or else a new point at its
// centre, turns into pyramids (on the quads) and tets (on the other faces), growing the cavity a few tets where the
// centre does not see a face (src/recombine/closer.cpp); TetGen on the cavity last.
// A chosen cell with a face that cannot be closed is given back as tets, and everything runs again.
#include <algorithm>
#include <functional>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>

#include "closer.hpp"
#include "core/faces.hpp"
#include "core/topology.hpp"
#include "hexdom/error.hpp"
#include "hexdom/quality.hpp"
#include "hexdom/tetrahedralize.hpp"
#include "hexdom/validate.hpp"
#include "internal.hpp"

namespace hexdom::recombination {

namespace {

struct Layout {
  std::vector<Point> points;  // the input's, plus star centres
  std::vector<Cell> cells;
  std::vector<int> drop;
  std::size_t hanging = 0, pyramids = 0, stars = 0, vertex_stars = 0, remeshed = 0, remesh_points = 0, slivers = 0;
};

// The tets the chosen cells take (free_tet 0) and, of those, the flat ones on their quad faces (sliver 1): they go,
// and the quad then faces what was behind the flat tet. Returns how many flat tets went.
std::size_t take_chosen_tets(const std::vector<Candidate>& cand, const std::vector<char>& chosen, std::size_t tets,
                             std::vector<char>& free_tet, std::vector<char>& sliver) {
  free_tet.assign(tets, 1);
  sliver.assign(tets, 0);
  std::size_t slivers = 0;
  for (std::size_t i = 0; i < cand.size(); ++i)
    if (chosen[i])
      for (int t : cand[i].tets) free_tet[t] = 0;
  for (std::size_t i = 0; i < cand.size(); ++i)
    if (chosen[i])
      for (int t : cand[i].slivers)
        if (free_tet[t]) free_tet[t] = 0, sliver[t] = 1, ++slivers;
  return slivers;
}

// Groups the open quads whose tets touch, and closes each group: a pyramid, a star, TetGen on the cavity; a group
// that stays open gives back its worst cell. The tets a quad needs are the two behind it and the fan around its
// diagonal between them (a star on a vertex of that fan is the usual closing): two quads that need one tet are
// closed together (apart, the first one closed would take the tet the other needs).
void close_groups(Closer& closer, const std::vector<OpenQuad>& open, const std::vector<Candidate>& cand, Layout& L) {
  UnionFind group(open.size());
  std::map<int, int> first_quad_of_tet;
  std::vector<int> reach;
  for (int i = 0; i < static_cast<int>(open.size()); ++i) {
    reach.assign(open[i].tet.begin(), open[i].tet.end());
    closer.walk_diagonal_fan(open[i], reach);
    for (int t : reach) {
      if (t < 0) continue;
      const auto [it, fresh] = first_quad_of_tet.emplace(t, i);
      if (!fresh) group.attach(i, it->second);
    }
  }
  std::map<int, std::vector<const OpenQuad*>> groups;
  for (int i = 0; i < static_cast<int>(open.size()); ++i) groups[group.find(i)].push_back(&open[i]);
  std::vector<char> dropped(cand.size(), 0);
  for (auto& [root, group_quads] : groups) {
    // A quad an earlier star reached is closed already.
    std::vector<const OpenQuad*> quads;
    for (const OpenQuad* q : group_quads)
      if (!closer.is_closed(q)) quads.push_back(q);
    if (quads.empty()) continue;
    bool closed = false;
    const bool found = std::all_of(quads.begin(), quads.end(), [](const OpenQuad* q) { return q->tet[0] >= 0; });
    if (found && quads.size() == 1) closed = closer.pyramid(*quads[0], L.cells), L.pyramids += closed;
    if (found && !closed) {
      std::vector<const OpenQuad*> grown = quads;
      closed = closer.star(grown, L.cells);
      L.stars += closed;
    }
    if (found && !closed) {
      std::vector<const OpenQuad*> grown = quads;
      const std::size_t before = L.points.size();
      closed = closer.remesh(grown, L.cells);
      L.remeshed += closed;
      L.remesh_points += L.points.size() - before;
    }
    // Not closed: give back its prisms (their quads are open too, and they count for no hexahedron; on Gmsh's
    // tets of the paper's case 26.3 -> 28.3 % of the volume in hexes), or else its worst hex only (often a skewed
    // one grown into a hole), and try again: the good cells around a hole usually survive. All the prisms at once:
    // one at a time took a fifth more of the recombination's time for the same cells.
    if (!closed) {
      bool prisms = false;
      for (const OpenQuad* q : quads)
        if (cand[q->owner].type != CellType::hex) {
          prisms = true;
          if (!dropped[q->owner]) dropped[q->owner] = 1, L.drop.push_back(q->owner);
        }
      if (prisms) continue;
      const OpenQuad* worst = *std::min_element(quads.begin(), quads.end(), [&](const OpenQuad* a, const OpenQuad* b) {
        return std::make_pair(cand[a->owner].quality, a->owner) < std::make_pair(cand[b->owner].quality, b->owner);
      });
      if (!dropped[worst->owner]) dropped[worst->owner] = 1, L.drop.push_back(worst->owner);
    }
  }
}

Layout lay_out(const Adjacency& adj, const std::vector<Candidate>& cand, const std::vector<char>& chosen,
               const FaceMap<int>& boundary, bool close, double closing_quality) {
  const TetMesh& m = adj.mesh();
  Layout L;
  L.points = m.points;
  std::vector<char> free_tet, sliver;
  L.slivers = take_chosen_tets(cand, chosen, m.tets.size(), free_tet, sliver);

  std::vector<Cell> cells;
  std::vector<int> source;
  for (std::size_t i = 0; i < cand.size(); ++i)
    if (chosen[i]) {
      Cell c;
      c.type = cand[i].type;
      c.v = cand[i].v;
      c.region = m.region_of(static_cast<std::size_t>(cand[i].tets.front()));
      cells.push_back(c);
      source.push_back(static_cast<int>(i));
    }
  const std::size_t chosen_count = cells.size();
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    if (free_tet[t]) {
      Cell c;
      std::copy(m.tets[t].begin(), m.tets[t].end(), c.v.begin());
      c.region = m.region_of(t);
      cells.push_back(c);
    }

  // Quads of chosen cells with no cell on the other side, and not on the boundary.
  Closer closer(m, free_tet, L.points, closing_quality);
  std::vector<OpenQuad> open;
  const std::vector<CellFace> faces = collect_faces(cells);
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j].key == faces[i].key) ++j;
    const CellFace& f = faces[i];
    if (j - i == 1 && f.size == 4 && f.cell < static_cast<int>(chosen_count)) {
      const auto& v = f.nodes;
      const std::array<std::array<Key3, 2>, 2> splits = {
          {{key3(v[0], v[1], v[2]), key3(v[0], v[2], v[3])}, {key3(v[0], v[1], v[3]), key3(v[1], v[2], v[3])}}};
      bool on_boundary = false;
      for (const auto& s : splits) {
        const auto b0 = boundary.find(s[0]), b1 = boundary.find(s[1]);
        on_boundary |= b0 != boundary.end() && b1 != boundary.end() && b0->second == b1->second;
      }
      if (!on_boundary) {
        OpenQuad q{{v[0], v[1], v[2], v[3]}, source[f.cell], splits[0], {-1, -1}};
        for (const auto& s : splits) {
          const int t0 = closer.tet_at(s[0]), t1 = closer.tet_at(s[1]);
          if (t0 >= 0 && t1 >= 0) {
            q.tri = s;
            q.tet = {t0, t1};
            break;
          }
        }
        open.push_back(q);
      }
    }
    i = j;
  }
  L.hanging = open.size();
  L.cells.assign(cells.begin(), cells.begin() + static_cast<std::ptrdiff_t>(chosen_count));
  if (close && !open.empty()) {
    closer.set_open_quads(open);
    close_groups(closer, open, cand, L);
    L.hanging = 0;
  }
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    if (free_tet[t]) {
      Cell c;
      std::copy(m.tets[t].begin(), m.tets[t].end(), c.v.begin());
      c.region = m.region_of(t);
      L.cells.push_back(c);
    }
  L.vertex_stars = closer.vertex_stars();
  return L;
}

}  // namespace

MixedMesh conform(const Adjacency& adj, const std::vector<Candidate>& cand, std::vector<char>& chosen,
                  const RecombineOptions& options, RecombineStats& stats) {
  const TetMesh& m = adj.mesh();
  FaceMap<int> boundary;  // input boundary triangle -> patch
  for (std::size_t f = 0; f < m.boundary.size(); ++f)
    boundary[key3(m.boundary[f][0], m.boundary[f][1], m.boundary[f][2])] =
        f < m.boundary_patch.size() ? m.boundary_patch[f] : 0;

  const bool conforming = options.conformity == Conformity::conforming;
  Layout L;
  for (;;) {
    L = lay_out(adj, cand, chosen, boundary, conforming, options.closing_quality);
    if (!conforming || L.drop.empty()) break;
    for (int i : L.drop) chosen[i] = 0;
    stats.dropped_for_conformity += L.drop.size();
  }
  stats.hanging_quads = L.hanging;
  stats.closing_pyramids = L.pyramids;
  stats.closing_stars = L.stars;
  stats.closing_vertex_stars = L.vertex_stars;
  stats.remeshed_cavities = L.remeshed;
  stats.remesh_points = L.remesh_points;
  stats.slivers_absorbed = L.slivers;
  if (options.level == RecombineLevel::hex_prism_pyramid) {
    stats.boundary_pyramids = boundary_pyramids(L.cells, L.points, boundary, options);
    stats.octahedron_pyramids = octahedron_pyramids(L.cells, L.points, options);
  }

  MixedMesh out;
  out.points = std::move(L.points);
  out.cells = std::move(L.cells);
  // Boundary faces of the result: its one-cell faces on the input boundary (a quad as two of its triangles).
  const FaceMatching fm = match_faces(out.cells);
  for (const CellFace& f : fm.boundary) {
    BoundaryFace b;
    b.size = f.size;
    std::copy(f.nodes.begin(), f.nodes.end(), b.v.begin());
    auto it = boundary.find(key3(f.nodes[0], f.nodes[1], f.nodes[2]));
    if (it == boundary.end() && f.size == 4) it = boundary.find(key3(f.nodes[0], f.nodes[1], f.nodes[3]));
    b.patch = it == boundary.end() ? 0 : it->second;
    out.boundary.push_back(b);
  }
  for (const Cell& c : out.cells) {
    if (c.type == CellType::hex) ++stats.selected_hexes;
    if (c.type == CellType::prism) ++stats.selected_prisms;
  }
  return out;
}

}  // namespace hexdom::recombination
