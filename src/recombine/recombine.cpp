// Recombination, in order: candidates, conflict graph, selection (hexes, then prisms), conformity.
#include "hexdom/recombine.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>

#include "core/faces.hpp"
#include "hexdom/error.hpp"
#include "hexdom/quality.hpp"
#include "internal.hpp"

namespace hexdom {

using namespace recombination;

namespace {

double seconds_since(std::chrono::steady_clock::time_point& t) {
  const auto now = std::chrono::steady_clock::now();
  const double s = std::chrono::duration<double>(now - t).count();
  t = now;
  return s;
}

double weight_of(const Candidate& c, SelectionWeight w) {
  switch (w) {
    case SelectionWeight::count:
      return 1.0 + 1e-3 * c.quality;  // as many as possible, better ones first
    case SelectionWeight::volume:
      return c.volume * (1.0 + 1e-3 * c.quality);
    default:
      return c.quality;
  }
}

}  // namespace

void require_valid_tet_mesh(const TetMesh& t, const std::string& name) {
  if (t.tets.empty()) throw Error(ExitCode::invalid_geometry, name + ": holds no tetrahedra");
  std::size_t bad = 0, out_of_range = 0;
  const int n = static_cast<int>(t.points.size());
  for (const Tet& tet : t.tets) {
    for (int v : tet) out_of_range += v < 0 || v >= n;
    if (out_of_range) continue;
    const int v[4] = {tet[0], tet[1], tet[2], tet[3]};
    if (!(cell_volume(t.points, CellType::tet, v) > 0)) ++bad;
  }
  if (out_of_range) throw Error(ExitCode::invalid_geometry, name + ": tetrahedra refer to missing vertices");
  if (bad)
    throw Error(ExitCode::invalid_geometry, name + ": " + std::to_string(bad) + " of " + std::to_string(t.tets.size()) +
                                                " tetrahedra are inverted or have zero volume");
  std::vector<Cell> cells(t.tets.size());
  for (std::size_t i = 0; i < t.tets.size(); ++i) std::copy(t.tets[i].begin(), t.tets[i].end(), cells[i].v.begin());
  const FaceMatching fm = match_faces(cells);
  if (fm.non_manifold)
    throw Error(ExitCode::invalid_geometry,
                name + ": " + std::to_string(fm.non_manifold) + " faces are shared by more than two tetrahedra");
}

TetMesh tet_mesh_of(const MixedMesh& m, const std::string& name) {
  TetMesh t;
  t.points = m.points;
  std::size_t other = 0;
  for (const Cell& c : m.cells) {
    if (c.type != CellType::tet) {
      ++other;
      continue;
    }
    t.tets.push_back({c.v[0], c.v[1], c.v[2], c.v[3]});
    t.region.push_back(c.region);
  }
  // The file's volume groups are the regions no cell may cross (one group: none).
  if (std::all_of(t.region.begin(), t.region.end(), [&](int r) { return r == t.region.front(); }) &&
      (t.region.empty() || t.region.front() == 0))
    t.region.clear();
  if (other)
    throw Error(ExitCode::invalid_geometry, name + ": holds " + std::to_string(other) +
                                                " cells that are not tetrahedra; recombine takes a tetrahedral mesh");
  require_valid_tet_mesh(t, name);
  // The boundary: the one-tet faces, with the patch of a matching boundary face of the file where there is one.
  std::vector<Cell> cells(t.tets.size());
  for (std::size_t i = 0; i < t.tets.size(); ++i) std::copy(t.tets[i].begin(), t.tets[i].end(), cells[i].v.begin());
  std::map<std::array<int, 3>, int> patch;
  for (const BoundaryFace& f : m.boundary)
    if (f.size == 3) {
      std::array<int, 3> k{f.v[0], f.v[1], f.v[2]};
      std::sort(k.begin(), k.end());
      patch[k] = f.patch;
    }
  const FaceMatching faces = match_faces(cells);
  if (const std::size_t n = overlapping_boundary_pieces(t, faces.boundary))
    throw Error(ExitCode::invalid_geometry, name + ": the tetrahedra overlap (" + std::to_string(n) +
                                                " boundary faces have a place covered twice just inside)");
  for (const CellFace& f : faces.boundary) {
    t.boundary.push_back({f.nodes[0], f.nodes[1], f.nodes[2]});
    const auto it = patch.find({f.key[0], f.key[1], f.key[2]});
    t.boundary_patch.push_back(it == patch.end() ? 0 : it->second);
  }
  return t;
}

namespace {

// The chosen hexes' tet lists, found again (the candidates are stored without them).
void restore_tets(const Adjacency& adj, const CandidateOptions& co, std::vector<Candidate>& cand,
                  const std::vector<char>& chosen) {
  std::vector<std::size_t> picked;
  for (std::size_t i = 0; i < cand.size(); ++i)
    if (chosen[i]) picked.push_back(i);
  std::atomic<bool> tiled{true};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, picked.size(), 1024),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t k = r.begin(); k != r.end(); ++k) {
                        Candidate& c = cand[picked[k]];
                        if (!make_candidate(adj, c.type, c.v, co, c)) tiled = false;
                      }
                    });
  if (!tiled)
    throw Error(ExitCode::meshing_failed, "recombination: a chosen hexahedron is no longer tiled by its tets");
}

