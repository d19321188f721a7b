// PLY reader: the header's elements and properties, then the data in ASCII or binary of either byte order.
#include <cmath>
#include <cstring>

#include "surface_readers.hpp"

namespace hexdom::detail {

namespace {

enum class Scalar { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

Scalar scalar_of(Scanner& in, const std::string& name) {
  static const std::pair<const char*, Scalar> names[] = {
      {"char", Scalar::int8},      {"int8", Scalar::int8},       {"uchar", Scalar::uint8},
      {"uint8", Scalar::uint8},    {"short", Scalar::int16},     {"int16", Scalar::int16},
      {"ushort", Scalar::uint16},  {"uint16", Scalar::uint16},   {"int", Scalar::int32},
      {"int32", Scalar::int32},    {"uint", Scalar::uint32},     {"uint32", Scalar::uint32},
      {"float", Scalar::float32},  {"float32", Scalar::float32}, {"double", Scalar::float64},
      {"float64", Scalar::float64}};
  for (const auto& [text, s] : names)
    if (name == text) return s;
  in.fail("unknown property type '" + Scanner::printable(name) + "'");
}

std::size_t bytes_of(Scalar s) {
  constexpr std::size_t bytes[] = {1, 1, 2, 2, 4, 4, 4, 8};
  return bytes[static_cast<int>(s)];
}

struct Property {
  std::string name;
  Scalar type = Scalar::float32;
  bool list = false;
  Scalar count_type = Scalar::uint8;
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
  // The fewest bytes one item can take: in binary its fixed-size values and list counts; in ASCII two characters
  // a value (a digit and a separator).
  std::size_t least_bytes(bool ascii) const {
    std::size_t n = 0;
    for (const Property& p : properties) n += ascii ? 2 : p.list ? bytes_of(p.count_type) : bytes_of(p.type);
    return n;
  }
};

enum class Encoding { ascii, little, big };

bool big_endian_machine() {
  const std::uint16_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  return first == 0;
}

class PlyData {
 public:
  PlyData(Scanner& in, Encoding e) : in_(in), encoding_(e), swap_((e == Encoding::big) != big_endian_machine()) {}
  double value(Scalar s) {
    if (encoding_ == Encoding::ascii) {
      const double v = in_.real();
      if (s != Scalar::float32 && s != Scalar::float64 && !(std::fabs(v) < 1e15 && v == std::floor(v)))
        in_.fail("a value that is not an integer for an integer property");
      return v;
    }
    switch (s) {
      case Scalar::int8:
        return in_.binary<std::int8_t>();
      case Scalar::uint8:
        return in_.binary<std::uint8_t>();
      case Scalar::int16:
        return in_.binary<std::int16_t>(swap_);
      case Scalar::uint16:
        return in_.binary<std::uint16_t>(swap_);
      case Scalar::int32:
        return in_.binary<std::int32_t>(swap_);
      case Scalar::uint32:
        return in_.binary<std::uint32_t>(swap_);
      case Scalar::float32:
        return in_.binary<float>(swap_);
      case Scalar::float64:
        return in_.binary<double>(swap_);
    }
    return 0;
  }

