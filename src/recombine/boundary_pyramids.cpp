// Pyramids on boundary quads made of two leftover tets (see internal.hpp): where a hex cannot reach the boundary, the
// boundary triangles still pair into quads (the resampling lays them out for that), and two tets standing on such a
// pair with one apex are a pyramid — a cell fewer, the same faces elsewhere, the boundary kept (a quad being two of
// its triangles). Gmsh does not do this; counted apart in the statistics.
#include <algorithm>
#include <map>
#include <tuple>

#include "hexdom/quality.hpp"
#include "internal.hpp"

namespace hexdom::recombination {

namespace {

struct BoundaryTriangle {
  std::array<int, 3> v;  // outward
  int cell, patch;
};

double fold_degrees(const std::vector<Point>& p, const std::array<int, 4>& q) {
  auto angle = [&](int a, int b, int c, int d) {
    const Vec3 n1 = cross(p[q[b]] - p[q[a]], p[q[c]] - p[q[a]]), n2 = cross(p[q[c]] - p[q[a]], p[q[d]] - p[q[a]]);
    const double l = norm(n1) * norm(n2);
    return l > 0 ? std::acos(std::clamp(dot(n1, n2) / l, -1.0, 1.0)) * 180.0 / 3.14159265358979323846 : 180.0;
  };
  return std::max(angle(0, 1, 2, 3), angle(1, 2, 3, 0));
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
  std::vector<std::tuple<double, int, int, std::array<int, 5>>> found;  // quality, the two cells, the pyramid
  for (const auto& [edge, ts] : at_edge) {
    if (ts.size() != 2) continue;
    const BoundaryTriangle &s = tri[ts[0]], &t = tri[ts[1]];
    if (s.cell == t.cell || s.patch != t.patch) continue;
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
    if (fold_degrees(points, {x, e0, y, e1}) > o.max_warp_degrees) continue;
    const std::array<int, 5> pyramid{x, e1, y, e0, apex};
    const double q = scaled_jacobian(points, CellType::pyramid, pyramid.data());
    if (!(q > o.min_quality)) continue;  // strictly: --min-quality 1 makes an all-tet mesh, ideal pyramids too
    found.emplace_back(q, std::min(s.cell, t.cell), std::max(s.cell, t.cell), pyramid);
  }
  std::stable_sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
    return std::get<0>(a) != std::get<0>(b) ? std::get<0>(a) > std::get<0>(b)
                                            : std::tie(std::get<1>(a), std::get<2>(a)) < std::tie(std::get<1>(b), std::get<2>(b));
  });
  std::vector<char> gone(cells.size(), 0), taken(cells.size(), 0);
  std::size_t made = 0;
  for (const auto& [q, a, b, pyramid] : found) {
    if (taken[a] || taken[b]) continue;
    taken[a] = taken[b] = 1;
    Cell& c = cells[a];
    c.type = CellType::pyramid;
    std::copy(pyramid.begin(), pyramid.end(), c.v.begin());
    gone[b] = 1;
    ++made;
  }
  if (made) {
    std::size_t w = 0;
    for (std::size_t c = 0; c < cells.size(); ++c)
      if (!gone[c]) cells[w++] = cells[c];
    cells.resize(w);
  }
  return made;
}

}  // namespace hexdom::recombination
