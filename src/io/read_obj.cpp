// OBJ reader: vertices and faces; texture coordinates, normals, groups and materials are ignored.
#include <cstdlib>

#include "surface_readers.hpp"

namespace hexdom::detail {

PolygonSoup read_obj(Scanner& in) {
  PolygonSoup soup;
  in.set_comment('#');
  while (!in.at_end()) {
    const std::string key = in.word();
    if (key == "v") {
      Point p;
      for (double& x : p) x = in.real();
      // One more value is a weight w (the point is (x, y, z) / w); three or four are a colour, ignored.
      double extra[4];
      int extras = 0;
      while (in.line_has_more() && extras < 4) extra[extras++] = in.real();
      if (extras == 1) {
        if (!(extra[0] != 0)) in.fail("a vertex of weight 0");
        for (double& x : p) x /= extra[0];
      }
      soup.points.push_back(p);
    } else if (key == "f") {
      while (in.line_has_more()) {
        const std::string token = in.word();  // v, v/vt, v/vt/vn or v//vn
        char* end = nullptr;
        const long long v = std::strtoll(token.c_str(), &end, 10);
        if (end == token.c_str() || (*end != '\0' && *end != '/') || v == 0)
          in.fail("a face vertex '" + Scanner::printable(token) + "'");
        soup.add_corner(in, v > 0 ? v - 1 : static_cast<long long>(soup.points.size()) + v);
      }
      soup.end_polygon(in);
    }
    in.end_line();
  }
  return soup;
}

}  // namespace hexdom::detail
