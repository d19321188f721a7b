// Frame-field smoothing benchmark: background meshes of a surface at several sizes; per sweep (smoothness + rotation
// averaging) the time of the first sweep (every node visited) and the mean over the pipeline's 20, with 1 thread and
// with all, and the share of the nodes the 20 visited. Usage: hexdom_bench_field SURFACE h [h ...]
#include <tbb/global_control.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "hexdom/cross_field.hpp"
#include "hexdom/features.hpp"
#include "hexdom/frame_field.hpp"
#include "hexdom/io.hpp"
#include "hexdom/validate.hpp"

int main(int argc, char** argv) {
  using namespace hexdom;
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s SURFACE h [h ...]\n", argv[0]);
    return 2;
  }
  const Surface s = read_valid_surface(argv[1]);
  const FeatureGraph f = detect_features(s);
  const SurfaceCrossField c = solve_cross_field(s, f);
  std::printf(
      "| h | nodes | threads | first sweep ms | ns per node | mean of 20 ms | ns per node | visited |\n"
      "|---|---|---|---|---|---|---|---|\n");
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  for (int a = 2; a < argc; ++a) {
    FrameFieldOptions o;
    o.size = std::atof(argv[a]);
    o.iterations = 0;
    const FrameField base = build_frame_field(s, f, c, o);
    for (int threads : {1, cores}) {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
      FrameField field = base;
      FrameSmoother smoother(field, o);
      const int sweeps = 20;
      double first = 0, visited = 0;
      const auto t0 = std::chrono::steady_clock::now();
      for (int i = 0; i < sweeps; ++i) {
        smoother.sweep();
        if (i == 0) first = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        visited += static_cast<double>(smoother.visited());
      }
      const double per = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / sweeps;
      const double nodes = static_cast<double>(field.frame.size());
      std::printf("| %g | %zu | %d | %.1f | %.0f | %.1f | %.0f | %.0f %% |\n", o.size, field.frame.size(), threads,
                  1e3 * first, 1e9 * first / nodes, 1e3 * per, 1e9 * per / nodes, 100 * visited / (sweeps * nodes));
      std::fflush(stdout);
    }
  }
}
