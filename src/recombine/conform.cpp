// Conformity: every quad face of a chosen cell is shared with another quad, lies on the boundary, or is closed.
// Closing, in order of preference: the two tets behind the quad share their fourth vertex (they are a pyramid);
// or the tets behind a group of open quads form a cavity that a new point at its centre turns into pyramids (on
// the quads) and tets (on the other faces), growing the cavity a few tets where the centre does not see a face.
// A chosen cell with a face that cannot be closed is given back as tets, and everything runs again.
#include <algorithm>
#include <map>
#include <functional>
#include <numeric>
#include <set>
#include <unordered_map>

#include "hexdom/error.hpp"
#include "hexdom/faces.hpp"
#include "hexdom/quality.hpp"
#include "hexdom/tetrahedralize.hpp"
#include "hexdom/validate.hpp"
#include "internal.hpp"

namespace hexdom::recombination {

namespace {

constexpr double star_min_quality = 0.02;  // a closing cell below this (or inverted) is not accepted
constexpr int star_growth_rounds = 8;
constexpr std::size_t max_star_quads = 24;
constexpr int remesh_rings = 2;  // a cavity larger than this is not star-shaped in practice

struct OpenQuad {
  std::array<int, 4> v;  // outward from its cell: into the region to close
  int owner;             // candidate index
  std::array<Key3, 2> tri;  // the two tet faces behind it (one diagonal), when found
  std::array<int, 2> tet{-1, -1};
};

struct Layout {
  std::vector<Point> points;  // the input's, plus star centres
  std::vector<Cell> cells;
  std::vector<int> drop;
  std::size_t hanging = 0, pyramids = 0, fans = 0, stars = 0, vertex_stars = 0, remeshed = 0, remesh_points = 0, slivers = 0;
};

class Closer {
 public:
  Closer(const TetMesh& m, std::vector<char>& free_tet, std::vector<Point>& points)
      : m_(m), free_(free_tet), points_(points) {
    by_face_.reserve(2 * m.tets.size());
    for (int t = 0; t < static_cast<int>(m.tets.size()); ++t)
      if (free_[t])
        for (int k = 0; k < 4; ++k) {
          const Tet& x = m.tets[t];
          auto slot = by_face_.try_emplace(key3(x[(k + 1) % 4], x[(k + 2) % 4], x[(k + 3) % 4]), std::array<int, 2>{-1, -1});
          auto& s = slot.first->second;
          (s[0] < 0 ? s[0] : s[1]) = t;
        }
  }

  // The free tet behind a triangle, other than `not_this`.
  int tet_at(const Key3& k, int not_this = -1) const {
    const auto it = by_face_.find(k);
    if (it == by_face_.end()) return -1;
    for (int t : it->second)
      if (t >= 0 && t != not_this && free_[t]) return t;
    return -1;
  }

  // The two tets behind a quad share their fourth vertex: one pyramid.
  bool pyramid(const OpenQuad& q, std::vector<Cell>& out) {
    if (q.tet[0] < 0 || q.tet[1] < 0 || q.tet[0] == q.tet[1] || !free_[q.tet[0]] || !free_[q.tet[1]]) return false;
    const int a0 = apex(q.tet[0], q.tri[0]), a1 = apex(q.tet[1], q.tri[1]);
    if (a0 < 0 || a0 != a1) return false;
    Cell c;
    c.type = CellType::pyramid;
    std::copy(q.v.begin(), q.v.end(), c.v.begin());
    c.v[4] = a0;
    if (scaled_jacobian(points_, CellType::pyramid, c.v.data()) <= star_min_quality) return false;
    free_[q.tet[0]] = free_[q.tet[1]] = 0;
    closed_.insert(&q);
    out.push_back(c);
    return true;
  }

