#include "hexdom/tetrahedralize.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <tetgen.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <string>
#include <utility>

#include "core/topology.hpp"
#include "hexdom/error.hpp"
#include "hexdom/inside.hpp"
#include "tetgen/tetgen_run.hpp"

namespace hexdom {

namespace {

// What the child sends through the pipe: progress records while TetGen runs, then its answer.
enum class Message : std::int64_t { progress, answer };
struct ProgressRecord {
  Message kind = Message::progress;
  double fraction = 0;
};

// The child's answer: its kind, counts, then the arrays.
struct Header {
  Message kind = Message::answer;
  std::int64_t points, tets, faces;
  std::int64_t status;   // 0 ok, otherwise TetGen's error code
  std::int64_t regions;  // 1: a region number per tet follows the tets
};

// One connected piece (vertices joined through triangles): then TetGen's carving leaves only the inside, and the
// regions need not be numbered — 8 bytes per tet less in TetGen, in the pipe and here (a tenth of the background
// mesh's peak).
bool one_piece(const Surface& s) {
  UnionFind pieces_of(s.points.size());
  for (const Triangle& t : s.triangles)
    for (int k = 1; k < 3; ++k) pieces_of.unite(t[k], t[0]);
  int pieces = 0;
  std::vector<char> used(s.points.size(), 0);
  for (const Triangle& t : s.triangles)
    for (int v : t) used[v] = 1;
  for (std::size_t v = 0; v < s.points.size(); ++v)
    pieces += used[v] && pieces_of.find(static_cast<int>(v)) == static_cast<int>(v);
  return pieces == 1;
}

bool write_all(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool read_all(int fd, void* data, std::size_t size) {
  char* p = static_cast<char*>(data);
  while (size > 0) {
    const ssize_t n = ::read(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

std::string switches(const TetgenOptions& o, bool regions) {
  // p: the input is a surface; A: number the regions it encloses; Q: quiet; z: number from zero.
  std::string s = regions ? "pAQz" : "pQz";
  if (o.keep_boundary) s += "Y";
  if (!o.point_sizes.empty()) s += "m";
  if (o.refine) s += "q" + std::to_string(o.radius_edge);
  if (o.max_volume > 0) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "a%.17g", o.max_volume);
    s += buffer;
  }
  return s;
}

// In the worker: run TetGen and send the result. False when the parent is gone.
bool run_once(int fd, const Surface& surface, const TetgenOptions& options) {
  Header header{Message::answer, 0, 0, 0, 0, 0};
  try {
    // The interior points go into the PLC's point list as isolated vertices, which TetGen inserts: its 'i' switch
    // (a separate list) crashes TetGen 1.5 on some inputs together with 'Y'.
    tetgenio in, out;
    in.firstnumber = 0;
    const std::size_t np = surface.points.size() + options.interior_points.size();
    in.numberofpoints = static_cast<int>(np);
    in.pointlist = new REAL[3 * np];
    for (std::size_t i = 0; i < surface.points.size(); ++i)
      for (int k = 0; k < 3; ++k) in.pointlist[3 * i + k] = surface.points[i][k];
    for (std::size_t i = 0; i < options.interior_points.size(); ++i)
      for (int k = 0; k < 3; ++k) in.pointlist[3 * (surface.points.size() + i) + k] = options.interior_points[i][k];
    if (!options.point_sizes.empty()) {
      in.numberofpointmtrs = 1;
      in.pointmtrlist = new REAL[np];
      for (std::size_t i = 0; i < np; ++i)
        in.pointmtrlist[i] = i < options.point_sizes.size() ? options.point_sizes[i] : 0.0;
    }
    in.numberoffacets = static_cast<int>(surface.triangles.size());
    in.facetlist = new tetgenio::facet[surface.triangles.size()];
    in.facetmarkerlist = new int[surface.triangles.size()];
    for (std::size_t t = 0; t < surface.triangles.size(); ++t) {
      tetgenio::facet& f = in.facetlist[t];
      tetgenio::init(&f);
      f.numberofpolygons = 1;
      f.polygonlist = new tetgenio::polygon[1];
      tetgenio::init(&f.polygonlist[0]);
      f.polygonlist[0].numberofvertices = 3;
      f.polygonlist[0].vertexlist = new int[3];
      for (int k = 0; k < 3; ++k) f.polygonlist[0].vertexlist[k] = surface.triangles[t][k];
      in.facetmarkerlist[t] = static_cast<int>(t) + 1;  // 0 means "no marker" to TetGen
    }
    std::string sw = switches(options, !one_piece(surface));  // TetGen takes a char*
    if (options.stock_tetgen)
      tetrahedralize(sw.data(), &in, &out);
    else
      run_tetgen(sw, in, out, [fd](double f) {
        const ProgressRecord r{Message::progress, f};
        write_all(fd, &r, sizeof r);  // a parent gone is found when the answer is written
      });

    header.points = out.numberofpoints;
    header.tets = out.numberoftetrahedra;
    header.faces = out.numberoftrifaces;
    header.regions = out.numberoftetrahedronattributes > 0;
    bool ok = write_all(fd, &header, sizeof header);
    ok = ok && write_all(fd, out.pointlist, sizeof(REAL) * 3 * static_cast<std::size_t>(out.numberofpoints));
    ok = ok && write_all(fd, out.tetrahedronlist, sizeof(int) * 4 * static_cast<std::size_t>(out.numberoftetrahedra));
    if (header.regions) {
      std::vector<double> region(static_cast<std::size_t>(out.numberoftetrahedra));
      for (int t = 0; t < out.numberoftetrahedra; ++t)
        region[t] = out.tetrahedronattributelist[t * out.numberoftetrahedronattributes];
      ok = ok && write_all(fd, region.data(), sizeof(double) * region.size());
    }
    ok = ok && write_all(fd, out.trifacelist, sizeof(int) * 3 * static_cast<std::size_t>(out.numberoftrifaces));
    std::vector<int> markers(static_cast<std::size_t>(out.numberoftrifaces), 0);
    if (out.trifacemarkerlist)
      std::copy(out.trifacemarkerlist, out.trifacemarkerlist + out.numberoftrifaces, markers.begin());
    ok = ok && write_all(fd, markers.data(), sizeof(int) * markers.size());
    return ok;
  } catch (int code) {
    header.status = code == 0 ? 2 : code;
  } catch (...) {
    header.status = 1;
  }
  return write_all(fd, &header, sizeof header);
}

// The request the parent sends: sizes, options, then the arrays.
struct Request {
  std::int64_t points, triangles, interior, sizes;
  std::int64_t keep_boundary, refine, stock;
  double radius_edge, max_volume;
};

bool send_request(int fd, const Surface& s, const TetgenOptions& o) {
  const Request r{static_cast<std::int64_t>(s.points.size()),
                  static_cast<std::int64_t>(s.triangles.size()),
                  static_cast<std::int64_t>(o.interior_points.size()),
                  static_cast<std::int64_t>(o.point_sizes.size()),
                  o.keep_boundary,
                  o.refine,
                  o.stock_tetgen,
                  o.radius_edge,
                  o.max_volume};
  return write_all(fd, &r, sizeof r) && write_all(fd, s.points.data(), sizeof(Point) * s.points.size()) &&
         write_all(fd, s.triangles.data(), sizeof(Triangle) * s.triangles.size()) &&
         write_all(fd, o.interior_points.data(), sizeof(Point) * o.interior_points.size()) &&
         write_all(fd, o.point_sizes.data(), sizeof(double) * o.point_sizes.size());
}

// The worker's loop: one request, one answer, until the parent closes the pipe.
[[noreturn]] void serve(int in, int out) {
  for (;;) {
    Request r{};
    if (!read_all(in, &r, sizeof r)) ::_exit(0);
    Surface s;
    TetgenOptions o;
    s.points.resize(static_cast<std::size_t>(r.points));
    s.triangles.resize(static_cast<std::size_t>(r.triangles));
    o.interior_points.resize(static_cast<std::size_t>(r.interior));
    o.point_sizes.resize(static_cast<std::size_t>(r.sizes));
    o.keep_boundary = r.keep_boundary != 0;
    o.refine = r.refine != 0;
    o.stock_tetgen = r.stock != 0;
    o.radius_edge = r.radius_edge;
    o.max_volume = r.max_volume;
    if (!read_all(in, s.points.data(), sizeof(Point) * s.points.size()) ||
        !read_all(in, s.triangles.data(), sizeof(Triangle) * s.triangles.size()) ||
        !read_all(in, o.interior_points.data(), sizeof(Point) * o.interior_points.size()) ||
        !read_all(in, o.point_sizes.data(), sizeof(double) * o.point_sizes.size()) || !run_once(out, s, o))
      ::_exit(0);
  }
}

// TetGen runs in a worker process, forked at the first call (when the program is still small, so the fork is
// cheap) and kept for the next ones; if TetGen crashes it, the next call starts another.
class Worker {
 public:
  ~Worker() { stop(); }
  // Sends the request and returns the fd to read the answer from; -1 if the worker cannot be started.
  int ask(const Surface& s, const TetgenOptions& o) {
    if (pid_ < 0 && !start()) return -1;
    if (!send_request(to_, s, o)) {
      stop();
      if (!start() || !send_request(to_, s, o)) return -1;
    }
    return from_;
  }
  // After a failed answer: the worker is dead or confused; reap it. Returns its wait status.
  int reap() {
    int status = 0;
    ::close(to_);
    ::close(from_);
    to_ = from_ = -1;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    return status;
  }
  std::mutex mutex;
  void start_if_needed() {
    if (pid_ < 0) start();
  }

 private:
  bool start() {
    int request[2], answer[2];
    if (::pipe(request) != 0) return false;
    if (::pipe(answer) != 0) {
      ::close(request[0]), ::close(request[1]);
      return false;
    }
    const pid_t pid = ::fork();
    if (pid < 0) return false;
    if (pid == 0) {
      ::close(request[1]);
      ::close(answer[0]);
      // TetGen's own prints and failed assertions are not the user's to read: a crash is reported by the parent in
      // its one line.
      const int null = ::open("/dev/null", O_WRONLY);
      if (null >= 0) ::dup2(null, STDOUT_FILENO), ::dup2(null, STDERR_FILENO), ::close(null);
      serve(request[0], answer[1]);
    }
    ::close(request[0]);
    ::close(answer[1]);
    pid_ = pid, to_ = request[1], from_ = answer[0];
    return true;
  }
  void stop() {
    if (pid_ >= 0) reap();
  }
  pid_t pid_ = -1;
  int to_ = -1, from_ = -1;
};

Worker& worker() {
  static Worker w;
  return w;
}

const char* tetgen_reason(std::int64_t code) {
  switch (code) {
    case 1:
      return "out of memory";
    case 2:
      return "internal error";
    case 3:
      return "the surface self-intersects";
    case 4:
      return "a very small input feature (below TetGen's tolerance)";
    case 5:
      return "two very close input facets";
    case 10:
      return "input error";
    default:
      return "failure";
  }
}

}  // namespace

void start_tetgen_worker() {
  Worker& w = worker();
  std::lock_guard<std::mutex> lock(w.mutex);
  w.start_if_needed();
}

TetgenResult tetrahedralize(const Surface& surface, const TetgenOptions& options) {
  Worker& w = worker();
  std::lock_guard<std::mutex> lock(w.mutex);
  const int fd = w.ask(surface, options);
  if (fd < 0)
    throw Error(ExitCode::meshing_failed, std::string("TetGen: cannot start its process: ") + std::strerror(errno));
  Header h{};
  TetgenResult result;
  TetMesh& m = result.mesh;
  std::vector<double> region;
  std::vector<int> markers;
  // Progress records until the answer: both begin with their kind; a record's fraction follows it.
  bool ok = read_all(fd, &h.kind, sizeof h.kind);
  while (ok && h.kind == Message::progress) {
    double fraction = 0;
    ok = read_all(fd, &fraction, sizeof fraction) && read_all(fd, &h.kind, sizeof h.kind);
    if (ok && options.progress) {
      try {
        options.progress(fraction);
      } catch (...) {
        // The caller stops the run (a Python callback raised, Ctrl-C): the worker's answer is never read, so it
        // is let go (its pipes closed, it exits) and the next run starts a fresh one.
        w.reap();
        throw;
      }
    }
  }
  ok = ok && h.kind == Message::answer &&
       read_all(fd, reinterpret_cast<char*>(&h) + sizeof h.kind, sizeof h - sizeof h.kind);
  if (ok && h.status == 0) {
    std::vector<double> xyz(static_cast<std::size_t>(3 * h.points));
    m.tets.resize(static_cast<std::size_t>(h.tets));
    region.resize(h.regions ? static_cast<std::size_t>(h.tets) : 0);
    m.boundary.resize(static_cast<std::size_t>(h.faces));
    markers.resize(static_cast<std::size_t>(h.faces));
    ok = read_all(fd, xyz.data(), sizeof(double) * xyz.size()) &&
         read_all(fd, m.tets.data(), sizeof(int) * 4 * m.tets.size()) &&
         read_all(fd, region.data(), sizeof(double) * region.size()) &&
         read_all(fd, m.boundary.data(), sizeof(int) * 3 * m.boundary.size()) &&
         read_all(fd, markers.data(), sizeof(int) * markers.size());
    m.points.resize(static_cast<std::size_t>(h.points));
    for (std::size_t i = 0; i < m.points.size(); ++i) m.points[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
  }
  if (!ok) {
    const int status = w.reap();
    if (WIFSIGNALED(status))
      throw Error(ExitCode::meshing_failed, "TetGen crashed (signal " + std::to_string(WTERMSIG(status)) + ")");
    throw Error(ExitCode::meshing_failed, "TetGen failed (its process ended without an answer)");
  }
  if (h.status != 0) {
    // TetGen threw: its own clean-up may have corrupted the worker's heap (the double free), so start afresh.
    w.reap();
    throw Error(ExitCode::meshing_failed, std::string("TetGen failed: ") + tetgen_reason(h.status));
  }

  // Regions (several pieces: nested shells make cavities): TetGen numbers every closed region; those outside the
  // solid are dropped. One inside test per region, at the centroid of its first tet. One piece: all is inside.
  if (!region.empty()) {
    InsideTest inside(surface);
    std::map<double, bool> keep;
    std::vector<Tet> tets;
    tets.reserve(m.tets.size());
    for (std::size_t t = 0; t < m.tets.size(); ++t) {
      auto it = keep.find(region[t]);
      if (it == keep.end()) {
        Point c{0, 0, 0};
        for (int v : m.tets[t]) c = c + 0.25 * m.points[v];
        it = keep.emplace(region[t], inside.inside(c)).first;
      }
      if (it->second) tets.push_back(m.tets[t]);
    }
    m.tets = std::move(tets);
  }
  // Orientation: TetGen's convention is the mirror of Gmsh's; checked per tet rather than assumed.
  for (Tet& t : m.tets) {
    const Point& a = m.points[t[0]];
    if (det3(m.points[t[1]] - a, m.points[t[2]] - a, m.points[t[3]] - a) < 0) std::swap(t[0], t[1]);
  }

  // Boundary faces carry the input facet's marker; faces TetGen reports on the boundary of removed regions only
  // (marker 0) are not part of the surface. Orientation: that of the input triangle.
  std::vector<Triangle> boundary;
  for (std::size_t f = 0; f < m.boundary.size(); ++f) {
    const int input = markers[f] - 1;
    if (input < 0 || input >= static_cast<int>(surface.triangles.size())) continue;
    Triangle t = m.boundary[f];
    const Vec3 n_in = cross(surface.points[surface.triangles[input][1]] - surface.points[surface.triangles[input][0]],
                            surface.points[surface.triangles[input][2]] - surface.points[surface.triangles[input][0]]);
    const Vec3 n_out = cross(m.points[t[1]] - m.points[t[0]], m.points[t[2]] - m.points[t[0]]);
    if (dot(n_in, n_out) < 0) std::swap(t[1], t[2]);
    boundary.push_back(t);
    m.boundary_patch.push_back(surface.patch.empty() ? 0 : surface.patch[input]);
  }
  m.boundary = std::move(boundary);

  // Flat tets on the boundary, of what the statistics call zero volume, are peeled off.
  result.peeled_tets = peel_flat_boundary_tets(m, options.kept_patches);

  // Points no kept tet uses (interior points TetGen dropped, points of removed regions) leave the mesh.
  const std::vector<int> remap = compact_points(m.points, m.tets);
  for (Triangle& t : m.boundary)
    for (int& v : t) v = remap[v];
  // Which given points made it: TetGen copies coordinates exactly, so an exact lookup tells.
  std::vector<Point> sorted = m.points;
  std::sort(sorted.begin(), sorted.end());
  std::size_t kept = 0;
  for (const Point& p : options.interior_points) kept += std::binary_search(sorted.begin(), sorted.end(), p);
  result.dropped_points = options.interior_points.size() - kept;
  const std::size_t given = surface.points.size() + kept;
  result.steiner_points = m.points.size() > given ? m.points.size() - given : 0;
  return result;
}

TetgenResult tetrahedralize_near_boundary_dropped(const Surface& surface, const TetgenOptions& options, double h,
                                                  std::size_t* dropped) {
  *dropped = 0;
  try {
    return tetrahedralize(surface, options);
  } catch (const Error& e) {
    if (e.code() != ExitCode::meshing_failed || options.interior_points.empty()) throw;
  }
  const InsideTest on(surface);
  std::vector<double> gap(options.interior_points.size());
  for (std::size_t i = 0; i < gap.size(); ++i) gap[i] = on.distance(options.interior_points[i]);
  TetgenOptions fewer = options;
  auto leave_out_within = [&](double share) {  // the points nearer than share * h left out; true if more than before
    fewer.interior_points.clear();
    for (std::size_t i = 0; i < gap.size(); ++i)
      if (gap[i] >= share * h) fewer.interior_points.push_back(options.interior_points[i]);
    const std::size_t left_out = options.interior_points.size() - fewer.interior_points.size();
    return std::exchange(*dropped, left_out) != left_out;
  };
  for (const double share : {0.1, 0.25}) {
    if (!leave_out_within(share)) continue;  // the same points as the last try
    try {
      return tetrahedralize(surface, fewer);
    } catch (const Error& e) {
      if (e.code() != ExitCode::meshing_failed) throw;
    }
  }
  leave_out_within(0.5);  // the last try: its error is the run's
  return tetrahedralize(surface, fewer);
}

}  // namespace hexdom