// The chosen hexes, then prisms among the tets they leave and compatible with them: only those can ever be chosen,
// so they are selected among themselves. The chosen hexes are moved out of `cand`.
std::vector<Candidate> with_prisms(const Adjacency& adj, const CandidateOptions& co, std::vector<Candidate>& cand,
                                   const std::vector<char>& chosen, const RecombineOptions& options,
                                   RecombineStats& stats) {
  std::vector<Candidate> kept;
  kept.reserve(static_cast<std::size_t>(std::count(chosen.begin(), chosen.end(), 1)));
  std::vector<char> used(adj.mesh().tets.size(), 0);
  std::vector<std::vector<int>> hexes_at(adj.mesh().points.size());
  for (std::size_t i = 0; i < cand.size(); ++i)
    if (chosen[i]) {
      // Its flat tets too: a prism on one would meet the hex in four vertices that are not a face of both, which
      // no conforming mesh allows; marked, the vertices around them are skipped by the prism enumeration.
      for (int t : cand[i].tets()) used[t] = 1;
      for (int t : cand[i].slivers()) used[t] = 1;
      for (int k = 0; k < 8; ++k) hexes_at[cand[i].v[k]].push_back(static_cast<int>(kept.size()));
      kept.push_back(std::move(cand[i]));
    }
  if (options.level == RecombineLevel::hex) return kept;
  std::vector<Candidate> prisms = prism_candidates(adj, co, used);
  stats.prism_candidates = prisms.size();
  std::vector<Candidate> free_prisms;
  for (Candidate& p : prisms) {
    bool ok = std::none_of(p.tets().begin(), p.tets().end(), [&](int t) { return used[t] != 0; });
    for (int k = 0; k < 6 && ok; ++k)
      for (int h : hexes_at[p.v[k]])
        if (!compatible(p, kept[h])) {
          ok = false;
          break;
        }
    if (ok) free_prisms.push_back(std::move(p));
  }
  const Conflicts prism_conflicts(free_prisms);
  std::vector<double> pw(free_prisms.size());
  for (std::size_t i = 0; i < free_prisms.size(); ++i) pw[i] = weight_of(free_prisms[i], options.weight);
  std::size_t prisms_left_out = 0;
  const std::vector<char> pick =
      greedy_select(prism_conflicts, pw, std::vector<char>(free_prisms.size(), 0), &prisms_left_out);
  stats.conflicting_candidates += prisms_left_out;
  kept.reserve(kept.size() + static_cast<std::size_t>(std::count(pick.begin(), pick.end(), 1)));
  for (std::size_t i = 0; i < free_prisms.size(); ++i)
    if (pick[i]) kept.push_back(std::move(free_prisms[i]));
  return kept;
}

