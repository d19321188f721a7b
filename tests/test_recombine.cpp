#include <gtest/gtest.h>

#include <map>
#include <set>

#include <tbb/global_control.h>

#include "cli_runner.hpp"
#include "fixtures.hpp"
#include "hexdom/error.hpp"
#include "hexdom/io.hpp"
#include "hexdom/quality.hpp"
#include "hexdom/recombine.hpp"
#include "hexdom/validate.hpp"
#include "invariants.hpp"
#include "lattice.hpp"
#include "recombine/internal.hpp"

using namespace hexdom;
using namespace hexdom::recombination;

namespace {

std::size_t count(const MixedMesh& m, CellType t) {
  return static_cast<std::size_t>(
      std::count_if(m.cells.begin(), m.cells.end(), [&](const Cell& c) { return c.type == t; }));
}

// The paper's Fig. 2: a cube made of 2x2x2 cubes, each split into tets. Greedy and exact both find all 8.
TEST(Recombine, PaperFigure2EightHexes) {
  const TetMesh tets = lattice::six_tet_cubes(2);
  RecombineStats st;
  const MixedMesh out = recombine(tets, {}, &st);
  EXPECT_EQ(count(out, CellType::hex), 8u);
  EXPECT_EQ(out.cells.size(), 8u);
  lattice::expect_valid_recombination(out, tets);
  EXPECT_EQ(out.boundary.size(), 24u);  // all boundary quads

  const Adjacency adj(tets);
  const std::vector<Candidate> cand = hex_candidates(adj, {0.3, 20.0});
  const ConflictGraph g = conflict_graph(cand);
  std::vector<double> w(cand.size());
  for (std::size_t i = 0; i < cand.size(); ++i) w[i] = cand[i].quality;
  const auto greedy = greedy_select(Conflicts(cand), w, std::vector<char>(cand.size(), 0));
  const auto exact = exact_select(g, std::vector<double>(cand.size(), 1.0));
  EXPECT_EQ(std::count(greedy.begin(), greedy.end(), 1), 8);
  EXPECT_EQ(std::count(exact.begin(), exact.end(), 1), 8);
}

// A square pyramid cut into two tets along its base's diagonal: the two boundary triangles of the base make a quad of
// one patch and the tets share their apex, so at the default level they are one pyramid; with the base folded past
// the limit, or at the hex-prism level, or with --min-quality 1, they stay tets. The invariants hold either way.
TEST(Recombine, BoundaryTetPairsBecomePyramids) {
  auto split_pyramid = [](double lift) {
    TetMesh m;
    m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, lift}, {0, 1, 0}, {0.5, 0.5, 0.7}};
    m.tets = {{0, 1, 2, 4}, {0, 2, 3, 4}};
    m.boundary = {{0, 2, 1}, {0, 3, 2}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
    m.boundary_patch = {1, 1, 2, 3, 4, 5};
    return m;
  };
  const TetMesh flat = split_pyramid(0.0);
  RecombineStats st;
  const MixedMesh out = recombine(flat, {}, &st);
  ASSERT_EQ(out.cells.size(), 1u);
  EXPECT_EQ(out.cells[0].type, CellType::pyramid);
  EXPECT_EQ(st.boundary_pyramids, 1u);
  const MeshStats s = lattice::expect_valid_recombination(out, flat);
  EXPECT_EQ(s.boundary_quads, 1u);
  EXPECT_NEAR(s.volume, 0.7 / 3, 1e-12);
  RecombineOptions no_pyramids;
  no_pyramids.level = RecombineLevel::hex_prism;
  EXPECT_EQ(recombine(flat, no_pyramids).cells.size(), 2u);
  RecombineOptions all_tets;
  all_tets.min_quality = 1;
  EXPECT_EQ(recombine(flat, all_tets).cells.size(), 2u);
  // One base corner lifted by 0.6: the base folds by 42.7 degrees across one diagonal — within the default 45,
  // past a limit of 40.
  const TetMesh folded = split_pyramid(0.6);
  EXPECT_EQ(recombine(folded, {}, &st).cells.size(), 1u);
  EXPECT_EQ(st.boundary_pyramids, 1u);
  RecombineOptions forty;
  forty.max_warp_degrees = 40;
  const MixedMesh kept = recombine(folded, forty, &st);
  EXPECT_EQ(kept.cells.size(), 2u);
  EXPECT_EQ(st.boundary_pyramids, 0u);
  lattice::expect_valid_recombination(kept, folded);
}

