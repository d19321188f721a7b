#include "hexdom/optimize.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>

#include "core/faces.hpp"
#include "core/nearest.hpp"
#include "core/topology.hpp"
#include "hexdom/quality.hpp"
#include "hexdom/tet_mesh.hpp"
#include "optimize/mobility.hpp"

namespace hexdom {

using namespace optimization;

namespace {

// The quality under which a cell counts as poor (what `hexdom stats` and the docs' tables count): a sliding vertex's
// move may not add one. On a boundary kept at its input's resolution the sum of 1/q can fall by many cells rising a
// little while one falls under 0.1 (TR12J: 14.7 % of the cells below 0.1 without this rule, 13.9 % with it).
constexpr double poor_quality = 0.1;

// A point this share of an edge from the input surface is on it (rounding): a curve vertex slides only so.
constexpr double on_input = 1e-9;

// A vertex at a cell below this has its worst cell raised by longer steps after the pattern search (search).
constexpr double rescue_below = poor_quality;

// The mean length of the edges from v to the other vertices of its cells.
double mean_edge_length(const MixedMesh& mesh, const AroundVertex& around, std::size_t v) {
  double length = 0;
  int edges = 0;
  for (std::size_t k = around.off[v]; k < around.off[v + 1]; ++k) {
    const Cell& c = mesh.cells[around.at[k]];
    for (int j = 0; j < node_count(c.type); ++j)
      if (c.v[j] != static_cast<int>(v)) length += norm(mesh.points[c.v[j]] - mesh.points[v]), ++edges;
  }
  return length / std::max(edges, 1);
}

// The mesh's smallest scaled Jacobian (1 for no cell).
double worst_cell(const MixedMesh& mesh) {
  double worst = 1.0;
  for (const Cell& c : mesh.cells) worst = std::min(worst, scaled_jacobian(mesh, c));
  return worst;
}

double mesh_volume(const MixedMesh& mesh) {
  double v = 0;
  for (const Cell& c : mesh.cells) v += cell_volume(mesh, c);
  return v;
}

// The pattern search of optimize_vertices, its state and its limits.
class VertexMover {
 public:
  VertexMover(MixedMesh& mesh, const OptimizeOptions& options, const Surface* onto)
      : mesh_(mesh),
        o_(options),
        p_(mesh.points),
        faces_(match_faces(mesh.cells)),
        around_(cells_around(mesh)),
        boundary_at_(mesh.points.size(),
                     [&](auto&& emit) {
                       for (int i = 0; i < static_cast<int>(faces_.boundary.size()); ++i)
                         for (int k = 0; k < faces_.boundary[i].size; ++k) emit(faces_.boundary[i].nodes[k], i);
                     }),
        curve_ends_(mesh.points.size(), {-1, -1}),
        mobility_(mobility(mesh, faces_, boundary_at_, curve_ends_, onto && !onto->exact)),
        start_(mesh.points) {
    // Each hexahedron and prism keeps its volume to `volume_tolerance`, over all the moves: the hex ratio by volume
    // stays the recombination's (to that share of itself) instead of following hexes that grow into the tets around
    // them (unbounded, refined_elephant's went from 16.7 to 21.6 %).
    volume0_.assign(mesh.cells.size(), 0.0);
    for (std::size_t i = 0; i < mesh.cells.size(); ++i)
      if (mesh.cells[i].type == CellType::hex || mesh.cells[i].type == CellType::prism)
        volume0_[i] = cell_volume(mesh, mesh.cells[i]);
    if (std::count(mobility_.begin(), mobility_.end(), Mobility::on_surface) +
            std::count(mobility_.begin(), mobility_.end(), Mobility::on_curve) ==
        0)
      return;
    // A sliding vertex lands on `onto` (the input surface), else on the mesh's boundary as it is now. The volume
    // enclosed never strays further from the one aimed at than it started, or 0.01 % of it.
    volume_ = mesh_volume(mesh);
    if (onto) {
      surface_ = std::make_unique<NearestOnTriangles>(onto->points, onto->triangles);
      target_volume_ = enclosed_volume(*onto);
      reference_ = onto->points;
    } else {
      std::vector<Triangle> own;
      for (const CellFace& f : faces_.boundary) {
        own.push_back({f.nodes[0], f.nodes[1], f.nodes[2]});
        if (f.size == 4) own.push_back({f.nodes[0], f.nodes[2], f.nodes[3]});
      }
      surface_ = std::make_unique<NearestOnTriangles>(p_, own);
      target_volume_ = volume_;
      for (std::size_t v = 0; v < p_.size(); ++v)
        if (boundary_at_.size(v) > 0) reference_.push_back(p_[v]);
    }
    references_ = std::make_unique<NearestPoints>(reference_);
    volume_slack_ = std::max(std::fabs(volume_ - target_volume_), 1e-4 * std::fabs(target_volume_));
  }