  // The two tets behind a quad, (p, r, s0, x) and (p, r, s1, y) on its diagonal pr, with one tet (p, r, x, y)
  // between them around that diagonal: the three become a pyramid with apex x and the tets (p, s1, x, y),
  // (r, s1, x, y) — the flip of the last two around the new edge s1-x — or the same with apex y, whichever has the
  // better worst cell. The same region, its outer faces unchanged: no new point and no more cells, where a star
  // would add both.
  bool fan_of_three(const OpenQuad& q, std::vector<Cell>& out) {
    const std::array<int, 2> t{q.tet[0], q.tet[1]};
    if (t[0] < 0 || t[1] < 0 || t[0] == t[1] || !free_[t[0]] || !free_[t[1]]) return false;
    int diagonal[2], n = 0, side[2] = {-1, -1};
    for (int v : q.tri[0])
      if (std::find(q.tri[1].begin(), q.tri[1].end(), v) != q.tri[1].end()) {
        if (n < 2) diagonal[n] = v;
        ++n;
      } else {
        side[0] = v;
      }
    for (int v : q.tri[1])
      if (v != diagonal[0] && v != diagonal[1]) side[1] = v;
    if (n != 2 || side[0] < 0 || side[1] < 0) return false;
    const int p = diagonal[0], r = diagonal[1];
    const int apex_of[2] = {apex(t[0], q.tri[0]), apex(t[1], q.tri[1])};
    const int x = apex_of[0], y = apex_of[1];
    if (x < 0 || y < 0 || x == y) return false;
    const int middle = tet_at(key3(p, r, x), t[0]);
    if (middle < 0 || middle == t[1] || apex(middle, key3(p, r, x)) != y) return false;
    if (behind_open_quad_.count(middle)) return false;  // another quad's closing needs it
    std::array<Cell, 3> best{};
    double best_quality = star_min_quality;
    for (int k = 0; k < 2; ++k) {  // apex x (k = 0) or y (k = 1); the other side's tet is flipped with the middle
      const int top = apex_of[k], bottom = apex_of[1 - k], far = side[1 - k];
      // The flip of (p, r, far, bottom) and (p, r, top, bottom) around the edge far-top: valid where that segment
      // crosses the triangle (p, r, bottom) they share.
      if (!segment_crosses(far, top, p, r, bottom)) continue;
      std::array<Cell, 3> cells{};
      cells[0].type = CellType::pyramid;
      std::copy(q.v.begin(), q.v.end(), cells[0].v.begin());
      cells[0].v[4] = top;
      cells[1].v = {p, far, top, bottom, -1, -1, -1, -1};
      cells[2].v = {r, far, top, bottom, -1, -1, -1, -1};
      double worst = scaled_jacobian(points_, CellType::pyramid, cells[0].v.data());
      for (int c = 1; c < 3; ++c) {
        cells[c].type = CellType::tet;
        const Point& a = points_[cells[c].v[0]];
        if (det3(points_[cells[c].v[1]] - a, points_[cells[c].v[2]] - a, points_[cells[c].v[3]] - a) < 0)
          std::swap(cells[c].v[0], cells[c].v[1]);
        worst = std::min(worst, scaled_jacobian(points_, CellType::tet, cells[c].v.data()));
      }
      if (worst > best_quality) best_quality = worst, best = cells;
    }
    if (best_quality <= star_min_quality) return false;
    free_[t[0]] = free_[t[1]] = free_[middle] = 0;
    closed_.insert(&q);
    out.insert(out.end(), best.begin(), best.end());
    return true;
  }

  // A star from a new centre over the cavity made of the tets behind `quads` (grown where needed).
  void set_open_quads(const std::vector<OpenQuad>& open) {
    for (const OpenQuad& q : open)
      if (q.tet[0] >= 0) {
        any_quad_[q.tri[0]] = any_quad_[q.tri[1]] = &q;
        behind_open_quad_.insert(q.tet.begin(), q.tet.end());
      }
  }

