// The pipeline against TetGen alone on its own final points, in one run: `hexdom mesh` at each size, then TetGen's
// own tetrahedralize() and hexdom's driver of it (src/tetgen_run.cpp) on the boundary and the inserted points the
// run gave TetGen. Prints one Markdown row per size: points, tets, the pipeline's time and its TetGen stage, both
// TetGen runs, and the pipeline's time over TetGen alone (the "cost against the floor").
// Usage: hexdom_bench_tetgen SURFACE SIZE [SIZE ...]   (the pipeline on one thread and on all, TetGen on one; the
// worker process is TetGen's in both)
#include <tbb/global_control.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "hexdom/heap.hpp"
#include "hexdom/io.hpp"
#include "hexdom/pipeline.hpp"
#include "hexdom/tetrahedralize.hpp"

namespace {

double seconds_of(const hexdom::Surface& boundary, const std::vector<hexdom::Point>& interior, bool stock,
                  std::size_t* tets) {
  hexdom::TetgenOptions o;
  o.refine = false;
  o.interior_points = interior;
  o.stock_tetgen = stock;
  const auto t0 = std::chrono::steady_clock::now();
  *tets = hexdom::tetrahedralize(boundary, o).mesh.tets.size();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hexdom;
  if (argc < 3) {
    std::fprintf(stderr, "usage: hexdom_bench_tetgen SURFACE SIZE [SIZE ...]\n");
    return 2;
  }
  map_large_buffers_separately();  // as the CLI does
  const Surface input = read_surface(argv[1]);
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  std::printf(
      "| h | points | tets | pipeline s | its TetGen stage s | TetGen alone s | hexdom's driver s | "
      "pipeline / TetGen alone | pipeline, %d threads s | its ratio |\n|---|---|---|---|---|---|---|---|---|---|\n",
      cores);
  for (int a = 2; a < argc; ++a) {
    Surface boundary;
    std::vector<Point> interior;
    MeshOptions options;
    options.size = std::atof(argv[a]);
    options.before_tetgen = [&](const Surface& b, const std::vector<Point>& p) { boundary = b, interior = p; };
    // The pipeline on one thread, then on all (the CLI's default): the same mesh, the same points for TetGen.
    auto timed_run = [&](int threads, MeshResult& run) {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
      const auto t0 = std::chrono::steady_clock::now();
      run = mesh(input, options);
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    MeshResult run, run_all;
    const double total = timed_run(1, run);
    const double total_all = timed_run(cores, run_all);
    const double stage = hexdom::seconds_of(run.timings, Stage::tetrahedralize);
    std::size_t tets_stock = 0, tets_ours = 0;
    const double stock = seconds_of(boundary, interior, true, &tets_stock);
    const double ours = seconds_of(boundary, interior, false, &tets_ours);
    if (tets_stock != tets_ours)
      std::fprintf(stderr, "note: %zu tets by TetGen alone, %zu by the driver\n", tets_stock, tets_ours);
    std::printf("| %g | %zu | %zu | %.2f | %.2f | %.2f | %.2f | %.1f | %.2f | %.1f |\n", options.size,
                boundary.points.size() + interior.size(), tets_ours, total, stage, stock, ours, total / stock,
                total_all, total_all / stock);
    std::fflush(stdout);
  }
}
