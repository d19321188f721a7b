// The Python module's compiled half, `hexdom._hexdom`: every command on paths or numpy arrays, its options parsed by
// the command line's own definitions (src/cli), the GIL released while the pipeline runs. python/hexdom/__init__.py
// turns keyword arguments into those options and failures into the exception classes.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <tbb/global_control.h>

#include <memory>

#include "cli/checks.hpp"
#include "cli/command_line.hpp"
#include "hexdom/error.hpp"
#include "hexdom/frame.hpp"
#include "hexdom/io.hpp"
#include "hexdom/pipeline_files.hpp"
#include "hexdom/quality.hpp"
#include "hexdom/report.hpp"

namespace py = pybind11;

namespace {

using hexdom::Error;
using hexdom::ExitCode;

// A C++ exception that carries a Python one raised inside a progress callback out of the pipeline.
struct PythonRaised {
  std::shared_ptr<py::error_already_set> error;
};

// The Python callback as the pipeline's Progress: called with the GIL taken; Ctrl-C and the callback's own
// exceptions stop the run.
hexdom::Progress progress_of(const py::object& callback) {
  return [callback](const std::string& message, double fraction) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw PythonRaised{std::make_shared<py::error_already_set>()};
    if (callback.is_none()) return;
    try {
      callback(message, fraction);
    } catch (py::error_already_set& e) {
      throw PythonRaised{std::make_shared<py::error_already_set>(std::move(e))};
    }
  };
}

// Runs `work` without the GIL and with at most `threads` worker threads (0: all cores).
template <class Work>
auto without_gil(int threads, Work work) {
  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                  static_cast<std::size_t>(threads));
  try {
    py::gil_scoped_release release;
    return work();
  } catch (PythonRaised& raised) {
    throw *raised.error;
  }
}

using PointsArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using IndexArray = py::array_t<long long, py::array::c_style | py::array::forcecast>;

std::vector<hexdom::Point> points_of(const PointsArray& points) {
  if (points.ndim() != 2 || points.shape(1) != 3)
    throw Error(ExitCode::usage, "points: expected an array of shape (n, 3)");
  std::vector<hexdom::Point> out;
  const auto p = points.unchecked<2>();
  for (py::ssize_t i = 0; i < p.shape(0); ++i) out.push_back({p(i, 0), p(i, 1), p(i, 2)});
  return out;
}

// Rows of K point indices (triangles, tets), each checked against the number of points.
template <int K>
std::vector<std::array<int, K>> index_rows(const IndexArray& rows, std::size_t points, const char* name) {
  if (rows.ndim() != 2 || rows.shape(1) != K)
    throw Error(ExitCode::usage, std::string(name) + ": expected an array of shape (m, " + std::to_string(K) + ")");
  std::vector<std::array<int, K>> out(static_cast<std::size_t>(rows.shape(0)));
  const auto t = rows.unchecked<2>();
  for (py::ssize_t i = 0; i < t.shape(0); ++i)
    for (int k = 0; k < K; ++k) {
      if (t(i, k) < 0 || t(i, k) >= static_cast<long long>(points))
        throw Error(ExitCode::unreadable_input, std::string(name) + ": row " + std::to_string(i) + " names vertex " +
                                                    std::to_string(t(i, k)) + ", not one of the " +
                                                    std::to_string(points) + " points");
      out[i][k] = static_cast<int>(t(i, k));
    }
  return out;
}

hexdom::Surface surface_of(const PointsArray& points, const IndexArray& triangles) {
  hexdom::Surface s;
  s.points = points_of(points);
  s.triangles = index_rows<3>(triangles, s.points.size(), "triangles");
  return s;
}

py::array_t<double> points_array(const std::vector<hexdom::Point>& points) {
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) m(i, k) = points[i][k];
  return a;
}

