// Pyramids from the tets the hexahedra and prisms leave (see internal.hpp). On the boundary: where a hex cannot reach
// it, the boundary triangles still pair into quads (the resampling lays them out for that), and two tets standing on
// such a pair with one apex are a pyramid — a cell fewer, the same faces elsewhere, the boundary kept (a quad being
// two of its triangles). Inside: four tets around an edge whose other vertices make a ring of four are an
// octahedron, two pyramids on that ring — two cells fewer, the same outer faces. Gmsh does neither; both are
// counted apart in the statistics.
#include <algorithm>
#include <initializer_list>
#include <map>

#include "hexdom/quality.hpp"
#include "internal.hpp"

namespace hexdom::recombination {

namespace {

struct BoundaryTriangle {
  std::array<int, 3> v;  // outward
  int cell, patch;
};

// A pyramid replacing tets must be above the candidates' floor or, where the tets are worse than that, above the
// worst of them: the mesh's worst cell never gets worse. --min-quality 1 still makes an all-tet mesh.
double floor_for(const RecombineOptions& o, const std::vector<Point>& points, const std::vector<Cell>& cells,
                 std::initializer_list<int> tets) {
  if (o.min_quality >= 1.0) return 1.0;
  double worst = o.min_quality;
  for (int t : tets) worst = std::min(worst, scaled_jacobian(points, CellType::tet, cells[t].v.data()));
  return worst;
}

// Some tets (sorted; -1 past the last) to be replaced by one or two pyramids, the worse of which has `quality`.
struct Merge {
  double quality;
  std::array<int, 4> tets;
  int pyramids;
  std::array<std::array<int, 5>, 2> pyramid;
};

// The merges best first (ties by their tets), each tet once: the first tets become the pyramids, the others go; the
// cells keep their order. Returns how many merges were made.
std::size_t apply_merges(std::vector<Cell>& cells, std::vector<Merge>& found) {
  std::stable_sort(found.begin(), found.end(), [](const Merge& a, const Merge& b) {
    return a.quality != b.quality ? a.quality > b.quality : a.tets < b.tets;
  });
  std::vector<char> gone(cells.size(), 0), taken(cells.size(), 0);
  std::size_t made = 0;
  for (const Merge& m : found) {
    const auto end = std::find(m.tets.begin(), m.tets.end(), -1);
    if (std::any_of(m.tets.begin(), end, [&](int t) { return taken[t] != 0; })) continue;
    for (auto t = m.tets.begin(); t != end; ++t) taken[*t] = 1;
    for (int k = 0; k < m.pyramids; ++k) {
      Cell& c = cells[m.tets[k]];
      c.type = CellType::pyramid;
      std::copy(m.pyramid[k].begin(), m.pyramid[k].end(), c.v.begin());
    }
    for (auto t = m.tets.begin() + m.pyramids; t != end; ++t) gone[*t] = 1;
    ++made;
  }
  std::size_t w = 0;
  for (std::size_t c = 0; c < cells.size(); ++c)
    if (!gone[c]) cells[w++] = cells[c];
  cells.resize(w);
  return made;
}

}  // namespace

std::size_t boundary_pyramids(std::vector<Cell>& cells, const std::vector<Point>& points, const FaceMap<int>& boundary,
                              const RecombineOptions& o) {
  // The tets' faces on the input boundary, outward as the tet orients them, and which of them meet at an edge.
  const LocalFace* tet_faces = topology(CellType::tet).face.data();
  std::vector<BoundaryTriangle> tri;
  for (int c = 0; c < static_cast<int>(cells.size()); ++c) {
    if (cells[c].type != CellType::tet) continue;
    for (int f = 0; f < 4; ++f) {
      const auto& lf = tet_faces[f];
      const std::array<int, 3> v{cells[c].v[lf.v[0]], cells[c].v[lf.v[1]], cells[c].v[lf.v[2]]};
      const auto it = boundary.find(key3(v[0], v[1], v[2]));
      if (it != boundary.end()) tri.push_back({v, c, it->second});
    }
  }
  std::map<std::array<int, 2>, std::vector<int>> at_edge;
  for (int t = 0; t < static_cast<int>(tri.size()); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = tri[t].v[k], b = tri[t].v[(k + 1) % 3];
      at_edge[{std::min(a, b), std::max(a, b)}].push_back(t);
    }

  // Every pair that makes a good pyramid, then the best first, each tet once.
  std::vector<Merge> found;
  for (const auto& [edge, ts] : at_edge) {
    if (ts.size() != 2) continue;
    const BoundaryTriangle &s = tri[ts[0]], &t = tri[ts[1]];
    if (s.cell == t.cell || s.patch != t.patch || cells[s.cell].region != cells[t.cell].region) continue;
    auto apex_of = [&](const BoundaryTriangle& b) {
      for (int k = 0; k < 4; ++k) {
        const int x = cells[b.cell].v[k];
        if (x != b.v[0] && x != b.v[1] && x != b.v[2]) return x;
      }
      return -1;
    };
    const int apex = apex_of(s);
    if (apex < 0 || apex != apex_of(t)) continue;
    // s = (x, e0, e1) and t = (y, e1, e0), both outward: the outward quad is x, e0, y, e1; the base, seen from the
    // apex inside, turns the other way.
    int i = 0;
    while (s.v[i] == edge[0] || s.v[i] == edge[1]) ++i;
    const int x = s.v[i], e0 = s.v[(i + 1) % 3], e1 = s.v[(i + 2) % 3];
    int j = 0;
    while (t.v[j] == edge[0] || t.v[j] == edge[1]) ++j;
    const int y = t.v[j];
    if (quad_fold_degrees(points, x, e0, y, e1) > o.max_warp_degrees) continue;
    const std::array<int, 5> pyramid{x, e1, y, e0, apex};
    const double q = scaled_jacobian(points, CellType::pyramid, pyramid.data());
    if (!(q > floor_for(o, points, cells, {s.cell, t.cell}))) continue;
    found.push_back({q, {std::min(s.cell, t.cell), std::max(s.cell, t.cell), -1, -1}, 1, {pyramid, {}}});
  }
  return apply_merges(cells, found);
}

std::size_t octahedron_pyramids(std::vector<Cell>& cells, const std::vector<Point>& points, const RecombineOptions& o) {
  std::map<std::array<int, 2>, std::vector<int>> around;  // the tets at each edge
  for (int c = 0; c < static_cast<int>(cells.size()); ++c) {
    if (cells[c].type != CellType::tet) continue;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const int a = cells[c].v[i], b = cells[c].v[j];
        around[{std::min(a, b), std::max(a, b)}].push_back(c);
      }
  }
  std::vector<Merge> found;
  for (const auto& [edge, ts] : around) {
    // Four tets of one region: the pyramids cross the faces between them.
    if (ts.size() != 4 ||
        std::any_of(ts.begin(), ts.end(), [&](int t) { return cells[t].region != cells[ts[0]].region; }))
      continue;
    // The other two vertices of each tet; walked into a ring, which must close over the four (then no other cell
    // holds the edge, and the four fill the octahedron).
    std::array<std::array<int, 2>, 4> far;
    for (int k = 0; k < 4; ++k) {
      int n = 0;
      for (int i = 0; i < 4; ++i) {
        const int x = cells[ts[k]].v[i];
        if (x != edge[0] && x != edge[1]) far[k][n++] = x;
      }
    }
    std::array<int, 4> ring{far[0][0], far[0][1], -1, -1};
    std::array<char, 4> used{1, 0, 0, 0};
    bool closed = true;
    for (int r = 2; r < 4 && closed; ++r) {
      closed = false;
      for (int k = 0; k < 4 && !closed; ++k)
        if (!used[k] && (far[k][0] == ring[r - 1] || far[k][1] == ring[r - 1])) {
          ring[r] = far[k][0] == ring[r - 1] ? far[k][1] : far[k][0];
          used[k] = 1;
          closed = true;
        }
    }
    if (!closed) continue;
    int last = 0;
    while (used[last]) ++last;
    if (!((far[last][0] == ring[3] && far[last][1] == ring[0]) || (far[last][1] == ring[3] && far[last][0] == ring[0])))
      continue;
    if (ring[0] == ring[2] || ring[1] == ring[3] ||
        quad_fold_degrees(points, ring[0], ring[1], ring[2], ring[3]) > o.max_warp_degrees)
      continue;
    // One apex on each side of the ring: each pyramid's base turns the way that makes it positive.
    std::array<int, 5> p{ring[0], ring[1], ring[2], ring[3], edge[0]}, q{ring[0], ring[3], ring[2], ring[1], edge[1]};
    if (scaled_jacobian(points, CellType::pyramid, p.data()) < 0) {
      std::swap(p[1], p[3]);
      std::swap(q[1], q[3]);
    }
    const double worst = std::min(scaled_jacobian(points, CellType::pyramid, p.data()),
                                  scaled_jacobian(points, CellType::pyramid, q.data()));
    if (!(worst > floor_for(o, points, cells, {ts[0], ts[1], ts[2], ts[3]}))) continue;
    found.push_back({worst, {ts[0], ts[1], ts[2], ts[3]}, 2, {p, q}});  // ts ascending: cells visited in order
  }
  return apply_merges(cells, found);
}

}  // namespace hexdom::recombination