  void sweeps(std::vector<char>& seen, std::vector<char>& moved) {
    // Searched again only when a vertex of its cells (or itself) moved since its last search: the search depends on
    // nothing else, so one that found no move would find none again — the same mesh, fewer searches.
    std::vector<char> stale(p_.size(), 1);
    for (int sweep = 0; sweep < o_.sweeps; ++sweep) {
      std::size_t moved_now = 0;
      for (std::size_t v = 0; v < p_.size(); ++v) {
        if (mobility_[v] == Mobility::fixed || around_.size(v) == 0 || !stale[v]) continue;
        stale[v] = 0;
        switch (search(v)) {
          case Outcome::not_poor:
            continue;
          case Outcome::stayed:
            seen[v] = 1;
            continue;
          case Outcome::moved:
            break;
        }
        seen[v] = moved[v] = 1, ++moved_now;
        for (std::size_t k = around_.off[v]; k < around_.off[v + 1]; ++k) {
          const Cell& c = mesh_.cells[around_.at[k]];
          for (int j = 0; j < node_count(c.type); ++j) stale[c.v[j]] = 1;
        }
      }
      if (moved_now == 0) return;
    }
  }

 private:
  enum class Outcome { not_poor, stayed, moved };

  // A vertex's cells, judged: the worst scaled Jacobian, the sum of 1/q (a barrier that grows without bound as a
  // cell flattens and weighs the worst cells most: the worst alone, maximised, pulled the good cells down to it), and
  // the worst of its hexahedra and prisms. Invalid when a cell is not positive or, for a trial, its worst is below
  // `stop_below` or its energy reaches `stop_energy` (it loses anyway); the volumes are volumes_kept's.
  struct Score {
    double worst = HUGE_VAL, energy = 0, solid_worst = HUGE_VAL;
    int poor = 0;  // cells below poor_quality
    bool valid = true;
  };
  Score judge(std::size_t v, double stop_below, double stop_energy = HUGE_VAL, std::size_t* hot = nullptr) const {
    Score s;
    // The cell that stopped the last trial first: near moves fail on the same cell, and one that fails here fails
    // in the loop below too (the score does not depend on this look).
    if (hot && *hot >= around_.off[v] && *hot < around_.off[v + 1]) {
      const double q = quality(v, *hot);
      if (q <= 0 || q < stop_below) {
        s.valid = false;
        return s;
      }
    }
    for (std::size_t k = around_.off[v]; k < around_.off[v + 1]; ++k) {
      const int i = around_.at[k];
      const Cell& c = mesh_.cells[i];
      const double q = quality(v, k);
      s.worst = std::min(s.worst, q);
      if (q <= 0 || s.worst < stop_below) {
        if (hot) *hot = k;
        s.valid = false;
        return s;
      }
      s.energy += 1.0 / q;
      if (s.energy >= stop_energy) {  // the terms are positive: the sum only grows
        s.valid = false;
        return s;
      }
      s.poor += q < poor_quality;
      if (c.type == CellType::hex || c.type == CellType::prism) s.solid_worst = std::min(s.solid_worst, q);
    }
    return s;
  }

  // The quality of v's k-th cell (an index into around_), from the cells' measures as v moves while it is searched.
  double quality(std::size_t v, std::size_t k) const {
    const Cell& c = mesh_.cells[around_.at[k]];
    return v == moving_vertex_ ? moving_[k - around_.off[v]].at(p_[v]) : scaled_jacobian(mesh_, c);
  }
  // The measures of v's cells as v moves, for a search of v (nothing else moves meanwhile).
  void measure_cells_at(std::size_t v) {
    moving_.clear();
    for (std::size_t k = around_.off[v]; k < around_.off[v + 1]; ++k) {
      const Cell& c = mesh_.cells[around_.at[k]];
      const int slot = static_cast<int>(std::find(c.v.begin(), c.v.end(), static_cast<int>(v)) - c.v.begin());
      moving_.emplace_back(p_, c.type, c.v.data(), slot);
    }
    moving_vertex_ = v;
  }

