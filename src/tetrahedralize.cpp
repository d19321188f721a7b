#include "hexdom/tetrahedralize.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <tetgen.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <map>
#include <string>

#include "hexdom/error.hpp"
#include "hexdom/inside.hpp"

namespace hexdom {

namespace {

// The child's answer, sent through a pipe: counts, then the arrays.
struct Header {
  std::int64_t points, tets, faces;
  std::int64_t status;  // 0 ok, otherwise TetGen's error code
};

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

std::string switches(const TetgenOptions& o) {
  // p: the input is a surface; A: number the regions it encloses; Q: quiet; z: number from zero.
  std::string s = "pAQz";
  if (o.keep_boundary) s += "Y";
  if (o.refine) s += "q" + std::to_string(o.radius_edge);
  if (o.max_volume > 0) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "a%.17g", o.max_volume);
    s += buffer;
  }
  if (!o.interior_points.empty()) s += "i";
  return s;
}

// In the child: run TetGen and send the result. Never returns.
[[noreturn]] void run_child(int fd, const Surface& surface, const TetgenOptions& options) {
  Header header{0, 0, 0, 0};
  try {
    tetgenio in, add, out;
    in.firstnumber = 0;
    in.numberofpoints = static_cast<int>(surface.points.size());
    in.pointlist = new REAL[3 * surface.points.size()];
    for (std::size_t i = 0; i < surface.points.size(); ++i)
      for (int k = 0; k < 3; ++k) in.pointlist[3 * i + k] = surface.points[i][k];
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
    if (!options.interior_points.empty()) {
      add.firstnumber = 0;
      add.numberofpoints = static_cast<int>(options.interior_points.size());
      add.pointlist = new REAL[3 * options.interior_points.size()];
      for (std::size_t i = 0; i < options.interior_points.size(); ++i)
        for (int k = 0; k < 3; ++k) add.pointlist[3 * i + k] = options.interior_points[i][k];
    }
    std::string sw = switches(options);
    tetrahedralize(sw.data(), &in, &out, options.interior_points.empty() ? nullptr : &add);

    header.points = out.numberofpoints;
    header.tets = out.numberoftetrahedra;
    header.faces = out.numberoftrifaces;
    bool ok = write_all(fd, &header, sizeof header);
    ok = ok && write_all(fd, out.pointlist, sizeof(REAL) * 3 * static_cast<std::size_t>(out.numberofpoints));
    ok = ok && write_all(fd, out.tetrahedronlist, sizeof(int) * 4 * static_cast<std::size_t>(out.numberoftetrahedra));
    std::vector<double> region(static_cast<std::size_t>(out.numberoftetrahedra), 0.0);
    if (out.numberoftetrahedronattributes > 0)
      for (int t = 0; t < out.numberoftetrahedra; ++t)
        region[t] = out.tetrahedronattributelist[t * out.numberoftetrahedronattributes];
    ok = ok && write_all(fd, region.data(), sizeof(double) * region.size());
    ok = ok && write_all(fd, out.trifacelist, sizeof(int) * 3 * static_cast<std::size_t>(out.numberoftrifaces));
    std::vector<int> markers(static_cast<std::size_t>(out.numberoftrifaces), 0);
    if (out.trifacemarkerlist) std::copy(out.trifacemarkerlist, out.trifacemarkerlist + out.numberoftrifaces, markers.begin());
    ok = ok && write_all(fd, markers.data(), sizeof(int) * markers.size());
    ::close(fd);
    ::_exit(ok ? 0 : 3);
  } catch (int code) {
    header.status = code == 0 ? 2 : code;
  } catch (...) {
    header.status = 1;
  }
  write_all(fd, &header, sizeof header);
  ::close(fd);
  ::_exit(0);
}

const char* tetgen_reason(std::int64_t code) {
  switch (code) {
    case 1: return "out of memory";
    case 2: return "internal error";
    case 3: return "the surface self-intersects";
    case 4: return "a very small input feature (below TetGen's tolerance)";
    case 5: return "two very close input facets";
    case 10: return "input error";
    default: return "failure";
  }
}

}  // namespace

TetgenResult tetrahedralize(const Surface& surface, const TetgenOptions& options) {
  int fds[2];
  if (::pipe(fds) != 0) throw Error(ExitCode::meshing_failed, std::string("TetGen: cannot create a pipe: ") + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) throw Error(ExitCode::meshing_failed, std::string("TetGen: cannot fork: ") + std::strerror(errno));
  if (pid == 0) {
    ::close(fds[0]);
    run_child(fds[1], surface, options);
  }
  ::close(fds[1]);
  Header h{};
  TetgenResult result;
  TetMesh& m = result.mesh;
  std::vector<double> region;
  std::vector<int> markers;
  bool ok = read_all(fds[0], &h, sizeof h);
  if (ok && h.status == 0) {
    std::vector<double> xyz(static_cast<std::size_t>(3 * h.points));
    m.tets.resize(static_cast<std::size_t>(h.tets));
    region.resize(static_cast<std::size_t>(h.tets));
    m.boundary.resize(static_cast<std::size_t>(h.faces));
    markers.resize(static_cast<std::size_t>(h.faces));
    ok = read_all(fds[0], xyz.data(), sizeof(double) * xyz.size()) &&
         read_all(fds[0], m.tets.data(), sizeof(int) * 4 * m.tets.size()) &&
         read_all(fds[0], region.data(), sizeof(double) * region.size()) &&
         read_all(fds[0], m.boundary.data(), sizeof(int) * 3 * m.boundary.size()) &&
         read_all(fds[0], markers.data(), sizeof(int) * markers.size());
    m.points.resize(static_cast<std::size_t>(h.points));
    for (std::size_t i = 0; i < m.points.size(); ++i) m.points[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status))
    throw Error(ExitCode::meshing_failed, "TetGen crashed (signal " + std::to_string(WTERMSIG(status)) + ")");
  if (h.status != 0)
    throw Error(ExitCode::meshing_failed, std::string("TetGen failed: ") + tetgen_reason(h.status));
  if (!ok || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw Error(ExitCode::meshing_failed, "TetGen's result could not be read back");

  // Regions: TetGen numbers every closed region; those outside the solid (cavities) are dropped. One inside test
  // per region, at the centroid of its first tet.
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

  // Points no kept tet uses (interior points TetGen dropped, points of removed regions) leave the mesh.
  std::vector<int> remap(m.points.size(), -1);
  std::vector<Point> used;
  for (Tet& t : m.tets)
    for (int& v : t) {
      if (remap[v] < 0) {
        remap[v] = static_cast<int>(used.size());
        used.push_back(m.points[v]);
      }
      v = remap[v];
    }
  for (Triangle& t : m.boundary)
    for (int& v : t) v = remap[v];
  m.points = std::move(used);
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

}  // namespace hexdom