// A unit cube as six tets around its diagonal 0-6 (a hex), on three tets that fan around its bottom face's diagonal
// 0-2 down to two points below: the hex's bottom quad faces two tets with different apexes and one tet between
// them; the three become a pyramid and two tets (no new point), and the mesh conforms.
TEST(Recombine, FanOfThreeTetsClosesAQuad) {
  TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},        {0, 0, 1},
              {1, 0, 1}, {1, 1, 1}, {0, 1, 1}, {0.7, 0.3, -0.6}, {0.3, 0.7, -0.6}};
  m.tets = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6},
            {0, 5, 1, 6}, {0, 2, 1, 8}, {0, 2, 8, 9}, {0, 2, 9, 3}};
  for (Tet& t : m.tets) {
    const Point& a = m.points[t[0]];
    if (det3(m.points[t[1]] - a, m.points[t[2]] - a, m.points[t[3]] - a) < 0) std::swap(t[0], t[1]);
  }
  // The faces of one tet only, outward (the tet's fourth vertex behind), each its own patch except the cube's.
  std::map<Key3, std::pair<int, int>> seen;  // sorted face -> (count, tet)
  for (int t = 0; t < static_cast<int>(m.tets.size()); ++t)
    for (int k = 0; k < 4; ++k) {
      Key3 f{m.tets[t][(k + 1) % 4], m.tets[t][(k + 2) % 4], m.tets[t][(k + 3) % 4]};
      std::sort(f.begin(), f.end());
      auto& e = seen[f];
      e.first++, e.second = t;
    }
  int patch = 10;
  for (const auto& [f, e] : seen) {
    if (e.first != 1) continue;
    Triangle tri{f[0], f[1], f[2]};
    int far = 0;
    for (int v : m.tets[e.second])
      if (v != f[0] && v != f[1] && v != f[2]) far = v;
    const Point& a = m.points[tri[0]];
    if (det3(m.points[tri[1]] - a, m.points[tri[2]] - a, m.points[far] - a) > 0) std::swap(tri[1], tri[2]);
    m.boundary.push_back(tri);
    const bool cube = f[2] < 8 && !(m.points[f[0]][2] == 0 && m.points[f[1]][2] == 0 && m.points[f[2]][2] == 0);
    int side = patch++;
    for (int axis = 0; axis < 3 && cube; ++axis)
      for (double at : {0.0, 1.0})
        if (m.points[f[0]][axis] == at && m.points[f[1]][axis] == at && m.points[f[2]][axis] == at)
          side = 2 * axis + (at > 0);
    m.boundary_patch.push_back(side);
  }
  RecombineStats st;
  const MixedMesh out = recombine(m, {}, &st);
  EXPECT_EQ(st.closing_stars, 1u);
  EXPECT_EQ(st.closing_vertex_stars, 1u);  // on the fan: one of the two points below
  ASSERT_EQ(out.cells.size(), 4u);
  std::map<CellType, int> types;
  for (const Cell& c : out.cells) types[c.type]++;
  EXPECT_EQ(types[CellType::hex], 1);
  EXPECT_EQ(types[CellType::pyramid], 1);
  EXPECT_EQ(types[CellType::tet], 2);
  EXPECT_EQ(out.points.size(), m.points.size());  // no new point
  lattice::expect_valid_recombination(out, m);
}