template <class T>
py::array_t<T> vector_array(const std::vector<T>& v) {
  py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

py::object json_object(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

// A mixed mesh as numpy blocks in meshio's node order (Gmsh's: meshio's wedge is its prism, which meshio reorders
// for VTK's files), the .vtu's block order: cells by type (tetra,
// pyramid, wedge, hexahedron) with their quality and region, then the boundary faces (triangle, quad) with their
// group; and the groups' names.
py::dict mesh_dict(const hexdom::MixedMesh& mesh) {
  constexpr const char* names[] = {"tetra", "pyramid", "wedge", "hexahedron"};
  py::list cells, quality, region;
  for (int t = 0; t < hexdom::cell_type_count; ++t) {
    const auto type = static_cast<hexdom::CellType>(t);
    const int n = hexdom::node_count(type);
    std::vector<long long> nodes;
    std::vector<double> q;
    std::vector<int> r;
    for (const hexdom::Cell& c : mesh.cells) {
      if (c.type != type) continue;
      for (int k = 0; k < n; ++k) nodes.push_back(c.v[k]);
      q.push_back(hexdom::scaled_jacobian(mesh, c));
      r.push_back(c.region);
    }
    if (q.empty()) continue;
    cells.append(py::make_tuple(
        names[t], vector_array(nodes).reshape({static_cast<py::ssize_t>(q.size()), static_cast<py::ssize_t>(n)})));
    quality.append(vector_array(q));
    region.append(vector_array(r));
  }
  py::list boundary, groups;
  for (int size : {3, 4}) {
    std::vector<long long> nodes;
    std::vector<int> g;
    for (const hexdom::BoundaryFace& f : mesh.boundary) {
      if (f.size != size) continue;
      for (int k = 0; k < size; ++k) nodes.push_back(f.v[k]);
      g.push_back(f.patch);
    }
    if (g.empty()) continue;
    boundary.append(py::make_tuple(
        size == 3 ? "triangle" : "quad",
        vector_array(nodes).reshape({static_cast<py::ssize_t>(g.size()), static_cast<py::ssize_t>(size)})));
    groups.append(vector_array(g));
  }
  py::dict d;
  d["points"] = points_array(mesh.points);
  d["cells"] = cells;
  d["quality"] = quality;
  d["region"] = region;
  d["boundary"] = boundary;
  d["boundary_groups"] = groups;
  py::dict patch_names, region_names;
  for (const hexdom::BoundaryFace& f : mesh.boundary)
    patch_names[py::int_(f.patch)] = hexdom::group_name(mesh.patch_names, f.patch, "boundary");
  for (const hexdom::Cell& c : mesh.cells)
    region_names[py::int_(c.region)] = hexdom::group_name(mesh.region_names, c.region, "region");
  d["group_names"] = patch_names;
  d["region_names"] = region_names;
  return d;
}

// A mesh made in memory, kept so that `write` writes it as the command line would have: a pipeline run's with its
// points' insertion order and smoothness (write_mesh_result), a recombination's as it is.
struct MeshRun {
  hexdom::MeshResult result;
  bool pipeline = true;
  std::string report;
};

hexdom::RunRecord record(const std::string& command, const std::string& path, const std::vector<std::string>& args) {
  hexdom::RunRecord run;
  run.arguments.push_back(command);
  if (!path.empty()) run.arguments.push_back(path);
  run.arguments.insert(run.arguments.end(), args.begin(), args.end());
  if (!path.empty()) run.input_sha256 = hexdom::file_sha256(path);
  return run;
}

py::object run_mesh(const std::string& path, const py::object& points, const py::object& triangles,
                    const std::vector<std::string>& args, const py::object& callback, int threads) {
  hexdom::cli::Commands c;
  hexdom::cli::parse_command_options(c, "mesh", args);
  const hexdom::RunRecord run = record("mesh", path, args);
  std::unique_ptr<hexdom::Surface> surface;
  if (path.empty()) surface = std::make_unique<hexdom::Surface>(surface_of(points, triangles));
  const std::string input = path.empty() ? "<arrays>" : path;
  auto out = std::make_shared<MeshRun>();
  out->result = without_gil(threads, [&] {
    return hexdom::cli::run_mesh_command(surface.get(), input, c.mesh_args, run, progress_of(callback), &out->report);
  });
  return py::cast(out);
}

py::object run_recombine(const PointsArray& points, const IndexArray& tets, const std::vector<std::string>& args,
                         const py::object& callback, int threads) {
  hexdom::cli::Commands c;
  hexdom::cli::parse_command_options(c, "recombine", args);
  hexdom::MixedMesh m;
  m.points = points_of(points);
  for (const std::array<int, 4>& t : index_rows<4>(tets, m.points.size(), "tets")) {
    hexdom::Cell cell;
    std::copy(t.begin(), t.end(), cell.v.begin());
    m.cells.push_back(cell);
  }
  const hexdom::RecombineRunOptions options{c.mesh_args.options.recombine, c.mesh_args.options.optimize};
  const hexdom::TetMesh tet_mesh = hexdom::tet_mesh_of(m, "tets");
  hexdom::RecombineResult r =
      without_gil(threads, [&] { return hexdom::recombine_tets(tet_mesh, options, progress_of(callback)); });
  if (!c.mesh_args.output.empty()) {
    require_extension(c.mesh_args.output, hexdom::mesh_output_extensions());
    hexdom::write_mesh(r.mesh, c.mesh_args.output, c.mesh_args.write());
  }
  auto out = std::make_shared<MeshRun>();
  out->report = hexdom::with_run_record(hexdom::to_json(r, "<arrays>", options), record("recombine", "", args));
  out->result.mesh = std::move(r.mesh);
  out->result.stats = r.stats;
  out->pipeline = false;
  return py::cast(out);
}

hexdom::Surface read_input(const std::string& path, const py::object& points, const py::object& triangles) {
  if (!path.empty()) return hexdom::read_surface(path);
  return surface_of(points.cast<PointsArray>(), triangles.cast<IndexArray>());
}

}  // namespace

PYBIND11_MODULE(_hexdom, m) {
  m.doc() = "hexdom's compiled half; use the hexdom package";
  m.attr("version") = HEXDOM_VERSION;
  m.attr("built_with") = hexdom::built_with();
  static py::exception<Error> failure(m, "Failure");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      // A tuple value becomes the exception's args: (exit code, message).
      PyErr_SetObject(failure.ptr(), py::make_tuple(static_cast<int>(e.code()), e.what()).ptr());
    }
  });

  py::class_<MeshRun, std::shared_ptr<MeshRun>>(m, "MeshRun")
      .def_property_readonly("data", [](const MeshRun& r) { return mesh_dict(r.result.mesh); })
      .def_property_readonly("report", [](const MeshRun& r) { return json_object(r.report); })
      .def_property_readonly("point_order", [](const MeshRun& r) { return vector_array(r.result.point_order); })
      .def_property_readonly("point_smoothness",
                             [](const MeshRun& r) { return vector_array(r.result.point_smoothness); })
      .def("write", [](const MeshRun& r, const std::string& path, const std::vector<std::string>& args) {
        hexdom::cli::Commands c;
        hexdom::cli::parse_command_options(c, "mesh", args);
        require_extension(path, hexdom::mesh_output_extensions());
        if (r.pipeline)
          hexdom::write_mesh_result(r.result, path, c.mesh_args.write());
        else
          hexdom::write_mesh(r.result.mesh, path, c.mesh_args.write());
      });

  // Throws Error(code, message) through the translator: the tests reach every category with it, including those no
  // small input provokes (a meshing stage failing, an internal error).
  m.def(
      "_fail", [](int code, const std::string& message) { throw Error(static_cast<ExitCode>(code), message); },
      py::arg("code"), py::arg("message"));
  m.def("mesh", &run_mesh, py::arg("path"), py::arg("points"), py::arg("triangles"), py::arg("args"),
        py::arg("progress"), py::arg("threads"));
  m.def("recombine", &run_recombine, py::arg("points"), py::arg("tets"), py::arg("args"), py::arg("progress"),
        py::arg("threads"));
  m.def(
      "check",
      [](const std::string& path, const py::object& points, const py::object& triangles,
         const std::vector<std::string>& args) {
        hexdom::cli::Commands c;
        hexdom::cli::parse_command_options(c, "check", args);
        hexdom::Surface s = read_input(path, points, triangles);
        hexdom::CheckOptions options;
        options.feature_angle = c.feature_angle;
        const hexdom::SurfaceReport report = hexdom::check_surface(s, options);
        hexdom::MeshEstimate estimate;
        if (c.estimate && report.valid()) estimate = hexdom::estimate_mesh(report, c.mesh_args.options);
        return json_object(hexdom::to_json(report, path.empty() ? "<arrays>" : path,
                                           c.estimate && report.valid() ? &estimate : nullptr));
      },
      py::arg("path"), py::arg("points"), py::arg("triangles"), py::arg("args"));
  m.def(
      "stats",
      [](const std::string& path) {
        const hexdom::MixedMesh mesh = hexdom::read_mesh(path);
        if (mesh.cells.empty()) throw Error(ExitCode::invalid_geometry, path + ": holds no 3D cells");
        return json_object(hexdom::to_json(hexdom::compute_stats(mesh), path));
      },
      py::arg("path"));
  m.def(
      "surface",
      [](const std::string& path, const py::object& points, const py::object& triangles,
         const std::vector<std::string>& args, int threads) {
        hexdom::cli::Commands c;
        hexdom::cli::parse_command_options(c, "surface", args);
        const hexdom::Surface s = read_input(path, points, triangles);
        const std::string input = path.empty() ? "<arrays>" : path;
        const hexdom::SurfaceResult r =
            without_gil(threads, [&] { return hexdom::resample(s, c.surface_args.options, input); });
        py::dict d;
        d["points"] = points_array(r.result.surface.points);
        std::vector<long long> tri;
        for (const hexdom::Triangle& t : r.result.surface.triangles) tri.insert(tri.end(), t.begin(), t.end());
        d["triangles"] =
            vector_array(tri).reshape({static_cast<py::ssize_t>(r.result.surface.triangles.size()), py::ssize_t{3}});
        d["patch"] = vector_array(r.result.surface.patch);
        d["report"] = json_object(hexdom::with_run_record(hexdom::to_json(r, input), record("surface", path, args)));
        return d;
      },
      py::arg("path"), py::arg("points"), py::arg("triangles"), py::arg("args"), py::arg("threads"));
  m.def(
      "field",
      [](const std::string& path, const py::object& points, const py::object& triangles,
         const std::vector<std::string>& args, const py::object& callback, int threads) {
        hexdom::cli::Commands c;
        hexdom::cli::parse_command_options(c, "field", args);
        const hexdom::Surface s = read_input(path, points, triangles);
        const std::string input = path.empty() ? "<arrays>" : path;
        const hexdom::FieldResult r =
            without_gil(threads, [&] { return hexdom::field(s, c.field_args.options, progress_of(callback), input); });
        py::dict d;
        d["points"] = points_array(r.field.mesh.points);
        std::vector<long long> tets;
        for (const hexdom::Tet& t : r.field.mesh.tets) tets.insert(tets.end(), t.begin(), t.end());
        d["tets"] = vector_array(tets).reshape({static_cast<py::ssize_t>(r.field.mesh.tets.size()), py::ssize_t{4}});
        std::vector<double> frames;
        for (const hexdom::Quaternion& q : r.field.frame) {
          const std::array<hexdom::Vec3, 3> f = hexdom::axes(q);  // u, v, w
          for (int a = 0; a < 3; ++a)
            for (int k = 0; k < 3; ++k) frames.push_back(f[a][k]);
        }
        d["frames"] = vector_array(frames).reshape(
            {static_cast<py::ssize_t>(r.field.frame.size()), py::ssize_t{3}, py::ssize_t{3}});
        d["smoothness"] = vector_array(r.field.smoothness);
        d["size"] = vector_array(r.field.size);
        d["report"] = json_object(
            hexdom::with_run_record(hexdom::to_json(r, input, c.field_args.options), record("field", path, args)));
        return d;
      },
      py::arg("path"), py::arg("points"), py::arg("triangles"), py::arg("args"), py::arg("progress"),
      py::arg("threads"));
}
