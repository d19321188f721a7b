#include "closer.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>

#include "hexdom/error.hpp"
#include "hexdom/quality.hpp"
#include "hexdom/tetrahedralize.hpp"
#include "hexdom/validate.hpp"

namespace hexdom::recombination {

Closer::Closer(const TetMesh& m, std::vector<char>& free_tet, std::vector<Point>& points, double closing_quality)
    : m_(m), free_(free_tet), points_(points), closing_quality_(closing_quality) {
  // Sized for the free tets (a tet's four faces, most shared by two), not the whole mesh: at a million cells the
  // chosen cells hold most tets.
  by_face_.reserve(2 * static_cast<std::size_t>(std::count(free_tet.begin(), free_tet.end(), 1)));
  for (int t = 0; t < static_cast<int>(m.tets.size()); ++t)
    if (free_[t])
      for (int k = 0; k < 4; ++k) {
        const Tet& x = m.tets[t];
        auto slot =
            by_face_.try_emplace(key3(x[(k + 1) % 4], x[(k + 2) % 4], x[(k + 3) % 4]), std::array<int, 2>{-1, -1});
        auto& s = slot.first->second;
        (s[0] < 0 ? s[0] : s[1]) = t;
      }
}

void Closer::set_open_quads(const std::vector<OpenQuad>& open) {
  for (const OpenQuad& q : open)
    if (q.tet[0] >= 0) {
      any_quad_[q.tri[0]] = any_quad_[q.tri[1]] = &q;
      behind_open_quad_.insert(q.tet.begin(), q.tet.end());
    }
}

double Closer::closing_floor(const std::vector<int>& tets) const {
  double worst = closing_quality_;
  for (int t : tets) {
    const int v[4] = {m_.tets[t][0], m_.tets[t][1], m_.tets[t][2], m_.tets[t][3]};
    worst = std::min(worst, scaled_jacobian(points_, CellType::tet, v));
  }
  return std::max(worst, star_min_quality);
}

bool Closer::pyramid(const OpenQuad& q, std::vector<Cell>& out) {
  if (q.tet[0] < 0 || q.tet[1] < 0 || q.tet[0] == q.tet[1] || !free_in_one_region({q.tet[0], q.tet[1]})) return false;
  const int a0 = apex(q.tet[0], q.tri[0]), a1 = apex(q.tet[1], q.tri[1]);
  if (a0 < 0 || a0 != a1) return false;
  Cell c;
  c.type = CellType::pyramid;
  std::copy(q.v.begin(), q.v.end(), c.v.begin());
  c.v[4] = a0;
  c.region = m_.region_of(static_cast<std::size_t>(q.tet[0]));
  if (scaled_jacobian(points_, CellType::pyramid, c.v.data()) <= closing_floor({q.tet[0], q.tet[1]})) return false;
  take({q.tet[0], q.tet[1]});
  closed_.insert(&q);
  out.push_back(c);
  return true;
}

bool Closer::remesh(std::vector<const OpenQuad*>& quads, std::vector<Cell>& out) {
  Cavity cav(quads);
  std::vector<int>& cavity = cav.tets;
  for (int ring = 0; ring <= remesh_rings; ++ring) {
    if (ring > 0) {  // one more layer of free tets around the cavity
      const std::vector<int> before = cavity;
      for (int t : before) {
        const Tet& x = m_.tets[t];
        for (int k = 0; k < 4; ++k) {
          const Key3 f = key3(x[(k + 1) % 4], x[(k + 2) % 4], x[(k + 3) % 4]);
          if (cav.quad_of.count(f)) continue;
          const int n = tet_at(f, t);
          if (n >= 0) cavity.push_back(n);
        }
      }
    }
    if (try_remesh(quads, cav, out)) return true;
  }
  return false;
}

bool Closer::try_remesh(std::vector<const OpenQuad*>& quads, Cavity& cav, std::vector<Cell>& out) {
  std::vector<int>& cavity = cav.tets;
  const std::map<Key3, const OpenQuad*>& quad_of = cav.quad_of;
  FaceList faces;  // oriented into the cavity
  for (bool joined = true; joined;) {
    std::sort(cavity.begin(), cavity.end());
    cavity.erase(std::unique(cavity.begin(), cavity.end()), cavity.end());
    if (!free_in_one_region(cavity)) return false;
    faces = faces_of(cavity);
    // Another open quad reached by the cavity joins it.
    joined = false;
    for (const auto& [k, e] : faces) {
      if (e.count != 1 || quad_of.count(k)) continue;
      const auto other = any_quad_.find(k);
      if (other == any_quad_.end() || closed_.count(other->second)) continue;
      quads.push_back(other->second);
      cav.take(other->second);
      joined = true;
    }
    if (quads.size() > max_star_quads) return false;
  }
  const double floor = closing_floor(cavity);
  CheckOptions refusal_only;  // most cavities are refused (on Gmsh's tets of the paper's case, 870 of 905)
  refusal_only.refusal_only = true;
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
    for (const auto& [k, e] : faces) {
      if (e.count != 1) continue;
      const auto qi = quad_of.find(k);
      if (qi == quad_of.end()) {  // outward from the cavity
        cavity_surface.triangles.push_back({id(e.v[0]), id(e.v[2]), id(e.v[1])});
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
      p.region = region_of(cavity);
      if (scaled_jacobian(points_, CellType::pyramid, p.v.data()) <= floor) ok = false;
      pyramids.push_back(p);
      // The pyramid's side triangles, outward from the rest of the cavity (= toward the pyramid).
      for (int j = 0; j < 4; ++j) cavity_surface.triangles.push_back({id(v[j]), id(apex), id(v[(j + 1) % 4])});
    }
    for (char done : quad_done) ok = ok && done;
    SurfaceReport report;
    if (ok) report = check_surface(cavity_surface, refusal_only);
    if (ok && report.valid() && report.flipped_triangles == 0) {
      try {
        TetgenOptions o;  // quality refinement on: TetGen may add points inside the cavity, never on its faces
        const TetgenResult r = tetrahedralize(cavity_surface, o);
        bool good = true;
        for (const Tet& t : r.mesh.tets) {
          const int tv[4] = {t[0], t[1], t[2], t[3]};
          good = good && scaled_jacobian(r.mesh.points, CellType::tet, tv) > floor;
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
        take(cavity);
        closed_.insert(quads.begin(), quads.end());
        out.insert(out.end(), pyramids.begin(), pyramids.end());
        for (const Tet& t : r.mesh.tets) {
          Cell c;
          for (int j = 0; j < 4; ++j) c.v[j] = to_global[t[j]];
          c.region = region_of(cavity);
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

Closer::StarBase Closer::star_base(const StarSite& site, const FaceList& fs) const {
  StarBase base;
  const int region = region_of(site.cavity);
  std::vector<char> quad_done(site.quads.size(), 0);
  base.entries.reserve(fs.size());
  for (const auto& [k, e] : fs) {
    if (e.count != 1) continue;
    Cell cell;
    if (const auto qi = site.quad_of.find(k); qi != site.quad_of.end()) {
      const auto idx =
          static_cast<std::size_t>(std::find(site.quads.begin(), site.quads.end(), qi->second) - site.quads.begin());
      if (quad_done[idx]) continue;  // its other triangle made the pyramid already
      quad_done[idx] = 1;
      cell.type = CellType::pyramid;
      std::copy(qi->second->v.begin(), qi->second->v.end(), cell.v.begin());
    } else {
      cell.type = CellType::tet;
      cell.v = {e.v[0], e.v[1], e.v[2], -1, -1, -1, -1, -1};
    }
    cell.region = region;
    const int centre = cell.type == CellType::pyramid ? 4 : 3;
    base.entries.push_back({cell, k, e.tet, MovingVertexQuality(points_, cell.type, cell.v.data(), centre)});
  }
  // Every quad must have both its triangles on the cavity's boundary.
  for (char done : quad_done) base.every_quad = base.every_quad && done;
  return base;
}

double Closer::cone(const StarSite& site, const StarBase& base, int apex, std::vector<Cell>* cells,
                    std::vector<int>* grow, double floor, double stop_at, std::size_t* hot) {
  const bool evaluating = cells == nullptr && grow == nullptr;
  const std::size_t n = base.entries.size();
  const std::size_t first = evaluating && hot && *hot < n ? *hot : 0;
  double worst = 1.0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t at = first + i < n ? first + i : first + i - n;
    const StarBase::Entry& entry = base.entries[at];
    const bool on_quad = entry.cell.type == CellType::pyramid;
    if (!on_quad && std::find(entry.face.begin(), entry.face.end(), apex) != entry.face.end()) continue;
    const double q = entry.quality.at(points_[apex]);
    worst = std::min(worst, q);
    if (evaluating && worst <= stop_at) {
      if (hot) *hot = at;
      return worst;
    }
    if (cells) {
      cells->push_back(entry.cell);
      cells->back().v[on_quad ? 4 : 3] = apex;
    }
    // Where the centre does not see a face, the cavity may grow across it (a free tet, not a quad).
    if (grow && q <= floor && !on_quad) {
      const int behind = tet_at(entry.face, entry.tet);
      if (behind >= 0 && !std::binary_search(site.cavity.begin(), site.cavity.end(), behind)) grow->push_back(behind);
    }
  }
  return base.every_quad ? worst : -1.0;
}

bool Closer::star_on_a_vertex(const StarSite& site, const std::vector<int>& tets, const FaceList& tet_faces,
                              std::vector<Cell>& out) {
  std::vector<int> corners;  // of the faces on its boundary, each once, in order (the smallest wins a tie)
  for (const auto& [k, e] : tet_faces)
    if (e.count == 1) corners.insert(corners.end(), k.begin(), k.end());
  std::sort(corners.begin(), corners.end());
  corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
  const StarBase base = star_base(site, tet_faces);
  int best_vertex = -1;
  double best_at_vertex = closing_floor(tets);
  std::size_t hot = 0;
  for (int v : corners) {
    const double q = cone(site, base, v, nullptr, nullptr, star_min_quality, best_at_vertex, &hot);
    if (q > best_at_vertex) best_at_vertex = q, best_vertex = v;
  }
  if (best_vertex < 0) return false;
  std::vector<Cell> cells;
  cone(site, base, best_vertex, &cells, nullptr);
  take(tets);
  closed_.insert(site.quads.begin(), site.quads.end());
  out.insert(out.end(), cells.begin(), cells.end());
  ++vertex_stars_;
  return true;
}

bool Closer::star_on_a_vertex_of_grown(const StarSite& site, std::vector<int> grown, std::vector<Cell>& out) {
  std::sort(grown.begin(), grown.end());
  grown.erase(std::unique(grown.begin(), grown.end()), grown.end());
  if (grown.size() <= site.cavity.size()) return false;
  const FaceList grown_faces = faces_of(grown);
  return !reaches_another_quad(site, grown_faces) && star_on_a_vertex(site, grown, grown_faces, out);
}

bool Closer::reaches_another_quad(const StarSite& site, const FaceList& faces) const {
  for (const auto& [k, e] : faces)
    if (e.count == 1 && !site.quad_of.count(k) && any_quad_.count(k)) return true;
  return false;
}

bool Closer::star_on_a_new_point(const StarSite& site, const FaceList& faces, std::vector<Cell>& out,
                                 std::vector<int>& grow) {
  std::vector<int> verts;
  for (const auto& [k, e] : faces)
    if (e.count == 1) verts.insert(verts.end(), k.begin(), k.end());
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  const double floor = closing_floor(site.cavity);
  const int c = static_cast<int>(points_.size());
  points_.push_back({0, 0, 0});
  const StarBase base = star_base(site, faces);
  std::size_t hot = 0;
  auto build = [&](const Point& centre, std::vector<Cell>* cells, std::vector<int>* grown, double stop_at = -HUGE_VAL) {
    points_[c] = centre;
    return cone(site, base, c, cells, grown, floor, stop_at, &hot);
  };
  Point centre{0, 0, 0};
  for (int v : verts) centre = centre + (1.0 / static_cast<double>(verts.size())) * m_.points[v];
  double radius = 0;
  for (int v : verts) radius = std::max(radius, norm(m_.points[v] - centre));
  double best = build(centre, nullptr, nullptr);
  // Or from the cavity's centroid by volume, where its vertices crowd on one side.
  const Point centroid = volume_centroid(site.cavity);
  if (const double q = build(centroid, nullptr, nullptr, best); q > best) best = q, centre = centroid;
  // A pattern search over the 26 neighbours of a cube, the step halved down to 1/1000 of the cavity: the worst
  // cell is not smooth in the centre, and the six axis directions alone stopped short of the floor more often (on
  // Gmsh's tets of the paper's case, 302 cells given back against 263).
  for (double step = 0.25 * radius; step > 1e-3 * radius && best <= floor; step *= 0.5) {
    bool moved = true;
    while (moved && best <= floor) {
      moved = false;
      for (int d = 0; d < 27; ++d) {
        if (d == 13) continue;  // (0, 0, 0)
        const Point trial = centre + step * Vec3{double(d % 3 - 1), double(d / 3 % 3 - 1), double(d / 9 - 1)};
        const double q = build(trial, nullptr, nullptr, best);
        if (q > best) best = q, centre = trial, moved = true;
      }
    }
  }
  std::vector<Cell> cells;
  build(centre, &cells, &grow);
  if (best > floor) {
    take(site.cavity);
    closed_.insert(site.quads.begin(), site.quads.end());
    out.insert(out.end(), cells.begin(), cells.end());
    return true;
  }
  points_.pop_back();
  return false;
}

bool Closer::star(std::vector<const OpenQuad*>& quads, std::vector<Cell>& out) {
  Cavity cav(quads);
  std::vector<int>& cavity = cav.tets;
  const StarSite site{quads, cav.quad_of, cavity};
  for (int round = 0; round <= star_growth_rounds; ++round) {
    std::sort(cavity.begin(), cavity.end());
    cavity.erase(std::unique(cavity.begin(), cavity.end()), cavity.end());
    if (!free_in_one_region(cavity)) return false;
    FaceList faces = faces_of(cavity);
    // Another open quad reached by the cavity joins it, and the round starts again.
    bool joined = false;
    for (const auto& [k, e] : faces) {
      if (e.count != 1 || cav.quad_of.count(k)) continue;
      const auto other = any_quad_.find(k);
      if (other == any_quad_.end()) continue;
      quads.push_back(other->second);
      cav.take(other->second);
      joined = true;
    }
    if (joined) {
      --round;
      if (quads.size() > max_star_quads) return false;
      continue;
    }
    // The centre is a vertex of the cavity it is star-shaped from, the best if several: fewer cells, and no new
    // point. Then the same with the tets around each quad's diagonal added (three tets around it make a pyramid
    // and two tets), then with every tet across the cavity's faces, where those tets are behind no other open quad
    // and the cavity meets no other open quad. Else a new point.
    if (star_on_a_vertex(site, cavity, faces, out)) return true;
    if (round == 0) {
      std::vector<int> fanned = cavity;
      bool usable = true;
      for (const OpenQuad* q : quads) usable = usable && walk_diagonal_fan(*q, fanned, &cavity);
      FaceList fanned_faces;
      if (usable) {
        std::sort(fanned.begin(), fanned.end());
        fanned.erase(std::unique(fanned.begin(), fanned.end()), fanned.end());
        fanned_faces = faces_of(fanned);
        usable = !reaches_another_quad(site, fanned_faces);
      }
      if (usable && fanned.size() > cavity.size() && star_on_a_vertex(site, fanned, fanned_faces, out)) return true;
      std::vector<int> ring = cavity;
      for (const auto& [k, e] : faces) {
        if (e.count != 1 || cav.quad_of.count(k)) continue;
        const int behind = tet_at(k, e.tet);
        if (behind >= 0 && !behind_open_quad_.count(behind)) ring.push_back(behind);
      }
      if (star_on_a_vertex_of_grown(site, ring, out)) return true;
      // Else the new point's cavity is the fanned one: the tets behind a quad meet only along its diagonal.
      if (usable) cavity = std::move(fanned), faces = std::move(fanned_faces);
    }
    std::vector<int> grow;
    if (star_on_a_new_point(site, faces, out, grow)) return true;
    if (grow.empty()) return false;
    cavity.insert(cavity.end(), grow.begin(), grow.end());
  }
  return false;
}

Point Closer::volume_centroid(const std::vector<int>& tets) const {
  Point sum{0, 0, 0};
  double volume = 0;
  for (int t : tets) {
    const Tet& x = m_.tets[t];
    const Point& a = m_.points[x[0]];
    const double w = std::fabs(det3(m_.points[x[1]] - a, m_.points[x[2]] - a, m_.points[x[3]] - a));
    sum = sum + (0.25 * w) * (a + m_.points[x[1]] + m_.points[x[2]] + m_.points[x[3]]);
    volume += w;
  }
  return volume > 0 ? (1.0 / volume) * sum : sum;
}

Closer::FaceList Closer::faces_of(const std::vector<int>& tets) const {
  // Each face with how many of the tets have it, as the first of them met it (its tet) and the last oriented it.
  FaceList all;
  all.reserve(4 * tets.size());
  for (int t : tets) {
    const Tet& x = m_.tets[t];
    const int f[4][3] = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};  // each face reversed: inward
    for (const auto& l : f) all.push_back({key3(x[l[0]], x[l[1]], x[l[2]]), Face{1, {x[l[0]], x[l[1]], x[l[2]]}, t}});
  }
  std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  FaceList faces;
  for (const auto& [k, e] : all)
    if (!faces.empty() && faces.back().first == k)
      ++faces.back().second.count, faces.back().second.v = e.v;
    else
      faces.push_back({k, e});
  return faces;
}

bool Closer::walk_diagonal_fan(const OpenQuad& q, std::vector<int>& tets, const std::vector<int>* cavity) const {
  int diagonal[2], n = 0;
  for (int v : q.tri[0])
    if (std::find(q.tri[1].begin(), q.tri[1].end(), v) != q.tri[1].end() && n < 2) diagonal[n++] = v;
  if (n != 2 || q.tet[0] < 0 || q.tet[1] < 0) return false;
  int t = q.tet[0];
  Key3 f = q.tri[0];
  for (int steps = 0; steps < 6; ++steps) {
    f = key3(diagonal[0], diagonal[1], apex(t, f));
    const int next = tet_at(f, t);
    if (next < 0) return false;
    if (next == q.tet[1]) return true;
    if (cavity && behind_open_quad_.count(next) && !std::binary_search(cavity->begin(), cavity->end(), next))
      return false;
    tets.push_back(next);
    t = next;
  }
  return false;
}

}  // namespace hexdom::recombination
