#include "hexdom/pipeline_files.hpp"

#include <chrono>
#include <filesystem>

#include "hexdom/error.hpp"
#include "hexdom/io.hpp"
#include "hexdom/tet_mesh.hpp"

namespace hexdom {

namespace {

// Runs `call` after reading with `read`, the read timed as the first stage of the result.
template <class Read, class Call>
auto read_then(Read read, Call call) {
  const auto start = std::chrono::steady_clock::now();
  auto input = read();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  auto result = call(input);
  result.timings.insert(result.timings.begin(), StageTime{Stage::read, seconds});
  return result;
}

}  // namespace

MeshResult mesh_file(const std::string& input, const std::string& output, const MeshOptions& options,
                     const WriteOptions& write, const Progress& progress) {
  if (progress) progress("reading " + input, -1.0);
  MeshResult r = read_then([&] { return read_surface(input); },
                           [&](const Surface& s) { return mesh(s, options, progress, input); });
  if (!output.empty()) write_mesh_result(r, output, write);
  return r;
}

void write_mesh_result(const MeshResult& r, const std::string& output, const WriteOptions& write) {
  WriteOptions w = write;
  w.point_data.push_back({"order", 1, r.point_order});
  w.point_data.push_back({"smoothness", 1, r.point_smoothness});
  write_mesh(r.mesh, output, w);
}

FieldResult field_file(const std::string& input, const FieldOptions& options, const Progress& progress) {
  if (progress) progress("reading " + input, -1.0);
  return read_then([&] { return read_surface(input); },
                   [&](const Surface& s) { return field(s, options, progress, input); });
}

SurfaceResult surface_file(const std::string& input, const std::string& output, const SurfaceOptions& options) {
  SurfaceResult run =
      read_then([&] { return read_surface(input); }, [&](const Surface& s) { return resample(s, options, input); });
  const ResampledBoundary& r = run.result;
  if (!r.resampled && !r.remeshed) return run;
  std::vector<PointArray> pd{{"smoothness", 1, r.smoothness}, {"order", 1, {}}};
  for (int k : r.order) pd[1].values.push_back(k);
  std::vector<CellArray> cd{{"patch", {}}};
  for (int p : r.surface.patch) cd[0].values.push_back(p);
  write_surface(r.surface, output, pd, cd);
  return run;
}

RecombineResult recombine_file(const std::string& input, const std::string& output, const RecombineRunOptions& options,
                               const WriteOptions& write, const Progress& progress) {
  if (progress) progress("reading " + input, -1.0);
  GroupNames patch_names, region_names;  // the input's, for the output's groups
  RecombineResult r = read_then(
      [&] {
        const MixedMesh m = read_mesh(input);
        patch_names = m.patch_names, region_names = m.region_names;
        return tet_mesh_of(m, input);
      },
      [&](const TetMesh& t) {
        try {
          return recombine_tets(t, options, progress);
        } catch (const Error& e) {
          throw named(input, e);
        }
      });
  r.mesh.patch_names = std::move(patch_names), r.mesh.region_names = std::move(region_names);
  write_mesh(r.mesh, output, write);
  return r;
}

std::string write_field(const FieldResult& r, const std::string& path) {
  const FrameField& f = r.field;
  const std::size_t n = f.frame.size();
  std::vector<PointArray> arrays{{"u", 3, {}},        {"v", 3, {}},       {"w", 3, {}}, {"smoothness", 1, f.smoothness},
                                 {"size", 1, f.size}, {"boundary", 1, {}}};
  for (std::size_t v = 0; v < n; ++v) {
    const auto a = axes(f.frame[v]);
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) arrays[k].values.push_back(a[k][c]);
    arrays[5].values.push_back(f.boundary[v]);
  }
  WriteOptions w;
  w.point_data = std::move(arrays);
  write_mesh(to_mixed_mesh(f.mesh), path, w);

  const std::size_t m = r.surface.points.size();
  std::vector<PointArray> sp{{"cross_d1", 3, {}},
                             {"cross_d2", 3, {}},
                             {"normal", 3, {}},
                             {"smoothness", 1, r.cross.smoothness},
                             {"feature", 1, {}}};
  for (std::size_t v = 0; v < m; ++v) {
    for (int c = 0; c < 3; ++c) sp[0].values.push_back(r.cross.d1[v][c]);
    for (int c = 0; c < 3; ++c) sp[1].values.push_back(r.cross.d2[v][c]);
    for (int c = 0; c < 3; ++c) sp[2].values.push_back(r.cross.normal[v][c]);
    sp[4].values.push_back(r.features.is_corner[v] ? 2 : r.features.on_feature[v] ? 1 : 0);
  }
  std::vector<CellArray> cells{{"patch", {}}};
  for (int p : r.features.patch) cells[0].values.push_back(p);
  std::filesystem::path sfile(path);
  sfile.replace_filename(sfile.stem().string() + "_surface.vtu");
  write_surface(r.surface, sfile.string(), sp, cells);
  return sfile.string();
}

}  // namespace hexdom