  // Every hexahedron and prism around v within the tolerance of its volume at the start (their quad faces are
  // bilinear: a move changes the volume their neighbours see). Asked of a trial last: most lose on the score.
  bool volumes_kept(std::size_t v) const {
    for (std::size_t k = around_.off[v]; k < around_.off[v + 1]; ++k) {
      const int i = around_.at[k];
      if (volume0_[i] > 0 &&
          std::fabs(cell_volume(mesh_, mesh_.cells[i]) - volume0_[i]) > o_.volume_tolerance * volume0_[i])
        return false;
    }
    return true;
  }

  // f(a, b, d, e) on each quad face through v until it returns true; whether it did.
  template <class F>
  bool any_quad_at(std::size_t v, F&& f) const {
    const int x = static_cast<int>(v);
    for (std::size_t k = around_.off[v]; k < around_.off[v + 1]; ++k) {
      const Cell& c = mesh_.cells[around_.at[k]];
      const CellTopology& t = topology(c.type);
      for (int i = 0; i < t.faces; ++i) {
        if (t.face[i].size != 4) continue;
        const int a = c.v[t.face[i].v[0]], b = c.v[t.face[i].v[1]], d = c.v[t.face[i].v[2]], e = c.v[t.face[i].v[3]];
        if ((a == x || b == x || d == x || e == x) && f(a, b, d, e)) return true;
      }
    }
    return false;
  }

  // Whether a quad face through v folds by more than `limit` degrees.
  bool folds_more_than(std::size_t v, const FoldLimit& limit) const {
    return any_quad_at(v, [&](int a, int b, int d, int e) { return quad_folds_more_than(p_, a, b, d, e, limit); });
  }

  // The largest fold of a quad face through v (its limit is the larger of the option and the fold now).
  double fold_at(std::size_t v) const {
    double fold = 0;
    any_quad_at(v, [&](int a, int b, int d, int e) {
      fold = std::max(fold, quad_fold_degrees(p_, a, b, d, e));
      return false;
    });
    return fold;
  }

  // Every hexahedron around v positive inside, not only at its corners.
  bool hexes_valid_at(std::size_t v) const {
    for (std::size_t k = around_.off[v]; k < around_.off[v + 1]; ++k) {
      const Cell& c = mesh_.cells[around_.at[k]];
      if (c.type == CellType::hex && !(hex_jacobian_lower_bound(p_, c.v.data()) > 0)) return false;
    }
    return true;
  }

  double volume_around(std::size_t v) const {
    double sum = 0;
    for (std::size_t k = around_.off[v]; k < around_.off[v + 1]; ++k)
      sum += cell_volume(mesh_, mesh_.cells[around_.at[k]]);
    return sum;
  }

  // For a sliding vertex: its boundary faces still face within `smooth_degrees` of where its surface faced, or no
  // further from it than they did (a move never folds the surface).
  bool faces_kept(std::size_t v, const Vec3& normal, double cos_limit) const {
    for (std::size_t k = boundary_at_.off[v]; k < boundary_at_.off[v + 1]; ++k)
      if (dot(unit(face_normal(p_, faces_.boundary[boundary_at_.at[k]])), normal) < cos_limit) return false;
    return true;
  }

  // The distance from x to the boundary faces at v (a quad as two triangles).
  double star_distance(std::size_t v, const Point& x) const {
    double d = HUGE_VAL;
    for (std::size_t k = boundary_at_.off[v]; k < boundary_at_.off[v + 1]; ++k) {
      const CellFace& f = faces_.boundary[boundary_at_.at[k]];
      d = std::min(d, distance_to_triangle(x, p_[f.nodes[0]], p_[f.nodes[1]], p_[f.nodes[2]]));
      if (f.size == 4) d = std::min(d, distance_to_triangle(x, p_[f.nodes[0]], p_[f.nodes[2]], p_[f.nodes[3]]));
    }
    return d;
  }

  // The surface's vertices near v, with their distances to its faces now: a move must not leave one further from the
  // boundary than it is, or than `tolerance` (at most 0.1 h) — the boundary stays within the resampling's distance
  // of the input both ways (the faces elsewhere do not move, so no vertex's distance to the whole boundary can grow
  // past that).
  struct Near {
    std::vector<int> points;
    std::vector<double> distance;
    double tolerance = 0;
  };
  Near near_surface(std::size_t v, double length) const {
    Near n;
    double reach = 0;
    for (std::size_t k = boundary_at_.off[v]; k < boundary_at_.off[v + 1]; ++k) {
      const CellFace& f = faces_.boundary[boundary_at_.at[k]];
      for (int j = 0; j < f.size; ++j) reach = std::max(reach, norm(p_[f.nodes[j]] - p_[v]));
    }
    n.points = references_->within(p_[v], reach + 0.5 * length);
    for (int r : n.points) n.distance.push_back(star_distance(v, reference_[r]));
    n.tolerance = 0.1 * (o_.size > 0 ? std::min(length, o_.size) : length);
    return n;
  }
  bool stays_near(std::size_t v, const Near& n) const {
    for (std::size_t i = 0; i < n.points.size(); ++i)
      if (star_distance(v, reference_[n.points[i]]) > std::max(n.distance[i], n.tolerance)) return false;
    return true;
  }