// An octahedron cut into four tets around its vertical diagonal: two pyramids on its square; with the square folded
// past the limit, four tets.
TEST(Recombine, OctahedronOfFourTetsBecomesTwoPyramids) {
  auto octahedron = [](double lift) {
    TetMesh m;
    m.points = {{1, 0, 0}, {0, 1, lift}, {-1, 0, 0}, {0, -1, lift}, {0, 0, 1}, {0, 0, -1}};
    for (int k = 0; k < 4; ++k) {
      const int a = k, b = (k + 1) % 4;
      m.tets.push_back({a, b, 4, 5});
      m.boundary.push_back({a, b, 4});
      m.boundary.push_back({b, a, 5});
    }
    for (Tet& t : m.tets) {  // positive
      const Point& p0 = m.points[t[0]];
      if (det3(m.points[t[1]] - p0, m.points[t[2]] - p0, m.points[t[3]] - p0) < 0) std::swap(t[2], t[3]);
    }
    m.boundary_patch.assign(m.boundary.size(), 1);
    return m;
  };
  const TetMesh flat = octahedron(0.0);
  RecombineStats st;
  const MixedMesh out = recombine(flat, {}, &st);
  ASSERT_EQ(out.cells.size(), 2u);
  EXPECT_EQ(count(out, CellType::pyramid), 2u);
  EXPECT_EQ(st.octahedron_pyramids, 1u);
  const MeshStats s = lattice::expect_valid_recombination(out, flat);
  EXPECT_NEAR(s.volume, 4.0 / 3, 1e-12);
  const TetMesh folded = octahedron(0.5);  // the square folds by 53 degrees along one diagonal
  const MixedMesh kept = recombine(folded, {}, &st);
  EXPECT_EQ(kept.cells.size(), 4u);
  lattice::expect_valid_recombination(kept, folded);
}

// Every labelling of 8 vertices whose hex edges are mesh edges, by depth-first search with no pruning and no
// symmetry breaking, checked by the same tiling test: the enumeration must find exactly the same set of hexes.
std::set<std::array<int, 8>> brute_force_hexes(const Adjacency& adj, const CandidateOptions& o) {
  std::set<std::array<int, 8>> found;
  const int earlier[8][3] = {{-1, -1, -1}, {0, -1, -1}, {1, -1, -1}, {0, 2, -1},
                             {0, -1, -1},  {1, 4, -1},  {2, 5, -1},  {3, 4, 6}};
  std::array<int, 8> v{};
  Candidate c;
  const int n = static_cast<int>(adj.mesh().points.size());
  auto dfs = [&](auto&& self, int k) -> void {
    if (k == 8) {
      if (make_candidate(adj, CellType::hex, v, o, c)) {
        std::array<int, 8> key = v;
        std::sort(key.begin(), key.end());
        found.insert(key);
      }
      return;
    }
    const int from = earlier[k][0];
    const int* b = k == 0 ? nullptr : adj.neighbours_begin(v[from]);
    const int* e = k == 0 ? nullptr : adj.neighbours_end(v[from]);
    const int count = k == 0 ? n : static_cast<int>(e - b);
    for (int i = 0; i < count; ++i) {
      const int x = k == 0 ? i : b[i];
      if (std::find(v.begin(), v.begin() + k, x) != v.begin() + k) continue;
      bool ok = true;
      for (int j = 1; j < 3 && ok; ++j)
        if (earlier[k][j] >= 0) ok = adj.edge(x, v[earlier[k][j]]);
      if (!ok) continue;
      v[k] = x;
      self(self, k + 1);
    }
  };
  dfs(dfs, 0);
  return found;
}

TEST(Recombine, EnumerationMatchesBruteForce) {
  for (unsigned seed : {1u, 2u, 3u}) {
    for (double min_q : {0.3, 0.05}) {
      const TetMesh tets = lattice::jittered(2, 0.2, seed);
      const Adjacency adj(tets);
      const CandidateOptions o{min_q, 40.0};
      const std::vector<Candidate> cand = hex_candidates(adj, o);
      std::set<std::array<int, 8>> mine;
      for (const Candidate& c : cand) {
        std::array<int, 8> key = c.v;
        std::sort(key.begin(), key.end());
        EXPECT_TRUE(mine.insert(key).second) << "a hex found twice";
      }
      EXPECT_EQ(mine, brute_force_hexes(adj, o)) << "seed " << seed << " min quality " << min_q;
      EXPECT_GE(mine.size(), 8u);
    }
  }
}

