// Cells below a quality collapsed away: an edge of the cell, one end merged into the other, the cells on the edge
// (tetrahedra) removed and the others at the merged end given the kept one. A sliver whose four corners are held by
// the surface or by cells no move can open (a tetrahedron on three nearly collinear points of a curve, a tiny one
// between boundary triangles of a scan) goes with its shortest edge; the vertex moves and the flips could not.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/faces.hpp"
#include "core/nearest.hpp"
#include "core/topology.hpp"
#include "hexdom/optimize.hpp"
#include "hexdom/quality.hpp"

namespace hexdom {

namespace {

using FaceKey = std::array<int, 4>;  // face_key's

bool has(const Cell& c, int v) {
  const int n = node_count(c.type);
  return std::find(c.v.begin(), c.v.begin() + n, v) != c.v.begin() + n;
}

Vec3 unit_normal(const std::vector<Point>& p, const BoundaryFace& f) {
  const Vec3 n = f.size == 3 ? cross(p[f.v[1]] - p[f.v[0]], p[f.v[2]] - p[f.v[0]])
                             : cross(p[f.v[2]] - p[f.v[0]], p[f.v[3]] - p[f.v[1]]);
  const double l = norm(n);
  return l > 0 ? (1.0 / l) * n : Vec3{0, 0, 0};
}

class Collapser {
 public:
  Collapser(MixedMesh& mesh, const CollapseLimits& limits)
      : m_(mesh), o_(limits), around_(mesh.points.size()), faces_at_(mesh.points.size()) {
    for (std::size_t i = 0; i < m_.cells.size(); ++i)
      for (int k = 0; k < node_count(m_.cells[i].type); ++k) around_[m_.cells[i].v[k]].push_back(static_cast<int>(i));
    for (std::size_t i = 0; i < m_.boundary.size(); ++i)
      for (int k = 0; k < m_.boundary[i].size; ++k) faces_at_[m_.boundary[i].v[k]].push_back(static_cast<int>(i));
    dead_cell_.assign(m_.cells.size(), 0);
    dead_face_.assign(m_.boundary.size(), 0);
    for (const Cell& c : m_.cells) volume_ += cell_volume(m_, c);
  }

  std::size_t run() {
    std::size_t done = 0;
    for (int pass = 0; pass < 3; ++pass) {
      std::vector<std::pair<double, int>> poor;  // worst first, ties by index: the same order every run
      for (std::size_t i = 0; i < m_.cells.size(); ++i)
        if (!dead_cell_[i])
          if (const double q = scaled_jacobian(m_, m_.cells[i]); q < o_.below)
            poor.emplace_back(q, static_cast<int>(i));
      std::sort(poor.begin(), poor.end());
      std::size_t now = 0;
      for (const auto& [q, i] : poor)
        if (!dead_cell_[i] && scaled_jacobian(m_, m_.cells[i]) < o_.below) now += collapse_an_edge_of(i);
      done += now;
      if (now == 0) break;
    }
    compact();
    return done;
  }

 private:
  // The cell's edges, shortest first, each end merged into the other: the first that passes.
  bool collapse_an_edge_of(int c) {
    const Cell& cell = m_.cells[c];
    const int n = node_count(cell.type);
    std::vector<std::pair<double, std::array<int, 2>>> edges;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        const int a = cell.v[i], b = cell.v[j];
        if (shares_a_cell_edge(a, b)) edges.push_back({norm(m_.points[a] - m_.points[b]), {a, b}});
      }
    std::sort(edges.begin(), edges.end());
    for (const auto& e : edges)
      for (int k = 0; k < 2; ++k)
        if (try_merge(e.second[k], e.second[1 - k])) return true;
    return false;
  }

  // a and b joined by an edge of some cell (not only a diagonal of a quad face or of a hexahedron).
  bool shares_a_cell_edge(int a, int b) const {
    for (int i : around_[a]) {
      const Cell& c = m_.cells[i];
      const CellTopology& t = topology(c.type);
      for (int f = 0; f < t.faces; ++f)
        for (int k = 0; k < t.face[f].size; ++k) {
          const int x = c.v[t.face[f].v[k]], y = c.v[t.face[f].v[(k + 1) % t.face[f].size]];
          if ((x == a && y == b) || (x == b && y == a)) return true;
        }
    }
    return false;
  }

