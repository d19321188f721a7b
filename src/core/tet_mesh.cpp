#include "hexdom/tet_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include "core/topology.hpp"
#include "hexdom/quality.hpp"

namespace hexdom {

void vertex_neighbours(const TetMesh& m, std::vector<int>& offset, std::vector<int>& neighbours) {
  group_by_vertex(
      m.points.size(),
      [&](auto&& emit) {
        for (const Tet& t : m.tets)
          for (int a : t)
            for (int b : t)
              if (a != b) emit(a, b);
      },
      offset, neighbours);
  pack_sorted_unique_runs(neighbours, offset);
}

void append_region(TetMesh& all, const TetMesh& part, int region) {
  std::map<Point, int> at;
  for (std::size_t v = 0; v < all.points.size(); ++v) at.emplace(all.points[v], static_cast<int>(v));
  std::vector<int> id(part.points.size());
  for (std::size_t v = 0; v < part.points.size(); ++v) {
    const auto [it, fresh] = at.emplace(part.points[v], static_cast<int>(all.points.size()));
    if (fresh) all.points.push_back(part.points[v]);
    id[v] = it->second;
  }
  all.region.resize(all.tets.size(), 0);
  for (const Tet& t : part.tets) all.tets.push_back({id[t[0]], id[t[1]], id[t[2]], id[t[3]]});
  all.region.resize(all.tets.size(), region);
  for (std::size_t f = 0; f < part.boundary.size(); ++f) {
    const Triangle& t = part.boundary[f];
    all.boundary.push_back({id[t[0]], id[t[1]], id[t[2]]});
    all.boundary_patch.push_back(f < part.boundary_patch.size() ? part.boundary_patch[f] : 0);
  }
}

MixedMesh to_mixed_mesh(const TetMesh& t) {
  MixedMesh m;
  m.points = t.points;
  m.cells.reserve(t.tets.size());
  for (const Tet& tet : t.tets) {
    Cell c;
    c.type = CellType::tet;
    std::copy(tet.begin(), tet.end(), c.v.begin());
    m.cells.push_back(c);
  }
  m.boundary.reserve(t.boundary.size());
  for (std::size_t f = 0; f < t.boundary.size(); ++f)
    m.boundary.push_back({3,
                          {t.boundary[f][0], t.boundary[f][1], t.boundary[f][2], -1},
                          f < t.boundary_patch.size() ? t.boundary_patch[f] : 0});
  return m;
}

namespace {
std::array<int, 3> sorted(std::array<int, 3> t) {
  std::sort(t.begin(), t.end());
  return t;
}
}  // namespace

std::size_t peel_flat_boundary_tets(TetMesh& m, const std::vector<char>& kept_patch) {
  constexpr int face[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};  // outward for a positive tet
  std::size_t peeled = 0;
  for (;;) {  // a peel can lay another flat tet bare
    std::vector<std::size_t> flat;
    for (std::size_t t = 0; t < m.tets.size(); ++t) {
      const Tet& q = m.tets[t];
      const Point& a = m.points[q[0]];
      const double volume = det3(m.points[q[1]] - a, m.points[q[2]] - a, m.points[q[3]] - a) / 6;
      if (zero_volume(m.points, CellType::tet, q.data(), volume)) flat.push_back(t);
    }
    if (flat.empty()) return peeled;
    std::map<std::array<int, 3>, std::size_t> on_boundary;
    for (std::size_t f = 0; f < m.boundary.size(); ++f) on_boundary.emplace(sorted(m.boundary[f]), f);
    auto kept = [&](std::size_t f) {
      const int p = f < m.boundary_patch.size() ? m.boundary_patch[f] : 0;
      return p >= 0 && static_cast<std::size_t>(p) < kept_patch.size() && kept_patch[p];
    };
    // Candidates: two faces on the boundary, not shared with another candidate. Their inner faces become boundary,
    // oriented as seen from outside the tet on their other side (a flat tet's own orientation says nothing).
    std::vector<char> candidate(m.tets.size(), 0), face_used(m.boundary.size(), 0);
    std::map<std::array<int, 3>, Triangle> outward;
    std::vector<std::size_t> candidates;
    for (std::size_t t : flat) {
      const Tet& q = m.tets[t];
      std::vector<std::size_t> mine;
      for (const auto& f : face) {
        const auto it = on_boundary.find(sorted({q[f[0]], q[f[1]], q[f[2]]}));
        if (it != on_boundary.end()) mine.push_back(it->second);
      }
      if (mine.size() != 2 || face_used[mine[0]] || face_used[mine[1]] || kept(mine[0]) || kept(mine[1])) continue;
      face_used[mine[0]] = face_used[mine[1]] = 1;
      candidate[t] = 1;
      candidates.push_back(t);
      for (const auto& f : face) {
        const auto key = sorted({q[f[0]], q[f[1]], q[f[2]]});
        if (!on_boundary.count(key)) outward.emplace(key, Triangle{-1, -1, -1});
      }
    }
    if (candidates.empty()) return peeled;
    for (std::size_t t = 0; t < m.tets.size(); ++t) {
      if (candidate[t]) continue;
      const Tet& q = m.tets[t];
      for (const auto& f : face) {
        const auto it = outward.find(sorted({q[f[0]], q[f[1]], q[f[2]]}));
        if (it != outward.end()) it->second = {q[f[0]], q[f[1]], q[f[2]]};
      }
    }
    std::vector<char> drop_tet(m.tets.size(), 0), drop_face(m.boundary.size(), 0);
    std::vector<Triangle> added;
    std::vector<int> added_patch;
    for (std::size_t t : candidates) {
      const Tet& q = m.tets[t];
      std::vector<Triangle> inner;
      int patch = 0;
      bool ok = true;
      for (const auto& f : face) {
        const auto key = sorted({q[f[0]], q[f[1]], q[f[2]]});
        const auto b = on_boundary.find(key);
        if (b != on_boundary.end()) {
          if (b->second < m.boundary_patch.size()) patch = m.boundary_patch[b->second];
          continue;
        }
        const Triangle& o = outward.at(key);
        ok &= o[0] >= 0;  // its other side is another candidate: leave both
        inner.push_back(o);
      }
      if (!ok) continue;
      drop_tet[t] = 1;
      for (const auto& f : face) {
        const auto b = on_boundary.find(sorted({q[f[0]], q[f[1]], q[f[2]]}));
        if (b != on_boundary.end()) drop_face[b->second] = 1;
      }
      for (const Triangle& o : inner) added.push_back(o), added_patch.push_back(patch);
    }
    std::vector<Triangle> boundary;
    std::vector<int> patch;
    for (std::size_t f = 0; f < m.boundary.size(); ++f)
      if (!drop_face[f]) {
        boundary.push_back(m.boundary[f]);
        patch.push_back(f < m.boundary_patch.size() ? m.boundary_patch[f] : 0);
      }
    boundary.insert(boundary.end(), added.begin(), added.end());
    patch.insert(patch.end(), added_patch.begin(), added_patch.end());
    std::vector<Tet> tets;
    for (std::size_t t = 0; t < m.tets.size(); ++t)
      if (!drop_tet[t]) tets.push_back(m.tets[t]);
    const std::size_t before = m.tets.size();
    m.tets = std::move(tets);
    m.boundary = std::move(boundary);
    m.boundary_patch = std::move(patch);
    peeled += before - m.tets.size();
    if (before == m.tets.size()) return peeled;
  }
}

}  // namespace hexdom