// A jittered 12^3-point lattice (jitter 5 % of the spacing) tetrahedralized by TetGen: nearly all of it recombines
// into hexahedra, conforming. TetGen's Delaunay tets cross a few lattice cells (seed 1: 24 of 1331 cells cannot be
// tiled by any hex), so the floor is stated per seed and on the mean of four seeds.
TEST(Recombine, JitteredLatticeIsAlmostAllHexes) {
  double sum = 0;
  for (unsigned seed : {1u, 2u, 3u, 4u}) {
    const TetMesh tets = lattice::jittered(11, 0.05, seed);
    RecombineStats st;
    const MixedMesh out = recombine(tets, {}, &st);
    const MeshStats s = lattice::expect_valid_recombination(out, tets);
    EXPECT_GE(s.hex_ratio_volume, 0.97) << "seed " << seed;
    EXPECT_NEAR(s.volume, 11.0 * 11 * 11, 1e-6);
    sum += s.hex_ratio_volume;
    std::printf(
        "jittered lattice 12^3, seed %u: %zu tets -> %zu hex candidates, %zu hexes (greedy %zu, +%zu by "
        "swaps), hex ratio %.1f %% by number, %.2f %% by volume; %zu given back, %zu pyramids, %zu stars, "
        "%zu remeshed\n",
        seed, st.tets_in, st.hex_candidates, st.selected_hexes, st.greedy_hexes, st.hexes_from_local_search,
        100 * s.hex_ratio_number, 100 * s.hex_ratio_volume, st.dropped_for_conformity, st.closing_pyramids,
        st.closing_stars, st.remeshed_cavities);
  }
  EXPECT_GE(sum / 4, 0.98);
}

// Two solids meeting on the diagonal plane x = y of a 3 x 3 x 3 block of six-tet cubes (each diagonal cube's tets
// split three and three by it): no cell crosses the plane, so the nine cubes it cuts become two prisms each and the
// others hexahedra, every cell in the region of its tets; conforming across the plane. One region: 27 hexahedra.
TEST(Recombine, CellsStayInTheirRegion) {
  TetMesh tets = lattice::six_tet_cubes(3);
  EXPECT_EQ(count(recombine(tets, {}), CellType::hex), 27u);
  for (const Tet& t : tets.tets) {
    double side = 0;
    for (int v : t) side += tets.points[v][0] - tets.points[v][1];
    tets.region.push_back(side > 0 ? 1 : 0);
  }
  const MixedMesh out = recombine(tets, {});
  lattice::expect_valid_recombination(out, tets);
  EXPECT_EQ(count(out, CellType::hex), 18u);
  EXPECT_EQ(count(out, CellType::prism), 18u);
  EXPECT_EQ(out.cells.size(), 36u);
  for (const Cell& c : out.cells)
    for (int k = 0; k < node_count(c.type); ++k) {
      const double side = out.points[c.v[k]][0] - out.points[c.v[k]][1];
      EXPECT_TRUE(c.region == 1 ? side >= 0 : side <= 0) << "a cell of region " << c.region << " crosses x = y";
    }
}

