// Conformity: every quad face of a chosen cell is shared with another quad, lies on the boundary, or is closed.
// Closing, in order of preference: the two tets behind the quad share their fourth vertex (they are a pyramid);
// or the tets behind a group of open quads form a cavity that one of its own vertices, or else a new point at its
// centre, turns into pyramids (on the quads) and tets (on the other faces), growing the cavity a few tets where the
// centre does not see a face (src/recombine/closer.cpp); TetGen on the cavity last.
// A chosen cell with a face that cannot be closed is given back as tets, and the closing runs again where that
// changed something: the closings of the quads of the cells given back are undone, the others kept.
#include <algorithm>
#include <functional>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>

#include <tbb/parallel_sort.h>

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

// One group's closing: the cells it made, the tets it took and the candidates whose quads it closed (sorted).
struct Closing {
  enum class Kind { pyramid, star, remesh } kind;
  std::vector<Cell> cells;
  std::vector<int> tets, owners;
  bool on_a_vertex = false;
  std::size_t points = 0;  // the points a remeshing added
};

struct Layout {
  std::vector<Point> points;  // the input's, plus star centres (those of undone closings removed at the end)
  std::vector<Cell> cells;    // the chosen cells, then the closings' cells, then the free tets
  std::vector<Closing> closings;
  std::vector<int> drop;
  std::size_t hanging = 0, slivers = 0;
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
      for (int t : cand[i].tets()) free_tet[t] = 0;
  for (std::size_t i = 0; i < cand.size(); ++i)
    if (chosen[i])
      for (int t : cand[i].slivers())
        if (free_tet[t]) free_tet[t] = 0, sliver[t] = 1, ++slivers;
  return slivers;
}

// Groups the open quads whose tets touch, and closes each group: a pyramid, a star, TetGen on the cavity; a group
// that stays open gives back its worst cell. The tets a quad needs are the two behind it and the fan around its
// diagonal between them (a star on a vertex of that fan is the usual closing): two quads that need one tet are
// closed together (apart, the first one closed would take the tet the other needs).
std::vector<Closing> close_groups(Closer& closer, const std::vector<OpenQuad>& open, const std::vector<Candidate>& cand,
                                  std::vector<int>& drop) {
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
  std::vector<Closing> closings;
  std::vector<char> dropped(cand.size(), 0);
  for (auto& [root, group_quads] : groups) {
    // A quad an earlier star reached is closed already.
    std::vector<const OpenQuad*> quads;
    for (const OpenQuad* q : group_quads)
      if (!closer.is_closed(q)) quads.push_back(q);
    if (quads.empty()) continue;
    Closing c;
    const std::size_t taken_before = closer.taken().size(), vertex_stars_before = closer.vertex_stars();
    const std::size_t points_before = closer.points().size();
    std::vector<const OpenQuad*> grown = quads;
    bool closed = false;
    const bool found = std::all_of(quads.begin(), quads.end(), [](const OpenQuad* q) { return q->tet[0] >= 0; });
    if (found && quads.size() == 1) closed = closer.pyramid(*quads[0], c.cells), c.kind = Closing::Kind::pyramid;
    if (found && !closed) closed = closer.star(grown, c.cells), c.kind = Closing::Kind::star;
    if (found && !closed) {
      grown = quads;
      closed = closer.remesh(grown, c.cells), c.kind = Closing::Kind::remesh;
      c.points = closer.points().size() - points_before;
    }
    if (closed) {
      c.tets.assign(closer.taken().begin() + static_cast<std::ptrdiff_t>(taken_before), closer.taken().end());
      for (const OpenQuad* q : grown) c.owners.push_back(q->owner);
      std::sort(c.owners.begin(), c.owners.end());
      c.owners.erase(std::unique(c.owners.begin(), c.owners.end()), c.owners.end());
      c.on_a_vertex = closer.vertex_stars() > vertex_stars_before;
      closings.push_back(std::move(c));
      continue;
    }
    // Not closed: give back its prisms (their quads are open too, and they count for no hexahedron; on Gmsh's
    // tets of the paper's case 26.3 -> 28.3 % of the volume in hexes), or else its worst hex only (often a skewed
    // one grown into a hole), and try again: the good cells around a hole usually survive. All the prisms at once:
    // one at a time took a fifth more of the recombination's time for the same cells.
    bool prisms = false;
    for (const OpenQuad* q : quads)
      if (cand[q->owner].type != CellType::hex) {
        prisms = true;
        if (!dropped[q->owner]) dropped[q->owner] = 1, drop.push_back(q->owner);
      }
    if (prisms) continue;
    const OpenQuad* worst = *std::min_element(quads.begin(), quads.end(), [&](const OpenQuad* a, const OpenQuad* b) {
      return std::make_pair(cand[a->owner].quality, a->owner) < std::make_pair(cand[b->owner].quality, b->owner);
    });
    if (!dropped[worst->owner]) dropped[worst->owner] = 1, drop.push_back(worst->owner);
  }
  return closings;
}

