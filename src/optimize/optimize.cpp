#include "hexdom/optimize.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/faces.hpp"
#include "core/topology.hpp"
#include "hexdom/quality.hpp"
#include "hexdom/tet_mesh.hpp"

namespace hexdom {

namespace {

// The cells around each vertex, flat (CSR).
struct CellsAround {
  explicit CellsAround(const MixedMesh& m) {
    group_by_vertex(
        m.points.size(),
        [&](auto&& emit) {
          for (std::size_t i = 0; i < m.cells.size(); ++i)
            for (int k = 0; k < node_count(m.cells[i].type); ++k) emit(m.cells[i].v[k], static_cast<int>(i));
        },
        off, at);
  }
  std::size_t size(std::size_t v) const { return off[v + 1] - off[v]; }
  std::vector<std::size_t> off;
  std::vector<int> at;
};

// Movable: inside — on no face that only one cell has (found from the cells, not taken from `m.boundary`, so that
// a mesh whose boundary list is missing cannot have its boundary moved; a hanging quad's vertices stay too).
std::vector<char> movable_vertices(const MixedMesh& m) {
  std::vector<char> movable(m.points.size(), 1);
  const FaceMatching faces = match_faces(m.cells);
  for (const auto* list : {&faces.boundary, &faces.hanging_quads})
    for (const CellFace& f : *list)
      for (int k = 0; k < f.size; ++k) movable[f.nodes[k]] = 0;
  return movable;
}

// The mean length of the edges from v to the other vertices of its cells.
double mean_edge_length(const MixedMesh& mesh, const CellsAround& around, std::size_t v) {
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

}  // namespace

OptimizeStats optimize_vertices(MixedMesh& mesh, const OptimizeOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  OptimizeStats stats;
  stats.worst_before = stats.worst_after = worst_cell(mesh);
  if (options.sweeps <= 0 || mesh.cells.empty()) return stats;
  const std::vector<char> movable = movable_vertices(mesh);
  const CellsAround around(mesh);
  std::vector<Point>& p = mesh.points;
  // Each hexahedron and prism keeps its volume to `volume_tolerance`, over all the moves: the hex ratio by volume
  // stays the recombination's (to that share of itself) instead of following hexes that grow into the tets around
  // them (unbounded, refined_elephant's went from 16.7 to 21.6 %).
  std::vector<double> volume0(mesh.cells.size(), 0.0);
  for (std::size_t i = 0; i < mesh.cells.size(); ++i)
    if (mesh.cells[i].type == CellType::hex || mesh.cells[i].type == CellType::prism)
      volume0[i] = cell_volume(mesh, mesh.cells[i]);

  // A vertex's cells, judged: the worst scaled Jacobian, the sum of 1/q (a barrier that grows without bound as a cell
  // flattens and weighs the worst cells most: the worst alone, maximised, pulled the good cells down to it), and the
  // worst of its hexahedra and prisms. Invalid when a cell is not positive, a hexahedron or prism is off its volume
  // by more than the tolerance, or, for a trial, its worst is below `stop_below` (it loses anyway).
  struct Score {
    double worst = HUGE_VAL, energy = 0, solid_worst = HUGE_VAL;
    bool valid = true;
  };
  auto judge = [&](std::size_t v, double stop_below) {
    Score s;
    for (std::size_t k = around.off[v]; k < around.off[v + 1]; ++k) {
      const int i = around.at[k];
      const Cell& c = mesh.cells[i];
      const double q = scaled_jacobian(mesh, c);
      s.worst = std::min(s.worst, q);
      if (q <= 0 || s.worst < stop_below ||
          (volume0[i] > 0 && std::fabs(cell_volume(mesh, c) - volume0[i]) > options.volume_tolerance * volume0[i])) {
        s.valid = false;
        return s;
      }
      s.energy += 1.0 / q;
      if (c.type == CellType::hex || c.type == CellType::prism) s.solid_worst = std::min(s.solid_worst, q);
    }
    return s;
  };
  // Asked only of a trial that wins on the score: the largest fold of a quad face through v (the limit, or the
  // fold now if more), and every hexahedron around v positive inside, not only at its corners.
  auto fold_at = [&](std::size_t v) {
    double fold = 0;
    const int x = static_cast<int>(v);
    for (std::size_t k = around.off[v]; k < around.off[v + 1]; ++k) {
      const Cell& c = mesh.cells[around.at[k]];
      const CellTopology& t = topology(c.type);
      for (int f = 0; f < t.faces; ++f) {
        if (t.face[f].size != 4) continue;
        const int a = c.v[t.face[f].v[0]], b = c.v[t.face[f].v[1]], d = c.v[t.face[f].v[2]], e = c.v[t.face[f].v[3]];
        if (a == x || b == x || d == x || e == x) fold = std::max(fold, quad_fold_degrees(p, a, b, d, e));
      }
    }
    return fold;
  };
  auto hexes_valid_at = [&](std::size_t v) {
    for (std::size_t k = around.off[v]; k < around.off[v + 1]; ++k) {
      const Cell& c = mesh.cells[around.at[k]];
      if (c.type == CellType::hex && !(hex_jacobian_lower_bound(p, c.v.data()) > 0)) return false;
    }
    return true;
  };

  std::vector<char> moved(p.size(), 0), seen(p.size(), 0);
  // Searched again only when a vertex of its cells (or itself) moved since its last search: the search depends on
  // nothing else, so one that found no move would find none again — the same mesh, fewer searches.
  std::vector<char> stale(p.size(), 1);
  for (int sweep = 0; sweep < options.sweeps; ++sweep) {
    std::size_t moved_now = 0;
    for (std::size_t v = 0; v < p.size(); ++v) {
      if (!movable[v] || around.size(v) == 0 || !stale[v]) continue;
      stale[v] = 0;
      Score best = judge(v, -HUGE_VAL);
      if (!best.valid || !(best.worst < options.below)) continue;
      seen[v] = 1;
      const double fold_limit = std::max(options.max_warp_degrees, fold_at(v));
      // Hexahedra and prisms stay above the recombination's floor (or no worse, if one already is below it).
      const double solid_limit = std::min(options.min_quality, best.solid_worst);
      const double length = mean_edge_length(mesh, around, v);  // sets the steps
      bool any = false;
      for (double step = 0.25 * length; step > 0.01 * length; step *= 0.5) {
        bool better = true;
        for (int moves = 0; better && moves < 16; ++moves) {
          better = false;
          for (int axis = 0; axis < 3; ++axis)
            for (double sign : {-1.0, 1.0}) {
              const Point here = p[v];
              p[v][axis] += sign * step;
              const Score t = judge(v, best.worst);
              // Better: the sum of 1/q down, the worst not down, the limits kept.
              if (t.valid && t.energy < best.energy && t.solid_worst >= solid_limit && fold_at(v) <= fold_limit &&
                  hexes_valid_at(v)) {
                best = t, better = any = true;
              } else {
                p[v] = here;
              }
            }
        }
      }
      if (!any) continue;
      moved[v] = 1, ++moved_now;
      for (std::size_t k = around.off[v]; k < around.off[v + 1]; ++k) {
        const Cell& c = mesh.cells[around.at[k]];
        for (int j = 0; j < node_count(c.type); ++j) stale[c.v[j]] = 1;
      }
    }
    if (moved_now == 0) break;
  }
  stats.worst_after = worst_cell(mesh);
  stats.moved = static_cast<std::size_t>(std::count(moved.begin(), moved.end(), 1));
  stats.vertices = static_cast<std::size_t>(std::count(seen.begin(), seen.end(), 1));
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return stats;
}

}  // namespace hexdom