  // The last resort, as the cavity is: a pyramid on each quad with a new apex a little inside, and TetGen for
  // the rest of the cavity (its faces kept, interior points allowed). The cavity's surface is validated first, so
  // a pyramid that pokes through a face makes this fail cleanly.
  bool remesh(std::vector<const OpenQuad*>& quads, std::vector<Cell>& out) {
    std::vector<int> cavity;
    std::map<Key3, const OpenQuad*> quad_of;
    auto take = [&](const OpenQuad* q) {
      quad_of[q->tri[0]] = quad_of[q->tri[1]] = q;
      cavity.insert(cavity.end(), q->tet.begin(), q->tet.end());
    };
    for (const OpenQuad* q : quads) take(q);
    for (int ring = 0; ring <= remesh_rings; ++ring) {
      if (ring > 0) {  // one more layer of free tets around the cavity
        const std::vector<int> before = cavity;
        for (int t : before) {
          const Tet& x = m_.tets[t];
          for (int k = 0; k < 4; ++k) {
            const Key3 f = key3(x[(k + 1) % 4], x[(k + 2) % 4], x[(k + 3) % 4]);
            if (quad_of.count(f)) continue;
            const int n = tet_at(f, t);
            if (n >= 0) cavity.push_back(n);
          }
        }
      }
      if (try_remesh(quads, quad_of, cavity, take, out)) return true;
    }
    return false;
  }