  struct Slide;
  Slide slide_of(std::size_t v, double length) const;
  Point place(std::size_t v, const Slide& s, const Point& x) const;
  bool slide_kept(std::size_t v, Slide& s, const Score& t, const Score& best) const;
  Outcome search(std::size_t v);

  MixedMesh& mesh_;
  const OptimizeOptions& o_;
  std::vector<Point>& p_;
  const FaceMatching faces_;
  const AroundVertex around_;
  const AroundVertex boundary_at_;
  std::vector<std::array<int, 2>> curve_ends_;  // a curve vertex's two neighbours on it
  const std::vector<Mobility> mobility_;
  const std::vector<Point> start_;  // where the points were: a curve vertex stays on the curve they made
  std::vector<double> volume0_;
  std::unique_ptr<NearestOnTriangles> surface_;
  std::vector<Point> reference_;  // the surface's vertices, which the boundary must stay near
  std::unique_ptr<NearestPoints> references_;
  double volume_ = 0, target_volume_ = 0, volume_slack_ = 0;
  std::vector<MovingVertexQuality> moving_;  // the cells around moving_vertex_ (around_'s order)
  std::size_t moving_vertex_ = static_cast<std::size_t>(-1);
};

// What a trial position of v must keep besides its cells: on the surface or the curve it slides on, the faces
// turned no further than allowed, the surface's vertices near, the volume enclosed.
struct VertexMover::Slide {
  Mobility mobility = Mobility::inside;
  std::array<Vec3, 3> axes{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
  int directions = 3;
  Vec3 normal{0, 0, 0};  // on the surface: where its faces face, within cos_limit
  double cos_limit = 0;
  std::vector<Vec3> faces_before;  // on a curve: each boundary face's direction at the start
  std::array<Point, 3> curve;      // on a curve: its two neighbours and v, where they started
  Near near;
  double length = 0;  // v's mean edge
  double volume_here = 0, volume_there = 0;
};

VertexMover::Slide VertexMover::slide_of(std::size_t v, double length) const {
  Slide s;
  s.mobility = mobility_[v];
  s.length = length;
  if (s.mobility == Mobility::inside) return s;
  s.volume_here = volume_around(v);
  s.near = near_surface(v, length);
  if (s.mobility == Mobility::on_curve) {
    const auto& e = curve_ends_[v];
    s.curve = {start_[e[0]], start_[v], start_[e[1]]};
    s.axes[0] = unit(s.curve[2] - s.curve[0]);
    s.directions = 1;
    for (std::size_t k = boundary_at_.off[v]; k < boundary_at_.off[v + 1]; ++k)
      s.faces_before.push_back(unit(face_normal(p_, faces_.boundary[boundary_at_.at[k]])));
    s.cos_limit = std::cos(straight_degrees * pi / 180.0);
    return s;
  }
  const Facing f = facing(p_, faces_, boundary_at_, v);
  s.normal = f.normal;
  s.cos_limit = std::min(std::cos(smooth_degrees * pi / 180.0), f.least_cos);
  const Vec3& n = s.normal;
  const int least = std::fabs(n[0]) <= std::fabs(n[1]) && std::fabs(n[0]) <= std::fabs(n[2])
                        ? 0
                        : (std::fabs(n[1]) <= std::fabs(n[2]) ? 1 : 2);
  s.axes[0] = unit(cross(n, s.axes[least]));
  s.axes[1] = cross(n, s.axes[0]);
  s.directions = 2;
  return s;
}

// Where a trial of v at x lands: on the surface, on the curve, or at x inside. On a curve only where the polyline
// lies on the input surface (a straight feature edge of it): elsewhere the vertex stays where it is, on the input.
Point VertexMover::place(std::size_t v, const Slide& s, const Point& x) const {
  if (s.mobility == Mobility::on_surface) return surface_->closest(x);
  if (s.mobility != Mobility::on_curve) return x;
  const Point on = on_polyline(s.curve[0], s.curve[1], s.curve[2], x);
  return norm(surface_->closest(on) - on) <= on_input * s.length ? on : p_[v];
}

// The slide's own rules, asked of a trial that wins on the score; `volume_there` set when the faces are kept.
bool VertexMover::slide_kept(std::size_t v, Slide& s, const Score& t, const Score& best) const {
  if (s.mobility == Mobility::inside) return true;
  if (t.poor > best.poor || !stays_near(v, s.near)) return false;
  if (s.mobility == Mobility::on_surface && !faces_kept(v, s.normal, s.cos_limit)) return false;
  for (std::size_t k = 0; k < s.faces_before.size(); ++k)
    if (dot(unit(face_normal(p_, faces_.boundary[boundary_at_.at[boundary_at_.off[v] + k]])), s.faces_before[k]) <
        s.cos_limit)
      return false;
  s.volume_there = volume_around(v);
  return std::fabs(volume_ + s.volume_there - s.volume_here - target_volume_) <= volume_slack_;
}

// A pattern search from v: inside, along the three axes; on the surface, along two directions of its tangent plane,
// each trial put back on the surface; on a curve, along it.
VertexMover::Outcome VertexMover::search(std::size_t v) {
  moving_vertex_ = static_cast<std::size_t>(-1);
  Score best = judge(v, -HUGE_VAL);
  if (!best.valid || !volumes_kept(v) || !(best.worst < o_.below)) return Outcome::not_poor;
  measure_cells_at(v);
  const FoldLimit fold_limit(std::max(o_.max_warp_degrees, fold_at(v)));
  // Hexahedra and prisms stay above the recombination's floor (or no worse, if one already is below it).
  const double solid_limit = std::min(o_.min_quality, best.solid_worst);
  const double length = mean_edge_length(mesh_, around_, v);  // sets the steps
  Slide slide = slide_of(v, length);
  auto limits_kept = [&](const Score& t) {
    return t.solid_worst >= solid_limit && !folds_more_than(v, fold_limit) && hexes_valid_at(v) && volumes_kept(v) &&
           slide_kept(v, slide, t, best);
  };
  auto take = [&](const Score& t) {
    if (slide.mobility != Mobility::inside)
      volume_ += slide.volume_there - slide.volume_here, slide.volume_here = slide.volume_there;
    best = t;
  };
  std::size_t hot = 0;  // judge's first look (none until a trial fails)
  bool any = false;
  for (double step = 0.25 * length; step > 0.01 * length; step *= 0.5) {
    bool better = true;
    for (int moves = 0; better && moves < 16; ++moves) {
      better = false;
      for (int axis = 0; axis < slide.directions; ++axis)
        for (double sign : {-1.0, 1.0}) {
          const Point here = p_[v];
          p_[v] = place(v, slide, here + (sign * step) * slide.axes[axis]);
          const Score t = judge(v, best.worst, best.energy, &hot);
          // Better: the sum of 1/q down, the worst not down, the limits kept.
          if (t.valid && t.energy < best.energy && limits_kept(t)) {
            take(t);
            better = any = true;
          } else {
            p_[v] = here;
          }
        }
    }
  }
  // Still at a cell under 0.1: the worst cell itself raised, from longer steps in the 26 directions of a cube's
  // neighbours (on the surface 8, on a curve 2), the sum of 1/q free to grow but no cell more under 0.1. The pattern
  // search stops at a balance of its cells that a sliver's vertex needs a long move out of (a third of an edge and
  // more, on the real parts).
  int rounds = 0;
  const int reach = slide.directions == 3 ? 1 : 0;
  for (double step = 0.5 * length; best.worst < rescue_below && step > 0.01 * length && rounds < 32; step *= 0.5) {
    ++rounds;
    const Point here = p_[v];
    Point best_at = here;
    Score found = best;
    double volume_at_best = slide.volume_here;
    for (int x = -1; x <= 1; ++x)
      for (int y = slide.directions > 1 ? -1 : 0; y <= (slide.directions > 1 ? 1 : 0); ++y)
        for (int z = -reach; z <= reach; ++z) {
          if (x == 0 && y == 0 && z == 0) continue;
          p_[v] = place(v, slide, here + step * unit(x * slide.axes[0] + y * slide.axes[1] + z * slide.axes[2]));
          const Score t = judge(v, found.worst, HUGE_VAL, &hot);
          if (t.valid && t.worst > found.worst && t.poor <= found.poor && limits_kept(t))
            found = t, best_at = p_[v], volume_at_best = slide.volume_there;
          p_[v] = here;
        }
    if (best_at == here) continue;
    p_[v] = best_at;
    slide.volume_there = volume_at_best;
    take(found);
    any = true;
    step *= 2;  // the same step again from where it went
  }
  return any ? Outcome::moved : Outcome::stayed;
}

}  // namespace

namespace {

// Slivers on the boundary peeled: under the quality a solver's check flags.
constexpr double peel_below = 0.1;

// Composes the old-to-new point map `next` after `map` (empty: none yet), and carries the per-point flags with it.
void follow_points(const std::vector<int>& next, std::vector<int>& map, std::vector<char>& seen,
                   std::vector<char>& moved) {
  if (map.empty()) {
    map = next;
  } else {
    for (int& x : map)
      if (x >= 0) x = next[x];
  }
  std::vector<char> s(next.size(), 0), m(next.size(), 0);
  for (std::size_t v = 0; v < next.size(); ++v)
    if (next[v] >= 0) s[next[v]] = seen[v], m[next[v]] = moved[v];
  s.resize(static_cast<std::size_t>(*std::max_element(next.begin(), next.end()) + 1));
  m.resize(s.size());
  seen = std::move(s), moved = std::move(m);
}

// One round of optimize_mesh: the flips, the vertex sweeps and the flips again, then what is still under the floor
// collapsed (the boundary only where the input surface is there to keep).
void mesh_round(MixedMesh& mesh, const OptimizeOptions& options, const Surface* onto, OptimizeStats& stats,
                std::vector<char>& seen, std::vector<char>& moved) {
  stats.flips += flip_tets(mesh, options.below);
  VertexMover(mesh, options, onto).sweeps(seen, moved);
  stats.flips += flip_tets(mesh, options.below);
  CollapseLimits limits;
  limits.min_quality = options.min_quality;
  limits.max_warp_degrees = options.max_warp_degrees;
  limits.boundary = onto != nullptr;
  const auto splits = limits.boundary ? split_boundary_pyramids(mesh, limits.below) : std::vector<PyramidSplit>{};
  const std::size_t collapsed = collapse_slivers(mesh, limits);
  stats.pyramids_split += splits.size() - merge_split_pyramids(mesh, splits);
  stats.collapsed += collapsed;
  if (collapsed) follow_points(drop_unused_points(mesh), stats.point_map, seen, moved);
}

// The rounds asked for, timed, with the mesh's worst cell before and after; `flips`: the flip rounds around the moves,
// the collapses after them, and a second round while a cell is under rescue_below (the flips give the moves new
// cells to work on: femur's worst 0.005 -> 0.026).
OptimizeStats optimize(MixedMesh& mesh, const OptimizeOptions& options, const Surface* onto, bool flips) {
  const auto t0 = std::chrono::steady_clock::now();
  OptimizeStats stats;
  stats.worst_before = stats.worst_after = worst_cell(mesh);
  if (options.sweeps <= 0 || mesh.cells.empty()) return stats;
  std::vector<char> moved(mesh.points.size(), 0), seen(mesh.points.size(), 0);
  if (flips) {
    // With the input surface to keep (`hexdom mesh`), slivers flat on the boundary go first: their corners are all
    // on the surface, where no move opens them. `hexdom recombine` keeps its tets' boundary as it is.
    if (onto) stats.peeled = peel_boundary_slivers(mesh, peel_below, options.feature_angle, &stats.peeled_volume);
    for (int round = 0; round < defaults::optimize_rounds; ++round) {
      if (round > 0 && !(worst_cell(mesh) < rescue_below)) break;
      mesh_round(mesh, options, onto, stats, seen, moved);
    }
  } else {
    VertexMover(mesh, options, onto).sweeps(seen, moved);
  }
  stats.worst_after = worst_cell(mesh);
  stats.moved = static_cast<std::size_t>(std::count(moved.begin(), moved.end(), 1));
  stats.vertices = static_cast<std::size_t>(std::count(seen.begin(), seen.end(), 1));
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return stats;
}

}  // namespace

OptimizeStats optimize_vertices(MixedMesh& mesh, const OptimizeOptions& options, const Surface* onto) {
  return optimize(mesh, options, onto, false);
}

OptimizeStats optimize_mesh(MixedMesh& mesh, const OptimizeOptions& options, const Surface* onto) {
  return optimize(mesh, options, onto, true);
}

}  // namespace hexdom