 private:
  Scanner& in_;
  Encoding encoding_;
  bool swap_;
};

// The header, up to end_header; the scanner then stands at the first byte of the data.
std::vector<Element> read_header(Scanner& in, Encoding& encoding) {
  in.expect("ply");
  std::vector<Element> elements;
  bool format_seen = false;
  for (std::string key = in.word(); key != "end_header"; key = in.word()) {
    if (key == "format") {
      const std::string f = in.word();
      if (f == "ascii") {
        encoding = Encoding::ascii;
      } else if (f == "binary_little_endian") {
        encoding = Encoding::little;
      } else if (f == "binary_big_endian") {
        encoding = Encoding::big;
      } else {
        in.fail("unknown format '" + Scanner::printable(f) + "'");
      }
      in.expect("1.0");
      format_seen = true;
    } else if (key == "element") {
      Element e;
      e.name = in.word();
      const long long n = in.integer();
      if (n < 0) in.fail("element " + Scanner::printable(e.name) + " count " + std::to_string(n) + " is negative");
      e.count = static_cast<std::size_t>(n);
      elements.push_back(e);
    } else if (key == "property") {
      if (elements.empty()) in.fail("a property before any element");
      Property p;
      std::string type = in.word();
      if (type == "list") {
        p.list = true;
        p.count_type = scalar_of(in, in.word());
        if (p.count_type == Scalar::float32 || p.count_type == Scalar::float64) in.fail("a list counted by a real");
        type = in.word();
      }
      p.type = scalar_of(in, type);
      p.name = in.word();
      elements.back().properties.push_back(p);
    } else if (key != "comment" && key != "obj_info") {
      in.fail("unexpected '" + Scanner::printable(key) + "' in the header");
    }
    if (key != "comment" && key != "obj_info" && in.line_has_more())
      in.fail("unexpected text after '" + key + "' in the header");
    in.end_line();
  }
  if (!format_seen) in.fail("no format line");
  in.end_line();
  return elements;
}

}  // namespace

PolygonSoup read_ply(Scanner& in) {
  Encoding encoding = Encoding::ascii;
  const std::vector<Element> elements = read_header(in, encoding);
  const bool ascii = encoding == Encoding::ascii;
  std::size_t least = 0;  // bytes the declared elements need at the least
  for (const Element& e : elements) {
    const std::size_t each = std::max<std::size_t>(e.least_bytes(ascii), 1);
    if (e.count > in.remaining() / each || least + e.count * each > in.remaining())
      in.fail("element " + Scanner::printable(e.name) + " count " + std::to_string(e.count) + " does not fit in the " +
              std::to_string(in.remaining()) + " bytes left");
    least += e.count * each;
  }
  if (!ascii) in.set_binary();
  PlyData data(in, encoding);
  PolygonSoup soup;
  for (const Element& e : elements) {
    int axis[3] = {-1, -1, -1}, indices = -1;
    for (int k = 0; k < static_cast<int>(e.properties.size()); ++k) {
      const Property& p = e.properties[static_cast<std::size_t>(k)];
      for (int a = 0; a < 3; ++a)
        if (!p.list && p.name == std::string(1, static_cast<char>('x' + a))) axis[a] = k;
      if (p.list && (p.name == "vertex_indices" || p.name == "vertex_index")) indices = k;
    }
    const bool vertices = e.name == "vertex", faces = e.name == "face";
    if (vertices && (axis[0] < 0 || axis[1] < 0 || axis[2] < 0)) in.fail("vertices without x, y and z");
    if (faces && indices < 0) in.fail("faces without vertex_indices");
    for (std::size_t i = 0; i < e.count; ++i) {
      Point p{0, 0, 0};
      for (int k = 0; k < static_cast<int>(e.properties.size()); ++k) {
        const Property& prop = e.properties[static_cast<std::size_t>(k)];
        if (!prop.list) {
          const double v = data.value(prop.type);
          for (int a = 0; a < 3; ++a)
            if (k == axis[a]) p[a] = v;
          continue;
        }
        const double n = data.value(prop.count_type);
        if (n < 0) in.fail("a list of " + std::to_string(n) + " values");
        for (std::size_t j = 0, m = static_cast<std::size_t>(n); j < m; ++j) {
          const double v = data.value(prop.type);
          if (faces && k == indices) soup.add_corner(in, static_cast<long long>(v));
        }
        if (faces && k == indices) soup.end_polygon(in);
      }
      if (vertices) {
        for (double x : p)
          if (!std::isfinite(x)) in.fail("a vertex with a non-finite coordinate");
        soup.points.push_back(p);
      }
    }
  }
  return soup;
}

}  // namespace hexdom::detail