  template <class Take>
  bool try_remesh(std::vector<const OpenQuad*>& quads, std::map<Key3, const OpenQuad*>& quad_of,
                  std::vector<int>& cavity, const Take& take, std::vector<Cell>& out) {
    std::map<Key3, std::array<int, 3>> faces;  // one-cavity-tet faces, outward from the cavity
    std::map<Key3, int> count;
    for (bool joined = true; joined;) {
      std::sort(cavity.begin(), cavity.end());
      cavity.erase(std::unique(cavity.begin(), cavity.end()), cavity.end());
      for (int t : cavity)
        if (t < 0 || !free_[t]) return false;
      faces.clear();
      count.clear();
      for (int t : cavity) {
        const Tet& x = m_.tets[t];
        const int f[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
        for (const auto& l : f) {
          const Key3 k = key3(x[l[0]], x[l[1]], x[l[2]]);
          ++count[k];
          faces[k] = {x[l[0]], x[l[1]], x[l[2]]};
        }
      }
      // Another open quad reached by the cavity joins it.
      joined = false;
      for (const auto& [k, n] : count) {
        if (n != 1 || quad_of.count(k)) continue;
        const auto other = any_quad_.find(k);
        if (other == any_quad_.end() || closed_.count(other->second)) continue;
        quads.push_back(other->second);
        take(other->second);
        joined = true;
      }
      if (quads.size() > max_star_quads) return false;
    }
    for (double height : {0.3, 0.15}) {
      Surface cavity_surface;
      std::map<int, int> local;
      std::vector<int> global;
      auto id = [&](int v) {
        const auto [it, fresh] = local.emplace(v, static_cast<int>(global.size()));
        if (fresh) {
          global.push_back(v);
          cavity_surface.points.push_back(points_[v]);
        }
        return it->second;
      };
      std::vector<Cell> pyramids;
      std::vector<char> quad_done(quads.size(), 0);
      bool ok = true;
      for (const auto& [k, f] : faces) {
        if (count[k] != 1) continue;
        const auto qi = quad_of.find(k);
        if (qi == quad_of.end()) {
          cavity_surface.triangles.push_back({id(f[0]), id(f[1]), id(f[2])});
          continue;
        }
        const auto idx = static_cast<std::size_t>(std::find(quads.begin(), quads.end(), qi->second) - quads.begin());
        if (quad_done[idx]) continue;
        quad_done[idx] = 1;
        const auto& v = qi->second->v;
        Point centre{0, 0, 0};
        double edge = 0;
        for (int j = 0; j < 4; ++j) {
          centre = centre + 0.25 * points_[v[j]];
          edge += 0.25 * norm(points_[v[(j + 1) % 4]] - points_[v[j]]);
        }
        Vec3 n = cross(points_[v[2]] - points_[v[0]], points_[v[3]] - points_[v[1]]);
        n = (1.0 / norm(n)) * n;
        const int apex = static_cast<int>(points_.size());
        points_.push_back(centre + (height * edge) * n);
        Cell p;
        p.type = CellType::pyramid;
        std::copy(v.begin(), v.end(), p.v.begin());
        p.v[4] = apex;
        if (scaled_jacobian(points_, CellType::pyramid, p.v.data()) <= star_min_quality) ok = false;
        pyramids.push_back(p);
        // The pyramid's side triangles, outward from the rest of the cavity (= toward the pyramid).
        for (int j = 0; j < 4; ++j) cavity_surface.triangles.push_back({id(v[j]), id(apex), id(v[(j + 1) % 4])});
      }
      for (char done : quad_done) ok = ok && done;
      SurfaceReport report;
      if (ok) report = check_surface(cavity_surface);
      if (ok && report.valid() && report.flipped_triangles == 0) {
        try {
          TetgenOptions o;  // quality refinement on: TetGen may add points inside the cavity, never on its faces
          const TetgenResult r = tetrahedralize(cavity_surface, o);
          bool good = true;
          for (const Tet& t : r.mesh.tets) {
            const int tv[4] = {t[0], t[1], t[2], t[3]};
            good = good && scaled_jacobian(r.mesh.points, CellType::tet, tv) > star_min_quality;
          }
          if (!good) throw Error(ExitCode::meshing_failed, "poor cavity tets");
          // TetGen's points: the cavity's (same coordinates, maybe renumbered), then its own.
          std::map<Point, int> by_position;
          for (std::size_t i = 0; i < global.size(); ++i) by_position[cavity_surface.points[i]] = global[i];
          std::vector<int> to_global(r.mesh.points.size());
          for (std::size_t i = 0; i < r.mesh.points.size(); ++i) {
            const auto it = by_position.find(r.mesh.points[i]);
            if (it != by_position.end()) {
              to_global[i] = it->second;
            } else {
              to_global[i] = static_cast<int>(points_.size());
              points_.push_back(r.mesh.points[i]);
            }
          }
          for (int t : cavity) free_[t] = 0;
          closed_.insert(quads.begin(), quads.end());
          out.insert(out.end(), pyramids.begin(), pyramids.end());
          for (const Tet& t : r.mesh.tets) {
            Cell c;
            for (int j = 0; j < 4; ++j) c.v[j] = to_global[t[j]];
            out.push_back(c);
          }
          return true;
        } catch (const Error&) {
          // TetGen could not mesh this cavity: try a lower apex, a larger cavity, or give the cell back.
        }
      }
      points_.resize(points_.size() - pyramids.size());
    }
    return false;
  }

  // `quads` may grow: an open quad whose triangle the cavity reaches must be closed by the same star.
  bool star(std::vector<const OpenQuad*>& quads, std::vector<Cell>& out) {
    std::vector<int> cavity;
    std::map<Key3, const OpenQuad*> quad_of;
    auto take = [&](const OpenQuad* q) {
      quad_of[q->tri[0]] = quad_of[q->tri[1]] = q;
      for (int t : q->tet)
        if (t >= 0) cavity.push_back(t);
    };
    for (const OpenQuad* q : quads) take(q);
    for (int round = 0; round <= star_growth_rounds; ++round) {
      std::sort(cavity.begin(), cavity.end());
      cavity.erase(std::unique(cavity.begin(), cavity.end()), cavity.end());
      for (int t : cavity)
        if (!free_[t]) return false;
      // Faces of the cavity, oriented into it.
      struct Face {
        int count;
        std::array<int, 3> v;
        int tet;
      };
      std::map<Key3, Face> faces;
      for (int t : cavity) {
        const Tet& x = m_.tets[t];
        const int f[4][3] = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};  // each face reversed: inward
        for (const auto& l : f) {
          auto& e = faces.try_emplace(key3(x[l[0]], x[l[1]], x[l[2]]), Face{0, {}, t}).first->second;
          ++e.count;
          e.v = {x[l[0]], x[l[1]], x[l[2]]};
        }
      }
      // Another open quad reached by the cavity joins it, and the round starts again.
      bool joined = false;
      for (const auto& [k, e] : faces) {
        if (e.count != 1 || quad_of.count(k)) continue;
        const auto other = any_quad_.find(k);
        if (other == any_quad_.end()) continue;
        quads.push_back(other->second);
        take(other->second);
        joined = true;
      }
      if (joined) {
        --round;
        if (quads.size() > max_star_quads) return false;
        continue;
      }
      // The star's cells for a centre: a pyramid on each quad, a tet on each other face; the worst quality tells.
      // The centre is a new point, or one of the cavity's own vertices: then the faces around it need no cell (a
      // quad around it cannot be closed by it).
      const int c = static_cast<int>(points_.size());
      points_.push_back({0, 0, 0});
      auto cone = [&](int apex, std::vector<Cell>* cells, std::vector<int>* grow) {
        double worst = 1.0;
        std::vector<char> quad_done(quads.size(), 0);
        for (const auto& [k, e] : faces) {
          if (e.count != 1) continue;
          const auto qi = quad_of.find(k);
          if (qi == quad_of.end() && std::find(k.begin(), k.end(), apex) != k.end()) continue;
          Cell cell;
          if (qi != quad_of.end()) {
            const auto idx = static_cast<std::size_t>(std::find(quads.begin(), quads.end(), qi->second) - quads.begin());
            if (quad_done[idx]) continue;  // its other triangle made the pyramid already
            quad_done[idx] = 1;
            cell.type = CellType::pyramid;
            std::copy(qi->second->v.begin(), qi->second->v.end(), cell.v.begin());
            cell.v[4] = apex;
          } else {
            cell.type = CellType::tet;
            cell.v = {e.v[0], e.v[1], e.v[2], apex, -1, -1, -1, -1};
          }
          const double q = scaled_jacobian(points_, cell.type, cell.v.data());
          worst = std::min(worst, q);
          if (cells) cells->push_back(cell);
          // Where the centre does not see a face, the cavity may grow across it (a free tet, not a quad).
          if (grow && q <= star_min_quality && qi == quad_of.end()) {
            const int behind = tet_at(k, e.tet);
            if (behind >= 0 && !std::binary_search(cavity.begin(), cavity.end(), behind)) grow->push_back(behind);
          }
        }
        // Every quad must have both its triangles on the cavity's boundary.
        for (char done : quad_done)
          if (!done) worst = -1.0;
        return worst;
      };
      auto build = [&](const Point& centre, std::vector<Cell>* cells, std::vector<int>* grow) {
        points_[c] = centre;
        return cone(c, cells, grow);
      };
      // Centres tried: the mean of the cavity's boundary vertices, then a pattern search that moves it toward the
      // best worst quality (a few dozen evaluations: cavities are small).
      std::vector<int> verts;
      for (const auto& [k, e] : faces)
        if (e.count == 1) verts.insert(verts.end(), k.begin(), k.end());
      std::sort(verts.begin(), verts.end());
      verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
      // First a vertex of the cavity it is star-shaped from, the best if several: fewer cells, and no new point.
      int best_vertex = -1;
      double best_at_vertex = star_min_quality;
      for (int v : verts) {
        const double q = cone(v, nullptr, nullptr);
        if (q > best_at_vertex) best_at_vertex = q, best_vertex = v;
      }
      if (best_vertex >= 0) {
        points_.pop_back();
        std::vector<Cell> cells;
        cone(best_vertex, &cells, nullptr);
        for (int t : cavity) free_[t] = 0;
        closed_.insert(quads.begin(), quads.end());
        out.insert(out.end(), cells.begin(), cells.end());
        ++vertex_stars_;
        return true;
      }
      Point centre{0, 0, 0};
      for (int v : verts) centre = centre + (1.0 / static_cast<double>(verts.size())) * m_.points[v];
      double radius = 0;
      for (int v : verts) radius = std::max(radius, norm(m_.points[v] - centre));
      double best = build(centre, nullptr, nullptr);
      for (double step = 0.25 * radius; step > 0.01 * radius && best <= star_min_quality; step *= 0.5) {
        bool moved = true;
        while (moved && best <= star_min_quality) {
          moved = false;
          for (int axis = 0; axis < 3; ++axis)
            for (double sign : {-1.0, 1.0}) {
              Point trial = centre;
              trial[axis] += sign * step;
              const double q = build(trial, nullptr, nullptr);
              if (q > best) best = q, centre = trial, moved = true;
            }
        }
      }
      std::vector<Cell> cells;
      std::vector<int> grow;
      build(centre, &cells, &grow);
      if (best > star_min_quality) {
        for (int t : cavity) free_[t] = 0;
        closed_.insert(quads.begin(), quads.end());
        out.insert(out.end(), cells.begin(), cells.end());
        return true;
      }
      points_.pop_back();
      if (grow.empty()) return false;
      cavity.insert(cavity.end(), grow.begin(), grow.end());
    }
    return false;
  }