// A tet mesh file with two volume groups (a .msh's physical volumes): `hexdom recombine` keeps them apart and keeps
// their names — the same cells as the regions given in memory, the groups' volumes the two halves of the block.
TEST(Recombine, AFilesVolumeGroupsStayApart) {
  const TetMesh tets = lattice::six_tet_cubes(3);
  MixedMesh in = to_mixed_mesh(tets);
  for (Cell& c : in.cells) {
    double side = 0;
    for (int k = 0; k < 4; ++k) side += in.points[c.v[k]][0] - in.points[c.v[k]][1];
    c.region = side > 0 ? 1 : 0;
  }
  in.region_names = {{0, "left"}, {1, "right"}};
  const std::string dir = ::testing::TempDir(), file = dir + "two_groups.msh", out = dir + "two_groups_out.msh";
  write_mesh(in, file);
  const TetMesh read = tet_mesh_of(read_mesh(file), file);
  ASSERT_EQ(read.region.size(), read.tets.size());
  const CommandResult r = run_hexdom("-q recombine " + file + " -o " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  const MixedMesh m = read_mesh(out);
  EXPECT_EQ(count(m, CellType::hex), 18u);
  EXPECT_EQ(count(m, CellType::prism), 18u);
  EXPECT_EQ(m.region_names.at(0), "left");
  EXPECT_EQ(m.region_names.at(1), "right");
  std::map<int, double> volume;
  for (const Cell& c : m.cells) volume[c.region] += cell_volume(m, c);
  ASSERT_EQ(volume.size(), 2u);
  EXPECT_NEAR(volume[0], 13.5, 1e-9);
  EXPECT_NEAR(volume[1], 13.5, 1e-9);
}

// TetGen's refinement of the cube: with a low quality floor its tets give many overlapping candidates.
TetMesh refined_cube_tets() {
  const Surface cube = read_valid_surface(fixtures::data("paper/cube_h0.1.stl"));
  TetgenOptions to;
  to.max_volume = 2e-3;
  return tetrahedralize(cube, to).mesh;
}
const CandidateOptions loose{0.1, 40.0};

// Closing the open quads of TetGen's unstructured tets of the cube: the stars centred on a vertex of their cavity
// add no point (each other star adds its centre), and the result is valid and conforming.
TEST(Recombine, StarsOnAVertexAddNoPoint) {
  const TetMesh tets = refined_cube_tets();
  RecombineStats st;
  const MixedMesh out = recombine(tets, {}, &st);
  lattice::expect_valid_recombination(out, tets);
  std::printf("refined cube: %zu pyramids, %zu stars (%zu on a vertex), %zu remeshed, %zu given back\n",
              st.closing_pyramids, st.closing_stars, st.closing_vertex_stars, st.remeshed_cavities,
              st.dropped_for_conformity);
  EXPECT_GT(st.closing_vertex_stars, 0u);
  EXPECT_LE(st.closing_vertex_stars, st.closing_stars);
  EXPECT_EQ(out.points.size(), tets.points.size() + st.closing_stars - st.closing_vertex_stars + st.remesh_points);
}

// The conflict graphs of three runs of 60 hex candidates of TetGen's unstructured tets of the cube (small enough for
// the exact search): f(first candidate, the candidates, their graph, their conflicts, their qualities).
template <class F>
void for_each_small_conflict_graph(F f) {
  const TetMesh tets = refined_cube_tets();
  const Adjacency adj(tets);
  const std::vector<Candidate> cand = hex_candidates(adj, loose);
  ASSERT_GE(cand.size(), 180u);
  for (int start = 0; start + 60 <= 180; start += 60) {
    const std::vector<Candidate> part(cand.begin() + start, cand.begin() + start + 60);
    std::vector<double> q(part.size());
    for (std::size_t i = 0; i < part.size(); ++i) q[i] = part[i].quality;
    f(start, part, conflict_graph(part), Conflicts(part), q);
  }
}

void expect_independent(const ConflictGraph& g, const std::vector<char>& chosen) {
  for (std::size_t i = 0; i + 1 < g.off.size(); ++i)
    for (std::size_t k = g.off[i]; k < g.off[i + 1]; ++k) EXPECT_FALSE(chosen[i] && chosen[g.adj[k]]);
}

// Maximal: every candidate left out conflicts with a chosen one (none could simply be added).
void expect_maximal(const ConflictGraph& g, const std::vector<char>& chosen) {
  for (std::size_t i = 0; i + 1 < g.off.size(); ++i) {
    if (chosen[i]) continue;
    bool blocked = false;
    for (std::size_t k = g.off[i]; k < g.off[i + 1] && !blocked; ++k) blocked = chosen[g.adj[k]] != 0;
    EXPECT_TRUE(blocked) << "candidate " << i << " could be added";
  }
}

// Greedy against the exact maximum on conflict graphs of unstructured tets: how far from optimal the paper's
// heuristic is.
TEST(Recombine, GreedyIsCloseToTheExactMaximum) {
  long plain_total = 0, greedy_total = 0, exact_total = 0;
  for_each_small_conflict_graph([&](int start, const std::vector<Candidate>& part, const ConflictGraph& g,
                                    const Conflicts& conflicts, const std::vector<double>& q) {
    const std::vector<double> ones(part.size(), 1.0);
    const std::vector<char> none(part.size(), 0);
    std::vector<char> greedy = greedy_select(conflicts, q, none);
    const long g0 = std::count(greedy.begin(), greedy.end(), 1);
    improve_by_swaps(conflicts, ones, greedy, none, 100);
    const long g1 = std::count(greedy.begin(), greedy.end(), 1);
    const std::vector<char> exact = exact_select(g, ones);
    const long e = std::count(exact.begin(), exact.end(), 1);
    std::printf("cube, candidates %d-%d: %zu conflicts: greedy %ld, after swaps %ld, exact %ld\n", start, start + 59,
                g.edges(), g0, g1, e);
    EXPECT_LE(g1, e);
    expect_independent(g, exact);
    expect_independent(g, greedy);
    expect_maximal(g, greedy);
    plain_total += g0;
    greedy_total += g1;
    exact_total += e;
  });
  EXPECT_GT(greedy_total, plain_total);  // the swaps gain (23 / 23 / 24 -> 26 / 25 / 29)
  EXPECT_GE(static_cast<double>(greedy_total), 0.8 * static_cast<double>(exact_total));
}

// The iterated search from greedy + one pass of swaps: its gain as counted, never above the exact maximum, an
// independent and maximal set, and on these subgraphs the maximum itself (one pass of swaps stays one short on the
// third).
TEST(Recombine, IteratedSearchReachesTheExactMaximum) {
  long search_total = 0, exact_total = 0;
  for_each_small_conflict_graph([&](int start, const std::vector<Candidate>& part, const ConflictGraph& g,
                                    const Conflicts& conflicts, const std::vector<double>& q) {
    const std::vector<double> ones(part.size(), 1.0);
    const std::vector<char> none(part.size(), 0);
    std::vector<char> chosen = greedy_select(conflicts, q, none);
    improve_by_swaps(conflicts, ones, chosen, none, 1);
    const long s1 = std::count(chosen.begin(), chosen.end(), 1);
    const std::size_t gained = improve_by_iterated_search(conflicts, q, chosen, none, 4 * part.size(), 1);
    const long s2 = std::count(chosen.begin(), chosen.end(), 1);
    const std::vector<char> exact = exact_select(g, ones);
    const long e = std::count(exact.begin(), exact.end(), 1);
    std::printf("cube, candidates %d-%d: greedy + swaps %ld, iterated search %ld, exact %ld\n", start, start + 59, s1,
                s2, e);
    EXPECT_EQ(static_cast<long>(gained), s2 - s1);
    EXPECT_LE(s2, e);
    expect_independent(g, chosen);
    expect_maximal(g, chosen);
    search_total += s2;
    exact_total += e;
  });
  EXPECT_EQ(search_total, exact_total);
}

// Conflicts are found from the candidates at each vertex, never by comparing all pairs, and by the shape of the
// contact alone (sharing a tet is not tested: it always makes a contact compatible() refuses). On TetGen's
// overlapping candidates of the cube (hexes and prisms together) every pair is compared here against the full
// definition, sharing a tet included, and the greedy selection made with them must be independent and maximal.
TEST(Recombine, ConflictsFoundPerVertexAreAllThePairwiseOnes) {
  const TetMesh tets = refined_cube_tets();
  const Adjacency adj(tets);
  std::vector<Candidate> cand = hex_candidates(adj, loose);
  for (Candidate& c : cand) ASSERT_TRUE(make_candidate(adj, c.type, c.v, loose, c));  // their tets back
  std::vector<Candidate> prisms = prism_candidates(adj, loose);
  prisms.resize(std::min<std::size_t>(prisms.size(), 400));
  cand.insert(cand.end(), prisms.begin(), prisms.end());
  ASSERT_GE(cand.size(), 500u);
  const ConflictGraph g = conflict_graph(cand);
  const Conflicts conflicts(cand);
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < cand.size(); ++i) {
    std::vector<int> expected;
    for (std::size_t j = 0; j < cand.size(); ++j) {
      if (i == j) continue;
      bool share = false;
      for (int t : cand[i].tets()) share = share || std::count(cand[j].tets().begin(), cand[j].tets().end(), t) > 0;
      if (share || !compatible(cand[i], cand[j])) expected.push_back(static_cast<int>(j));
    }
    pairs += expected.size();
    const std::vector<int> row(g.adj.begin() + g.off[i], g.adj.begin() + g.off[i + 1]);
    EXPECT_EQ(row, expected) << "candidate " << i;
  }
  EXPECT_GT(pairs, cand.size());  // the candidates do overlap
  std::vector<double> q(cand.size());
  for (std::size_t i = 0; i < cand.size(); ++i) q[i] = cand[i].quality;
  std::size_t rejected = 0;
  const std::vector<char> chosen = greedy_select(conflicts, q, std::vector<char>(cand.size(), 0), &rejected);
  EXPECT_EQ(rejected + std::count(chosen.begin(), chosen.end(), 1), cand.size());
  for (std::size_t i = 0; i < cand.size(); ++i) {
    bool blocked = false;
    for (std::size_t k = g.off[i]; k < g.off[i + 1]; ++k) {
      EXPECT_FALSE(chosen[i] && chosen[g.adj[k]]);
      blocked = blocked || chosen[g.adj[k]];
    }
    EXPECT_TRUE(chosen[i] || blocked) << "candidate " << i << " was free and left out";
  }
}