  // b merged into a (b's position gone, a's kept), when every rule holds.
  bool try_merge(int a, int b) {
    if (!may_merge(a, b)) return false;
    const bool b_on_boundary = !faces_at_[b].empty();
    // The cells on the edge go: tetrahedra only (a pyramid, prism or hexahedron on it would lose a corner).
    std::vector<int> gone, changed;
    double worst_before = HUGE_VAL, volume_before = 0;
    for (int i : around_[b]) {
      const Cell& c = m_.cells[i];
      worst_before = std::min(worst_before, scaled_jacobian(m_, c));
      volume_before += cell_volume(m_, c);
      if (!has(c, a)) {
        changed.push_back(i);
        continue;
      }
      if (c.type != CellType::tet) return false;
      gone.push_back(i);
    }
    // The changed cells: positive and better than the worst they replace; hexahedra and prisms above their floor.
    double worst_after = HUGE_VAL, volume_after = 0;
    std::vector<Cell> made;
    for (int i : changed) {
      Cell c = m_.cells[i];
      std::replace(c.v.begin(), c.v.begin() + node_count(c.type), b, a);
      const double q = scaled_jacobian(m_, c);
      if (!(q > worst_before) || !(q > 0)) return false;
      if ((c.type == CellType::hex || c.type == CellType::prism) &&
          q < std::min(o_.min_quality, scaled_jacobian(m_, m_.cells[i])))
        return false;
      if (c.type == CellType::hex && !(hex_jacobian_lower_bound(m_.points, c.v.data()) > 0)) return false;
      if (folds_more(m_.cells[i], c)) return false;
      worst_after = std::min(worst_after, q);
      volume_after += cell_volume(m_, c);
      made.push_back(c);
    }
    if (!(worst_after > worst_before)) return false;
    if (!faces_stay_manifold(a, b, gone, made)) return false;
    if (b_on_boundary && !surface_kept(a, b)) return false;
    const double change = volume_after - volume_before;
    if (std::fabs(volume_change_ + change) > o_.volume_share * std::fabs(volume_)) return false;
    volume_change_ += change;
    apply(a, b, gone, changed, made);
    return true;
  }

  // A quad face of `after` folding past the warp limit, or past its fold in `before` where that already is.
  bool folds_more(const Cell& before, const Cell& after) const {
    const CellTopology& t = topology(after.type);
    for (int f = 0; f < t.faces; ++f) {
      if (t.face[f].size != 4) continue;
      const auto& l = t.face[f].v;
      const double was = quad_fold_degrees(m_.points, before.v[l[0]], before.v[l[1]], before.v[l[2]], before.v[l[3]]);
      const FoldLimit limit(std::max(o_.max_warp_degrees, was));
      if (quad_folds_more_than(m_.points, after.v[l[0]], after.v[l[1]], after.v[l[2]], after.v[l[3]], limit))
        return true;
    }
    return false;
  }

  // Whether b may merge into a. Inside: when its cells are of one solid (the face two solids share would move). On
  // the boundary (with `boundary`): along an edge of boundary triangles only (a quad on it would lose a corner), b's
  // faces of each group within flat_degrees of their mean; inside one group along any such edge, on a curve between
  // two groups along the curve where it runs straight through b (within flat_degrees), so that the curve stays
  // where it was; a corner stays.
  bool may_merge(int a, int b) const {
    for (int i : around_[b])
      if (m_.cells[i].region != m_.cells[around_[b][0]].region) return false;
    if (faces_at_[b].empty()) return true;
    if (!o_.boundary) return false;
    int on_edge = 0;
    std::map<int, Vec3> mean;                // per group: the mean normal of b's faces
    std::map<int, std::set<int>> groups_at;  // per vertex joined to b by a face's edge: the groups of those faces
    for (int f : faces_at_[b]) {
      const BoundaryFace& face = m_.boundary[f];
      const auto end = face.v.begin() + face.size;
      if (std::find(face.v.begin(), end, a) != end) {
        if (face.size == 4) return false;
        ++on_edge;
      }
      mean[face.patch] = mean[face.patch] + unit_normal(m_.points, face);
      const int k = static_cast<int>(std::find(face.v.begin(), end, b) - face.v.begin());
      for (int x : {face.v[(k + 1) % face.size], face.v[(k + face.size - 1) % face.size]})
        groups_at[x].insert(face.patch);
    }
    if (on_edge == 0 || mean.size() > 2) return false;
    const double cos_flat = std::cos(o_.flat_degrees * pi / 180);
    for (int f : faces_at_[b]) {
      const Vec3& m = mean[m_.boundary[f].patch];
      if (!(norm(m) > 0) || dot(unit_normal(m_.points, m_.boundary[f]), (1.0 / norm(m)) * m) < cos_flat) return false;
    }
    if (mean.size() == 1) return true;
    std::vector<int> along;  // the curve's two edges at b
    for (const auto& [x, groups] : groups_at)
      if (groups.size() == 2) along.push_back(x);
    if (along.size() != 2 || (along[0] != a && along[1] != a)) return false;
    const int c = along[0] == a ? along[1] : along[0];
    const Vec3 in = m_.points[b] - m_.points[a], out = m_.points[c] - m_.points[b];
    return norm(in) > 0 && norm(out) > 0 && dot(in, out) >= cos_flat * norm(in) * norm(out);
  }

