// Surface writers for the polygon-soup formats hexdom reads: binary STL (32-bit floats, as every STL reader takes),
// OBJ, OFF and binary little-endian PLY (doubles, exact). Triangles only; the patches are not kept by these formats.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "hexdom/atomic_file.hpp"
#include "mesh_formats.hpp"

namespace hexdom::detail {

namespace {

template <class T>
void put(std::string& out, T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

std::string stl(const Surface& s) {
  std::string out(80, '\0');
  std::memcpy(out.data(), "binary STL written by hexdom", 28);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(s.triangles.size()));
  for (const Triangle& t : s.triangles) {
    const Vec3 n = unit(area_normal(s, t));
    for (double c : n) put<float>(out, static_cast<float>(c));
    for (int v : t)
      for (double c : s.points[v]) put<float>(out, static_cast<float>(c));
    put<std::uint16_t>(out, 0);
  }
  return out;
}

std::string obj(const Surface& s) {
  std::ostringstream o;
  o << "# written by hexdom\n";
  for (const Point& p : s.points)
    o << "v " << exact_number(p[0]) << ' ' << exact_number(p[1]) << ' ' << exact_number(p[2]) << '\n';
  for (const Triangle& t : s.triangles) o << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  return o.str();
}

std::string off(const Surface& s) {
  std::ostringstream o;
  o << "OFF\n" << s.points.size() << ' ' << s.triangles.size() << " 0\n";
  for (const Point& p : s.points)
    o << exact_number(p[0]) << ' ' << exact_number(p[1]) << ' ' << exact_number(p[2]) << '\n';
  for (const Triangle& t : s.triangles) o << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  return o.str();
}

std::string ply(const Surface& s) {
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment written by hexdom\nelement vertex " +
                    std::to_string(s.points.size()) +
                    "\nproperty double x\nproperty double y\nproperty double z\nelement face " +
                    std::to_string(s.triangles.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  // PLY's binary is little endian; so is every machine hexdom builds on (x86-64, arm64 as Debian runs it).
  for (const Point& p : s.points)
    for (double c : p) put<double>(out, c);
  for (const Triangle& t : s.triangles) {
    put<std::uint8_t>(out, 3);
    for (int v : t) put<std::int32_t>(out, v);
  }
  return out;
}

}  // namespace

std::string exact_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

bool write_soup(const Surface& s, const std::string& path, const std::string& extension) {
  const std::string bytes = extension == ".stl"   ? stl(s)
                            : extension == ".obj" ? obj(s)
                            : extension == ".off" ? off(s)
                                                  : ply(s);
  return write_bytes(path, bytes);
}

}  // namespace hexdom::detail