TEST(Recombine, EveryLevelAndWeightGivesAValidMesh) {
  const TetMesh tets = lattice::jittered(4, 0.2, 7);
  for (RecombineLevel level : {RecombineLevel::hex, RecombineLevel::hex_prism, RecombineLevel::hex_prism_pyramid})
    for (SelectionWeight w : {SelectionWeight::quality, SelectionWeight::count, SelectionWeight::volume}) {
      RecombineOptions o;
      o.level = level;
      o.weight = w;
      const MixedMesh out = recombine(tets, o);
      lattice::expect_valid_recombination(out, tets);
      if (level == RecombineLevel::hex) EXPECT_EQ(count(out, CellType::prism), 0u);
    }
}

TEST(Recombine, WithoutConformityHangingQuadsAreCounted) {
  const TetMesh tets = lattice::jittered(4, 0.25, 3);
  RecombineOptions o;
  o.conformity = Conformity::none;
  RecombineStats st;
  const MixedMesh out = recombine(tets, o, &st);
  const MeshStats s = compute_stats(out);
  EXPECT_EQ(s.hanging_quads, st.hanging_quads);
  EXPECT_TRUE(s.valid());
}

// Real parts meshed by TetGen recombine into valid, conforming meshes.
TEST(Recombine, RealPartsRecombine) {
  for (const char* f : {"real/joint.off", "real/t20_data_gmsh.msh", "paper/cube_h0.1.stl"}) {
    SCOPED_TRACE(f);
    const Surface s = read_valid_surface(fixtures::data(f));
    TetgenOptions to;
    const TetMesh tets = tetrahedralize(s, to).mesh;
    RecombineStats st;
    const MixedMesh out = recombine(tets, {}, &st);
    const MeshStats ms = lattice::expect_valid_recombination(out, tets);
    std::printf("%s: %zu tets -> %zu hexes, %zu prisms, %zu pyramids, %zu tets; hex ratio %.1f %% / %.1f %%\n", f,
                st.tets_in, ms.by_type[3].count, ms.by_type[2].count, ms.by_type[1].count, ms.by_type[0].count,
                100 * ms.hex_ratio_number, 100 * ms.hex_ratio_volume);
  }
}