  // The faces at a after the merge: none in more than two cells, and those in one cell exactly the boundary faces
  // at a and at b, b's given a, less the triangles on the edge (the link condition, counted on the faces).
  bool faces_stay_manifold(int a, int b, const std::vector<int>& gone, const std::vector<Cell>& made) const {
    std::map<FaceKey, int> count;
    auto add = [&](const Cell& c) {
      const CellTopology& t = topology(c.type);
      for (int f = 0; f < t.faces; ++f) {
        std::array<int, 4> v{-1, -1, -1, -1};
        for (int k = 0; k < t.face[f].size; ++k) v[k] = c.v[t.face[f].v[k]];
        if (std::find(v.begin(), v.begin() + t.face[f].size, a) != v.begin() + t.face[f].size)
          ++count[face_key(v.data(), t.face[f].size)];
      }
    };
    for (int i : around_[a])
      if (std::find(gone.begin(), gone.end(), i) == gone.end()) add(m_.cells[i]);
    for (const Cell& c : made) add(c);
    std::set<FaceKey> expected;
    for (int v : {a, b})
      for (int f : faces_at_[v]) {
        BoundaryFace face = m_.boundary[f];
        const auto end = face.v.begin() + face.size;
        if (std::find(face.v.begin(), end, a) != end && std::find(face.v.begin(), end, b) != end) continue;
        std::replace(face.v.begin(), end, b, a);
        expected.insert(face_key(face.v.data(), face.size));
      }
    std::set<FaceKey> single;
    for (const auto& [k, n] : count) {
      if (n > 2) return false;
      if (n == 1) single.insert(k);
    }
    return single == expected;
  }

  // b's boundary faces, given a, face within flat_degrees of where they faced, and b stays within a tenth of the
  // edge's length of them: the surface keeps its shape.
  bool surface_kept(int a, int b) const {
    const Point at_b = m_.points[b];
    double nearest = HUGE_VAL;
    for (int f : faces_at_[b]) {
      BoundaryFace face = m_.boundary[f];
      const auto end = face.v.begin() + face.size;
      if (std::find(face.v.begin(), end, a) != end) continue;  // on the edge: it goes
      const Vec3 before = unit_normal(m_.points, face);
      std::replace(face.v.begin(), end, b, a);
      if (dot(unit_normal(m_.points, face), before) < std::cos(o_.flat_degrees * pi / 180)) return false;
      nearest = std::min(nearest,
                         distance_to_triangle(at_b, m_.points[face.v[0]], m_.points[face.v[1]], m_.points[face.v[2]]));
      if (face.size == 4)
        nearest = std::min(
            nearest, distance_to_triangle(at_b, m_.points[face.v[0]], m_.points[face.v[2]], m_.points[face.v[3]]));
    }
    return nearest <= 0.1 * norm(m_.points[a] - at_b);
  }

  void apply(int a, int b, const std::vector<int>& gone, const std::vector<int>& changed,
             const std::vector<Cell>& made) {
    for (int i : gone) {
      dead_cell_[i] = 1;
      for (int k = 0; k < 4; ++k) {
        auto& list = around_[m_.cells[i].v[k]];
        list.erase(std::remove(list.begin(), list.end(), i), list.end());
      }
    }
    for (std::size_t k = 0; k < changed.size(); ++k) {
      m_.cells[changed[k]] = made[k];
      around_[a].push_back(changed[k]);
    }
    std::sort(around_[a].begin(), around_[a].end());
    around_[b].clear();
    for (int f : std::vector<int>(faces_at_[b])) {
      BoundaryFace& face = m_.boundary[f];
      const auto end = face.v.begin() + face.size;
      if (std::find(face.v.begin(), end, a) == end) {
        std::replace(face.v.begin(), end, b, a);
        faces_at_[a].push_back(f);
        continue;
      }
      dead_face_[f] = 1;
      for (int k = 0; k < face.size; ++k) {
        auto& list = faces_at_[face.v[k]];
        list.erase(std::remove(list.begin(), list.end(), f), list.end());
      }
    }
    std::sort(faces_at_[a].begin(), faces_at_[a].end());
    faces_at_[b].clear();
  }

  void compact() {
    erase_marked(m_.cells, dead_cell_);
    erase_marked(m_.boundary, dead_face_);
  }

  MixedMesh& m_;
  const CollapseLimits& o_;
  std::vector<std::vector<int>> around_;    // cells at each vertex
  std::vector<std::vector<int>> faces_at_;  // boundary faces at each vertex
  std::vector<char> dead_cell_, dead_face_;
  double volume_ = 0, volume_change_ = 0;
};

}  // namespace

std::size_t collapse_slivers(MixedMesh& mesh, const CollapseLimits& limits) { return Collapser(mesh, limits).run(); }

std::vector<int> drop_unused_points(MixedMesh& mesh) {
  std::vector<int> remap(mesh.points.size(), -1);
  for (const Cell& c : mesh.cells)
    for (int k = 0; k < node_count(c.type); ++k) remap[c.v[k]] = 0;
  int next = 0;
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
    if (remap[v] == 0) {
      mesh.points[next] = mesh.points[v];
      remap[v] = next++;
    }
  if (next == static_cast<int>(mesh.points.size())) return remap;
  mesh.points.resize(next);
  for (Cell& c : mesh.cells)
    for (int k = 0; k < node_count(c.type); ++k) c.v[k] = remap[c.v[k]];
  for (BoundaryFace& f : mesh.boundary)
    for (int k = 0; k < f.size; ++k) f.v[k] = remap[f.v[k]];
  return remap;
}

}  // namespace hexdom
