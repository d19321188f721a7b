// Recombination benchmark: a jittered lattice of n^3 cells, tetrahedralized by TetGen, recombined with 1 and with
// all threads. Prints one Markdown row per run: tets, candidates, candidates per second and per core, the time of
// each stage, peak memory. Usage: hexdom_bench_recombine N [N ...]
#include <sys/resource.h>
#include <tbb/global_control.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "../tests/lattice.hpp"
#include "hexdom/recombine.hpp"
#include "hexdom/stats.hpp"

int main(int argc, char** argv) {
  using namespace hexdom;
  std::printf(
      "| cells | threads | tets | hex cand. | prism cand. | cand./s/core | candidates s | conflicts s | selection s | "
      "conformity s | total s | hex # %% | hex vol %% | peak MB "
      "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  for (int a = 1; a < argc; ++a) {
    const int n = std::atoi(argv[a]);
    const TetMesh tets = lattice::jittered(n, 0.05, 1);
    for (int threads : {1, cores}) {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
      RecombineStats st;
      const auto t0 = std::chrono::steady_clock::now();
      const MixedMesh out = recombine(tets, {}, &st);
      const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const MeshStats s = compute_stats(out);
      rusage ru{};
      getrusage(RUSAGE_SELF, &ru);
      const double per_core = (st.hex_candidates + st.prism_candidates) / st.seconds_candidates / threads;
      std::printf("| %d³ | %d | %zu | %zu | %zu | %.0f | %.2f | %.2f | %.2f | %.2f | %.2f | %.1f | %.2f | %.0f |\n", n,
                  threads, tets.tets.size(), st.hex_candidates, st.prism_candidates, per_core, st.seconds_candidates,
                  st.seconds_conflicts, st.seconds_selection, st.seconds_conformity, total, 100 * s.hex_ratio_number,
                  100 * s.hex_ratio_volume, ru.ru_maxrss / 1024.0);
      std::fflush(stdout);
    }
  }
}
