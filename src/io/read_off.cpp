// OFF reader (ASCII), with the variants that add values to each vertex: ST (texture), C (colour), N (normal), 4
// (homogeneous) and n (dimension given).
#include "surface_readers.hpp"

namespace hexdom::detail {

PolygonSoup read_off(Scanner& in) {
  PolygonSoup soup;
  in.set_comment('#');
  const std::string key = in.word();
  if (key.size() < 3 || key.compare(key.size() - 3, 3, "OFF") != 0)
    in.fail("expected OFF, found '" + Scanner::printable(key) + "'");
  const std::string prefix = key.substr(0, key.size() - 3);
  const bool homogeneous = prefix.find('4') != std::string::npos;
  const bool extra = prefix.find_first_of("STCN") != std::string::npos;  // values after x y z on each vertex line
  long long dimension = 3;
  if (prefix.find('n') != std::string::npos) dimension = in.integer();
  if (dimension != 3) in.fail("vertices of dimension " + std::to_string(dimension));
  if (in.line_has_more() && in.peek() == 'B') in.fail("binary OFF is not read; write it as ASCII");
  // Every vertex takes at least 6 bytes ("0 0 0\n"), every face at least 7 ("3 0 1 2\n" less a digit).
  const std::size_t vertices = in.count(in.integer(), 6, "vertex");
  const std::size_t faces = in.count(in.integer(), 7, "face");
  in.integer();  // edges, unused
  soup.points.reserve(vertices);
  for (std::size_t v = 0; v < vertices; ++v) {
    Point p;
    for (double& x : p) x = in.real();
    if (homogeneous) {
      const double w = in.real();
      if (!(w != 0)) in.fail("a vertex of weight 0");
      for (double& x : p) x /= w;
    }
    if (extra) in.end_line();
    soup.points.push_back(p);
  }
  for (std::size_t f = 0; f < faces; ++f) {
    const std::size_t n = in.count(in.integer(), 2, "face vertex");
    for (std::size_t k = 0; k < n; ++k) soup.add_corner(in, in.integer());
    soup.end_polygon(in);
    in.end_line();  // a face's colour
  }
  return soup;
}

}  // namespace hexdom::detail