// A tet mesh written by Gmsh recombines without error.
TEST(Recombine, GmshTetMeshRecombines) {
  const MixedMesh file = read_mesh(fixtures::data("gmsh/cube_hemisphere_tets.msh"));
  const TetMesh tets = tet_mesh_of(file, "cube_hemisphere_tets.msh");
  EXPECT_EQ(tets.tets.size(), 4437u);
  RecombineStats st;
  const MixedMesh out = recombine(tets, {}, &st);
  const MeshStats ms = lattice::expect_valid_recombination(out, tets);
  std::printf(
      "Gmsh tets of the cube + half-sphere: %zu tets -> %zu hexes, %zu prisms, %zu pyramids, %zu tets; "
      "hex ratio %.1f %% / %.1f %%\n",
      st.tets_in, ms.by_type[3].count, ms.by_type[2].count, ms.by_type[1].count, ms.by_type[0].count,
      100 * ms.hex_ratio_number, 100 * ms.hex_ratio_volume);
}

// Gmsh's own Delaunay tets of the paper's case, on which Gmsh's recombination keeps 30.6 % of the volume in hexahedra
// with 6,282 quads hanging. Conforming, hexdom keeps 28.4 % with its closing cells above 0.1 (or the tets they
// replace) and 29.7 % with them from 0.02 — where grouping the open quads without their diagonal fans gave 435
// cells back (22.4 %), greedy + swaps without the iterated search kept 27.1 %, and giving back the worst cell of a
// group that cannot be closed, hex or prism, 26.3 %.
TEST(Recombine, GmshDelaunayTetsOfThePaperCase) {
  const MixedMesh file = read_mesh(fixtures::data("gmsh/cube_hemisphere_rtree_tets.msh"));
  const TetMesh tets = tet_mesh_of(file, "cube_hemisphere_rtree_tets.msh");
  ASSERT_EQ(tets.tets.size(), 30031u);
  for (const double closing : {defaults::closing_quality, 0.02}) {
    RecombineOptions o;
    o.closing_quality = closing;
    RecombineStats st;
    const MixedMesh out = recombine(tets, o, &st);
    const MeshStats ms = lattice::expect_valid_recombination(out, tets);
    std::size_t poor = 0;
    for (const Cell& c : out.cells) poor += scaled_jacobian(out, c) < 0.1;
    std::printf(
        "Gmsh's Delaunay tets, closing from %.2f: %zu hexes, %.1f %% / %.1f %%; %zu cells below 0.1; %zu given back, "
        "+%zu hexes by iterated search\n",
        closing, ms.by_type[3].count, 100 * ms.hex_ratio_number, 100 * ms.hex_ratio_volume, poor,
        st.dropped_for_conformity, st.hexes_from_iterated_search);
    EXPECT_GE(st.hexes_from_iterated_search, 50u);
    // Hundreds of cells given back, each undoing the closings of its quads: the points left are the kept
    // closings' own.
    EXPECT_GT(st.dropped_for_conformity, 100u);
    EXPECT_EQ(out.points.size(), tets.points.size() + st.closing_stars - st.closing_vertex_stars + st.remesh_points);
    // The input's points first and unmoved: removing the undone closings' points renumbers only those after them.
    EXPECT_TRUE(std::equal(tets.points.begin(), tets.points.end(), out.points.begin()));
    if (closing < 0.05) {
      EXPECT_GE(ms.hex_ratio_volume, 0.29);
      EXPECT_LE(st.dropped_for_conformity, 250u);
    } else {
      EXPECT_GE(ms.hex_ratio_volume, 0.28);
      EXPECT_LE(poor, out.cells.size() / 1000);
    }
  }
}