// The open quads of the chosen cells among `cells` (the first `chosen_count`, then the closings' cells; the free tets,
// which have no quad, left out): quads with no cell on the other side and not on the boundary, with the two tets behind
// each when found.
std::vector<OpenQuad> open_quads(const std::vector<Cell>& cells, std::size_t chosen_count,
                                 const std::vector<int>& source, const FaceMap<int>& boundary, const Closer& closer) {
  // The cells' quads (a quad is matched by a quad only) sorted by their vertices, then by cell as collect_faces
  // sorts them; a quad's vertices in order are found again from its cell and face. 24 bytes a quad instead of
  // collect_faces' 40: this list is at the recombination's peak, beside the candidates.
  struct Quad {
    std::array<int, 4> key;
    int cell, face;
  };
  std::size_t count = 0;
  for (const Cell& c : cells)
    for (int f = 0; f < topology(c.type).faces; ++f) count += topology(c.type).face[f].size == 4;
  std::vector<Quad> quads;
  quads.reserve(count);
  for (int c = 0; c < static_cast<int>(cells.size()); ++c) {
    const CellTopology& t = topology(cells[c].type);
    for (int f = 0; f < t.faces; ++f)
      if (t.face[f].size == 4) {
        const int v[4] = {cells[c].v[t.face[f].v[0]], cells[c].v[t.face[f].v[1]], cells[c].v[t.face[f].v[2]],
                          cells[c].v[t.face[f].v[3]]};
        quads.push_back({face_key(v, 4), c, f});
      }
  }
  tbb::parallel_sort(quads.begin(), quads.end(),
                     [](const Quad& a, const Quad& b) { return a.key != b.key ? a.key < b.key : a.cell < b.cell; });
  std::vector<OpenQuad> open;
  for (std::size_t i = 0; i < quads.size();) {
    std::size_t j = i + 1;
    while (j < quads.size() && quads[j].key == quads[i].key) ++j;
    const Quad& f = quads[i];
    if (j - i == 1 && f.cell < static_cast<int>(chosen_count)) {
      const LocalFace& lf = topology(cells[f.cell].type).face[f.face];
      const std::array<int, 4> v{cells[f.cell].v[lf.v[0]], cells[f.cell].v[lf.v[1]], cells[f.cell].v[lf.v[2]],
                                 cells[f.cell].v[lf.v[3]]};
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
  return open;
}

void append_free_tets(const TetMesh& m, const std::vector<char>& free_tet, std::vector<Cell>& cells) {
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    if (free_tet[t]) {
      Cell c;
      std::copy(m.tets[t].begin(), m.tets[t].end(), c.v.begin());
      c.region = m.region_of(t);
      cells.push_back(c);
    }
}

// One round: the chosen cells, the closings kept from earlier rounds (L.closings), the other tets free; the quads
// still open closed, the new closings added to L.closings, the cells that could not be closed in L.drop.
void lay_out(const Adjacency& adj, const std::vector<Candidate>& cand, const std::vector<char>& chosen,
             const FaceMap<int>& boundary, bool close, double closing_quality, Layout& L) {
  const TetMesh& m = adj.mesh();
  std::vector<char> free_tet, sliver;
  L.slivers = take_chosen_tets(cand, chosen, m.tets.size(), free_tet, sliver);
  for (const Closing& c : L.closings)
    for (int t : c.tets) free_tet[t] = 0;

  // Sized before it is filled: grown by doubling, the largest vector of the closing held two buffers at once.
  std::size_t closing_cells = 0;
  for (const Closing& c : L.closings) closing_cells += c.cells.size();
  std::vector<Cell> cells;
  std::vector<int> source;
  cells.reserve(static_cast<std::size_t>(std::count(chosen.begin(), chosen.end(), 1)) + closing_cells);
  for (std::size_t i = 0; i < cand.size(); ++i)
    if (chosen[i]) {
      Cell c;
      c.type = cand[i].type;
      c.v = cand[i].v;
      c.region = m.region_of(static_cast<std::size_t>(cand[i].tets().front()));
      cells.push_back(c);
      source.push_back(static_cast<int>(i));
    }
  const std::size_t chosen_count = cells.size();
  for (const Closing& c : L.closings) cells.insert(cells.end(), c.cells.begin(), c.cells.end());

  // Its map of the free tets' faces is built for each round: over every tet it would hold the whole mesh's faces
  // (at a million cells 0.5 GB more at the peak), where the free tets are a few.
  Closer closer(m, free_tet, L.points, closing_quality);
  const std::vector<OpenQuad> open = open_quads(cells, chosen_count, source, boundary, closer);
  L.hanging = open.size();
  L.drop.clear();
  if (close && !open.empty()) {
    closer.set_open_quads(open);
    std::vector<Closing> fresh = close_groups(closer, open, cand, L.drop);
    std::move(fresh.begin(), fresh.end(), std::back_inserter(L.closings));
    L.hanging = 0;
  }
  cells.resize(chosen_count);
  closing_cells = 0;
  for (const Closing& c : L.closings) closing_cells += c.cells.size();
  cells.reserve(chosen_count + closing_cells +
                static_cast<std::size_t>(std::count(free_tet.begin(), free_tet.end(), 1)));
  for (const Closing& c : L.closings) cells.insert(cells.end(), c.cells.begin(), c.cells.end());
  append_free_tets(m, free_tet, cells);
  L.cells = std::move(cells);
}

// The closings that closed a quad of a cell given back are undone (their tets free again): the quads they closed
// that remain are open again, with the quads that faced the cells given back.
void undo_closings_of(const std::vector<int>& drop, std::vector<Closing>& closings) {
  std::vector<int> dropped = drop;
  std::sort(dropped.begin(), dropped.end());
  auto touches = [&](const Closing& c) {
    for (int o : c.owners)
      if (std::binary_search(dropped.begin(), dropped.end(), o)) return true;
    return false;
  };
  closings.erase(std::remove_if(closings.begin(), closings.end(), touches), closings.end());
}

// The points past the input's that no cell uses (the centres of undone closings) removed, the cells renumbered.
void drop_unused_points(std::size_t input_points, std::vector<Point>& points, std::vector<Cell>& cells) {
  std::vector<char> used(points.size(), 0);
  for (const Cell& c : cells)
    for (int j = 0; j < node_count(c.type); ++j) used[c.v[j]] = 1;
  std::vector<int> index(points.size(), -1);
  for (std::size_t p = 0; p < input_points; ++p) index[p] = static_cast<int>(p);
  int next = static_cast<int>(input_points);
  for (std::size_t p = input_points; p < points.size(); ++p)
    if (used[p]) {
      index[p] = next;
      points[next++] = points[p];
    }
  points.resize(static_cast<std::size_t>(next));
  for (Cell& c : cells)
    for (int j = 0; j < node_count(c.type); ++j) c.v[j] = index[c.v[j]];
}

// The result's boundary: the cells' faces on the input boundary (a triangle that is one of its triangles, a quad
// two of them along either diagonal), with the patch of its first triangle, ordered by their sorted vertices as
// match_faces orders its one-cell faces. Found from the boundary's vertices instead of matching every face of every
// cell: that list was the recombination's largest beside the candidates.
std::vector<BoundaryFace> boundary_faces(const TetMesh& m, const std::vector<Cell>& cells,
                                         const FaceMap<int>& boundary) {
  std::vector<char> on_boundary(m.points.size(), 0);
  for (const auto& t : m.boundary)
    for (int v : t) on_boundary[v] = 1;
  std::vector<CellFace> faces;
  for (int c = 0; c < static_cast<int>(cells.size()); ++c) {
    const CellTopology& t = topology(cells[c].type);
    for (int f = 0; f < t.faces; ++f) {
      CellFace face{{-1, -1, -1, -1}, {-1, -1, -1, -1}, c, static_cast<std::uint8_t>(t.face[f].size)};
      bool all_on_boundary = true;
      for (int k = 0; k < face.size; ++k) {
        face.nodes[k] = cells[c].v[t.face[f].v[k]];
        // Points past the input's are closing centres, never on the boundary.
        all_on_boundary =
            all_on_boundary && face.nodes[k] < static_cast<int>(on_boundary.size()) && on_boundary[face.nodes[k]];
      }
      if (!all_on_boundary) continue;
      const auto& v = face.nodes;
      const bool on = face.size == 3
                          ? boundary.count(key3(v[0], v[1], v[2])) > 0
                          : (boundary.count(key3(v[0], v[1], v[2])) && boundary.count(key3(v[0], v[2], v[3]))) ||
                                (boundary.count(key3(v[0], v[1], v[3])) && boundary.count(key3(v[1], v[2], v[3])));
      if (!on) continue;
      face.key = face_key(face.nodes.data(), face.size);
      faces.push_back(face);
    }
  }
  std::sort(faces.begin(), faces.end(),
            [](const CellFace& a, const CellFace& b) { return a.key != b.key ? a.key < b.key : a.cell < b.cell; });
  std::vector<BoundaryFace> out;
  out.reserve(faces.size());
  for (const CellFace& f : faces) {
    BoundaryFace b;
    b.size = f.size;
    std::copy(f.nodes.begin(), f.nodes.end(), b.v.begin());
    auto it = boundary.find(key3(f.nodes[0], f.nodes[1], f.nodes[2]));
    if (it == boundary.end() && f.size == 4) it = boundary.find(key3(f.nodes[0], f.nodes[1], f.nodes[3]));
    b.patch = it == boundary.end() ? 0 : it->second;
    out.push_back(b);
  }
  return out;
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
  // With room for the closings' centres (a few per cent of the points): a copy grown by doubling held twice the
  // mesh's points for one new centre.
  L.points.reserve(m.points.size() + m.points.size() / 8 + 64);
  L.points = m.points;
  for (;;) {
    lay_out(adj, cand, chosen, boundary, conforming, options.closing_quality, L);
    if (!conforming || L.drop.empty()) break;
    for (int i : L.drop) chosen[i] = 0;
    stats.dropped_for_conformity += L.drop.size();
    undo_closings_of(L.drop, L.closings);
  }
  drop_unused_points(m.points.size(), L.points, L.cells);
  stats.hanging_quads = L.hanging;
  for (const Closing& c : L.closings) {
    stats.closing_pyramids += c.kind == Closing::Kind::pyramid;
    stats.closing_stars += c.kind == Closing::Kind::star;
    stats.closing_vertex_stars += c.on_a_vertex;
    stats.remeshed_cavities += c.kind == Closing::Kind::remesh;
    stats.remesh_points += c.points;
  }
  stats.slivers_absorbed = L.slivers;
  if (options.level == RecombineLevel::hex_prism_pyramid) {
    stats.boundary_pyramids = boundary_pyramids(L.cells, L.points, boundary, options);
    stats.octahedron_pyramids = octahedron_pyramids(L.cells, L.points, options);
  }

  MixedMesh out;
  out.points = std::move(L.points);
  out.cells = std::move(L.cells);
  out.boundary = boundary_faces(m, out.cells, boundary);
  for (const Cell& c : out.cells) {
    if (c.type == CellType::hex) ++stats.selected_hexes;
    if (c.type == CellType::prism) ++stats.selected_prisms;
  }
  return out;
}

}  // namespace hexdom::recombination