 private:
  // The segment a-b crosses the triangle uvw inside: a and b strictly on either side of its plane, and the line
  // through them strictly inside its three edges.
  bool segment_crosses(int a, int b, int u, int v, int w) const {
    const auto orient = [&](int i, int j, int k, int l) {
      const Point& o = points_[i];
      return det3(points_[j] - o, points_[k] - o, points_[l] - o);
    };
    const double sa = orient(u, v, w, a), sb = orient(u, v, w, b);
    if (!(sa * sb < 0)) return false;
    const double e0 = orient(a, b, u, v), e1 = orient(a, b, v, w), e2 = orient(a, b, w, u);
    return (e0 > 0 && e1 > 0 && e2 > 0) || (e0 < 0 && e1 < 0 && e2 < 0);
  }
  int apex(int t, const Key3& f) const {
    for (int x : m_.tets[t])
      if (x != f[0] && x != f[1] && x != f[2]) return x;
    return -1;
  }
  const TetMesh& m_;
  std::vector<char>& free_;
  std::vector<Point>& points_;
  FaceMap<std::array<int, 2>> by_face_ = {};
  std::map<Key3, const OpenQuad*> any_quad_ = {};
  std::set<const OpenQuad*> closed_ = {};
  std::set<int> behind_open_quad_ = {};