// The hexes the conformity gave back left out of a second selection: on Gmsh's Delaunay tets of the paper's case more
// hexes are kept, conforming, with no more cells below 0.1.
TEST(Recombine, ASelectionWithoutTheHexesGivenBackKeepsMore) {
  const MixedMesh file = read_mesh(fixtures::data("gmsh/cube_hemisphere_rtree_tets.msh"));
  const TetMesh tets = tet_mesh_of(file, "cube_hemisphere_rtree_tets.msh");
  std::size_t hexes[2], poor[2];
  double volume[2];
  for (int again : {0, 1}) {
    RecombineOptions o;
    o.reselections = again;
    const MixedMesh out = recombine(tets, o);
    const MeshStats ms = lattice::expect_valid_recombination(out, tets);
    hexes[again] = ms.by_type[3].count, volume[again] = ms.hex_ratio_volume, poor[again] = 0;
    for (const Cell& c : out.cells) poor[again] += scaled_jacobian(out, c) < 0.1;
    std::printf("Gmsh's Delaunay tets, %d selection(s) again: %zu hexes, %.1f %% of the volume, %zu below 0.1\n", again,
                hexes[again], 100 * volume[again], poor[again]);
  }
  EXPECT_GE(hexes[1], hexes[0] + 10);  // 1,316 -> 1,332
  EXPECT_GT(volume[1], volume[0]);
  EXPECT_LE(poor[1], poor[0]);
}

TEST(Recombine, BadInputIsRefused) {
  TetMesh t = lattice::six_tet_cubes(1);
  std::swap(t.tets[0][0], t.tets[0][1]);
  EXPECT_THROW(require_valid_tet_mesh(t, "x"), Error);
  EXPECT_THROW(require_valid_tet_mesh(TetMesh{}, "x"), Error);
  MixedMesh hex = fixtures::cube_hex();
  try {
    tet_mesh_of(hex, "hex.msh");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::invalid_geometry);
    EXPECT_NE(std::string(e.what()).find("not tetrahedra"), std::string::npos);
  }
}

}  // namespace

namespace {

// The same tets give the same mesh, whatever the thread count (candidates are found in parallel).
TEST(Recombine, DeterministicWhateverTheThreads) {
  const TetMesh tets = lattice::jittered(6, 0.1, 5);
  MixedMesh one, two;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = recombine(tets);
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    two = recombine(tets);
  }
  ASSERT_EQ(one.cells.size(), two.cells.size());
  ASSERT_EQ(one.points, two.points);
  for (std::size_t i = 0; i < one.cells.size(); ++i) {
    EXPECT_EQ(one.cells[i].type, two.cells[i].type);
    EXPECT_EQ(one.cells[i].v, two.cells[i].v);
  }
}

}  // namespace
