// STL reader (ASCII and binary).
#include <array>
#include <cstring>
#include <map>

#include "surface_readers.hpp"

namespace hexdom::detail {

namespace {

// Vertices welded on exact coordinates (0 and -0 alike), numbered in order of first appearance.
class Welder {
 public:
  explicit Welder(PolygonSoup& soup) : soup_(soup) {}
  void add(Scanner& in, const Point& p) {
    for (double x : p)
      if (!std::isfinite(x)) in.fail("a vertex with a non-finite coordinate");
    const std::array<double, 3> key{p[0] + 0.0, p[1] + 0.0, p[2] + 0.0};
    const auto [it, fresh] = index_.emplace(key, static_cast<int>(soup_.points.size()));
    if (fresh) soup_.points.push_back(p);
    soup_.corners.push_back(it->second);
  }

 private:
  PolygonSoup& soup_;
  std::map<std::array<double, 3>, int> index_;
};

bool lower_equal(const std::string& word, const char* expected) {
  if (word.size() != std::strlen(expected)) return false;
  for (std::size_t k = 0; k < word.size(); ++k)
    if (std::tolower(static_cast<unsigned char>(word[k])) != expected[k]) return false;
  return true;
}

void read_binary(Scanner& in, PolygonSoup& soup) {
  in.set_binary();
  in.skip_bytes(80);
  const std::size_t n = in.count(in.binary<std::uint32_t>(), 50, "triangle");
  Welder weld(soup);
  for (std::size_t t = 0; t < n; ++t) {
    in.skip_bytes(12);  // the normal
    for (int k = 0; k < 3; ++k) {
      Point p;
      for (double& x : p) x = in.binary<float>();
      weld.add(in, p);
    }
    in.skip_bytes(2);  // attribute byte count
    soup.offset.push_back(static_cast<int>(soup.corners.size()));
  }
}

void read_ascii(Scanner& in, PolygonSoup& soup) {
  Welder weld(soup);
  in.word();  // solid
  while (!in.at_end()) {
    const std::string w = in.word();
    if (lower_equal(w, "endsolid")) {
      while (in.line_has_more()) in.word();  // the solid's name
      if (in.at_end()) return;
      if (!lower_equal(in.word(), "solid")) in.fail("text after endsolid");
      continue;
    }
    if (!lower_equal(w, "facet")) {
      if (soup.polygons() == 0) continue;  // the solid's name
      in.fail("expected facet, found '" + Scanner::printable(w) + "'");
    }
    int vertices = 0;
    for (std::string x = in.word(); !lower_equal(x, "endfacet"); x = in.word()) {
      if (!lower_equal(x, "vertex")) continue;  // normal, outer loop, endloop and their numbers
      if (++vertices > 3) in.fail("a facet with more than 3 vertices");
      Point p;
      for (double& c : p) c = in.real();
      weld.add(in, p);
    }
    if (vertices != 3) in.fail("a facet with " + std::to_string(vertices) + " vertices");
    soup.offset.push_back(static_cast<int>(soup.corners.size()));
  }
  in.fail("no endsolid");
}

}  // namespace

PolygonSoup read_stl(Scanner& in) {
  PolygonSoup soup;
  // A binary STL announces its size: an 80-byte header, a triangle count, 50 bytes a triangle. Checked before
  // "solid" because some binary STL headers begin with that word.
  const std::string& data = in.data();
  bool binary = data.size() >= 84;
  if (binary) {
    std::uint32_t n = 0;
    std::memcpy(&n, data.data() + 80, 4);
    std::size_t start = 0;
    while (start < data.size() && std::isspace(static_cast<unsigned char>(data[start]))) ++start;
    binary = data.size() == 84 + 50ull * n || !lower_equal(data.substr(start, 5), "solid");
  }
  if (binary) {
    read_binary(in, soup);
  } else {
    read_ascii(in, soup);
  }
  return soup;
}

}  // namespace hexdom::detail
