#include "hexdom/pipeline.hpp"

#include <chrono>
#include <cmath>

#include "hexdom/error.hpp"
#include "hexdom/io.hpp"
#include "hexdom/recombine.hpp"
#include "hexdom/tet_mesh.hpp"
#include "hexdom/tetrahedralize.hpp"

namespace hexdom {

namespace {

class Stopwatch {
 public:
  explicit Stopwatch(std::vector<StageTime>& log) : log_(log), start_(std::chrono::steady_clock::now()) {}
  void lap(const std::string& stage) {
    const auto now = std::chrono::steady_clock::now();
    log_.push_back({stage, std::chrono::duration<double>(now - start_).count()});
    start_ = now;
  }

 private:
  std::vector<StageTime>& log_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

MeshResult mesh_file(const std::string& input, const MeshOptions& options, const Progress& progress) {
  auto say = [&](const std::string& s) {
    if (progress) progress(s);
  };
  MeshResult r;
  Stopwatch clock(r.timings);

  say("reading " + input);
  CheckOptions check;
  check.feature_angle = options.feature_angle;
  const Surface surface = read_valid_surface(input, &r.surface, check);
  clock.lap("read and validate");

  r.size = options.size > 0 ? options.size : r.surface.box.diagonal() / default_size_divisor;
  if (!(r.size > 0) || !std::isfinite(r.size)) throw Error(ExitCode::usage, "mesh size must be positive");

  // Until the frame-field point insertion lands, the interior points are TetGen's own quality refinement at the
  // target size, and the boundary is the input surface as it is: the recombination then finds what hexes it can.
  say("tetrahedralizing");
  TetgenOptions tetgen;
  tetgen.max_volume = std::pow(r.size, 3) / (6.0 * std::sqrt(2.0));  // a regular tet of edge h
  TetgenResult tets = tetrahedralize(surface, tetgen);
  r.steiner_points = tets.steiner_points;
  clock.lap("tetrahedralize");

  say("recombining " + std::to_string(tets.mesh.tets.size()) + " tetrahedra");
  r.mesh = recombine(tets.mesh, options.recombine, &r.recombination);
  clock.lap("recombine");
  r.stats = compute_stats(r.mesh);
  clock.lap("statistics");
  return r;
}

MeshResult recombine_file(const std::string& input, const RecombineOptions& options, const Progress& progress) {
  MeshResult r;
  Stopwatch clock(r.timings);
  if (progress) progress("reading " + input);
  const TetMesh tets = tet_mesh_of(read_mesh(input), input);
  clock.lap("read");
  if (progress) progress("recombining " + std::to_string(tets.tets.size()) + " tetrahedra");
  r.mesh = recombine(tets, options, &r.recombination);
  clock.lap("recombine");
  r.stats = compute_stats(r.mesh);
  clock.lap("statistics");
  return r;
}

}  // namespace hexdom