 public:
  std::size_t vertex_stars_ = 0;  // stars centred on a vertex of their cavity

 public:
  bool is_closed(const OpenQuad* q) const { return closed_.count(q) > 0; }
};

Layout lay_out(const Adjacency& adj, const std::vector<Candidate>& cand, const std::vector<char>& chosen,
               const FaceMap<int>& boundary, bool close) {
  const TetMesh& m = adj.mesh();
  Layout L;
  L.points = m.points;
  std::vector<char> free_tet(m.tets.size(), 1), sliver(m.tets.size(), 0);
  for (std::size_t i = 0; i < cand.size(); ++i)
    if (chosen[i])
      for (int t : cand[i].tets) free_tet[t] = 0;
  // Flat tets on a chosen cell's quad face go: the quad then faces what was behind the flat tet.
  for (std::size_t i = 0; i < cand.size(); ++i)
    if (chosen[i])
      for (int t : cand[i].slivers)
        if (free_tet[t]) free_tet[t] = 0, sliver[t] = 1, ++L.slivers;

  std::vector<Cell> cells;
  std::vector<int> source;
  for (std::size_t i = 0; i < cand.size(); ++i)
    if (chosen[i]) {
      Cell c;
      c.type = cand[i].type;
      c.v = cand[i].v;
      cells.push_back(c);
      source.push_back(static_cast<int>(i));
    }
  const std::size_t chosen_count = cells.size();
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    if (free_tet[t]) {
      Cell c;
      std::copy(m.tets[t].begin(), m.tets[t].end(), c.v.begin());
      cells.push_back(c);
    }

  // Quads of chosen cells with no cell on the other side, and not on the boundary.
  Closer closer(m, free_tet, L.points);
  std::vector<OpenQuad> open;
  const std::vector<CellFace> faces = collect_faces(cells);
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j].key == faces[i].key) ++j;
    const CellFace& f = faces[i];
    if (j - i == 1 && f.size == 4 && f.cell < static_cast<int>(chosen_count)) {
      const auto& v = f.nodes;
      const std::array<std::array<Key3, 2>, 2> splits = {{{key3(v[0], v[1], v[2]), key3(v[0], v[2], v[3])},
                                                         {key3(v[0], v[1], v[3]), key3(v[1], v[2], v[3])}}};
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
    // Group the open quads whose tets touch (share a tet or a face), then close each group.
    std::vector<int> group(open.size());
    std::iota(group.begin(), group.end(), 0);
    std::function<int(int)> find = [&](int x) { return group[x] == x ? x : group[x] = find(group[x]); };
    std::map<int, int> first_quad_of_tet;
    for (int i = 0; i < static_cast<int>(open.size()); ++i)
      for (int t : open[i].tet) {
        if (t < 0) continue;
        const auto [it, fresh] = first_quad_of_tet.emplace(t, i);
        if (!fresh) group[find(i)] = find(it->second);
      }
    std::map<int, std::vector<const OpenQuad*>> groups;
    for (int i = 0; i < static_cast<int>(open.size()); ++i) groups[find(i)].push_back(&open[i]);
    std::vector<char> dropped(cand.size(), 0);
    closer.set_open_quads(open);
    for (auto& [root, group_quads] : groups) {
      // A quad an earlier star reached is closed already.
      std::vector<const OpenQuad*> quads;
      for (const OpenQuad* q : group_quads)
        if (!closer.is_closed(q)) quads.push_back(q);
      if (quads.empty()) continue;
      bool closed = false;
      const bool found = std::all_of(quads.begin(), quads.end(), [](const OpenQuad* q) { return q->tet[0] >= 0; });
      if (found && quads.size() == 1) closed = closer.pyramid(*quads[0], L.cells), L.pyramids += closed;
      if (found && quads.size() == 1 && !closed) closed = closer.fan_of_three(*quads[0], L.cells), L.fans += closed;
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
      // Not closed: give back the worst cell of the group only (often a skewed hex grown into a hole), and try
      // again; the good cells around a hole usually survive.
      if (!closed) {
        const OpenQuad* worst = *std::min_element(quads.begin(), quads.end(), [&](const OpenQuad* a, const OpenQuad* b) {
          return std::make_pair(cand[a->owner].quality, a->owner) < std::make_pair(cand[b->owner].quality, b->owner);
        });
        if (!dropped[worst->owner]) dropped[worst->owner] = 1, L.drop.push_back(worst->owner);
      }
    }
    L.hanging = 0;
  }
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    if (free_tet[t]) {
      Cell c;
      std::copy(m.tets[t].begin(), m.tets[t].end(), c.v.begin());
      L.cells.push_back(c);
    }
  L.vertex_stars = closer.vertex_stars_;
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
    L = lay_out(adj, cand, chosen, boundary, conforming);
    if (!conforming || L.drop.empty()) break;
    for (int i : L.drop) chosen[i] = 0;
    stats.dropped_for_conformity += L.drop.size();
  }
  stats.hanging_quads = L.hanging;
  stats.closing_pyramids = L.pyramids;
  stats.closing_fans = L.fans;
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