// The hexes chosen among the candidates not `forbidden` (greedy, swaps, iterated search), then the prisms among the
// tets they leave; `picked` gets the candidate index of each chosen hex (the first cells returned, in order). The
// chosen hexes are moved out of `cand`; the selection's and the prisms' times are added to `stats`.
std::vector<Candidate> select_cells(const Adjacency& adj, const CandidateOptions& co, const Conflicts& conflicts,
                                    const std::vector<double>& weight, const std::vector<char>& forbidden,
                                    std::vector<Candidate>& cand, const RecombineOptions& options,
                                    RecombineStats& stats, std::vector<std::size_t>& picked) {
  auto clock = std::chrono::steady_clock::now();
  std::vector<char> chosen = greedy_select(conflicts, weight, forbidden, &stats.conflicting_candidates);
  stats.greedy_hexes = static_cast<std::size_t>(std::count(chosen.begin(), chosen.end(), 1));
  // Swaps are judged by count: two hexes for one is a gain whatever their weights.
  const std::vector<double> ones(cand.size(), 1.0);
  std::vector<int> tight;  // the swaps' counts of chosen conflicts, where the iterated search starts
  stats.hexes_from_local_search =
      improve_by_swaps(conflicts, ones, chosen, forbidden, options.local_search_passes, &tight);
  const std::size_t rounds = cand.size() * static_cast<std::size_t>(std::max(0, options.iterated_search_rounds));
  stats.hexes_from_iterated_search =
      improve_by_iterated_search(conflicts, weight, chosen, forbidden, rounds, 1, std::move(tight));
  restore_tets(adj, co, cand, chosen);
  stats.seconds_selection += seconds_since(clock);
  report(options.progress, 0.5);
  picked.clear();
  for (std::size_t i = 0; i < cand.size(); ++i)
    if (chosen[i]) picked.push_back(i);
  std::vector<Candidate> cells = with_prisms(adj, co, cand, chosen, options, stats);
  stats.seconds_candidates += seconds_since(clock);
  report(options.progress, 0.7);
  return cells;
}

}  // namespace

MixedMesh recombine(const TetMesh& tets, const RecombineOptions& options, RecombineStats* stats_out) {
  RecombineStats stats;
  stats.tets_in = tets.tets.size();
  auto clock = std::chrono::steady_clock::now();

  const Adjacency adj(tets);
  const CandidateOptions co{options.min_quality, options.max_warp_degrees};
  std::vector<Candidate> cand = hex_candidates(adj, co);
  stats.hex_candidates = cand.size();
  // The selection needs no tet lists (conflicts come from the shared vertices): the candidates come without them, and
  // the chosen hexes find theirs again below (at a million cells, 6.8 M candidates for 0.87 M chosen).
  stats.seconds_candidates = seconds_since(clock);
  report(options.progress, 0.3);

  // Hexes first (greedy, swaps, iterated search): the priority of Gmsh's levels.
  const Conflicts conflicts(cand);
  stats.seconds_conflicts = seconds_since(clock);
  report(options.progress, 0.4);
  std::vector<double> weight(cand.size());
  for (std::size_t i = 0; i < cand.size(); ++i) weight[i] = weight_of(cand[i], options.weight);
  // The hexes the conformity gave back are left out of the next selection: their quads could not be closed, and the
  // selection finds others around them that can be (docs/benchmarks.md, "A selection without the hexes given back").
  std::vector<char> given_back(cand.size(), 0);
  const RecombineStats before_selection = stats;
  MixedMesh out;
  for (int selection = 0;; ++selection) {
    std::vector<std::size_t> picked;
    std::vector<Candidate> cells = select_cells(adj, co, conflicts, weight, given_back, cand, options, stats, picked);
    std::vector<char> kept(cells.size(), 1);
    clock = std::chrono::steady_clock::now();
    out = conform(adj, cells, kept, options, stats);
    stats.seconds_conformity += seconds_since(clock);
    std::size_t newly = 0;
    for (std::size_t j = 0; j < picked.size(); ++j) {
      if (!kept[j] && !given_back[picked[j]]) given_back[picked[j]] = 1, ++newly;
      cand[picked[j]] = std::move(cells[j]);  // the chosen hexes back among the candidates
    }
    if (selection == options.reselections || newly == 0) break;
    // The next selection's figures replace this one's; the times add up.
    const RecombineStats times = stats;
    stats = before_selection;
    stats.seconds_selection = times.seconds_selection, stats.seconds_candidates = times.seconds_candidates;
    stats.seconds_conformity = times.seconds_conformity;
  }
  if (stats_out) *stats_out = stats;
  return out;
}

}  // namespace hexdom
