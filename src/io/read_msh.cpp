// Gmsh MSH 2.2 and 4.1 reader, ASCII and binary (reference: Gmsh manual, "MSH file format").
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <unordered_map>

#include "hexdom/error.hpp"
#include "msh_format.hpp"
#include "scanner.hpp"

namespace hexdom::msh {

int nodes_of(int type) {
  switch (type) {
    case 1:
      return 2;
    case 2:
      return 3;
    case 3:
      return 4;
    case 4:
      return 4;
    case 5:
      return 8;
    case 6:
      return 6;
    case 7:
      return 5;
    case 8:
      return 3;
    case 9:
      return 6;
    case 10:
      return 9;
    case 11:
      return 10;
    case 12:
      return 27;
    case 13:
      return 18;
    case 14:
      return 14;
    case 15:
      return 1;
    case 16:
      return 8;
    case 17:
      return 20;
    case 18:
      return 15;
    case 19:
      return 13;
    case 135:
      return 4;
    default:
      return 0;
  }
}

int corners_of(int type) {
  switch (type) {
    case 1:
    case 8:
      return 2;
    case 2:
    case 9:
      return 3;
    case 3:
    case 10:
    case 16:
      return 4;
    case 4:
    case 11:
      return 4;
    case 5:
    case 12:
    case 17:
      return 8;
    case 6:
    case 13:
    case 18:
      return 6;
    case 7:
    case 14:
    case 19:
      return 5;
    case 15:
      return 1;
    case 135:
      return 4;
    default:
      return 0;
  }
}

int dimension_of(int type) {
  switch (corners_of(type)) {
    case 1:
      return 0;
    case 2:
      return 1;
    default:
      break;
  }
  switch (type) {
    case 2:
    case 3:
    case 9:
    case 10:
    case 16:
      return 2;
    default:
      return 3;
  }
}

namespace {

// Node tags to dense indices.
class NodeIndex {
 public:
  int add(std::size_t tag) {
    const int id = static_cast<int>(count_++);
    if (!map_.emplace(tag, id).second) return -1;
    return id;
  }
  int find(std::size_t tag) const {
    const auto it = map_.find(tag);
    return it == map_.end() ? -1 : it->second;
  }

 private:
  std::unordered_map<std::size_t, int> map_;
  std::size_t count_ = 0;
};

struct Reader {
  detail::Scanner& in;
  bool binary;
  Content out;
  NodeIndex index;
  std::map<std::pair<int, int>, int> entity_physical;  // (dim, entity) -> first physical tag

  double real() { return binary ? in.binary<double>() : in.real(); }

  void add_node(std::size_t tag, const Point& p) {
    for (double x : p)
      if (!std::isfinite(x)) in.fail("node " + std::to_string(tag) + " has a non-finite coordinate");
    if (index.add(tag) < 0) in.fail("node " + std::to_string(tag) + " defined twice");
    out.nodes.push_back(p);
  }
  void add_element(int type, int physical, int entity, const std::vector<long long>& tags) {
    const int corners = corners_of(type);
    out.type.push_back(type);
    out.physical.push_back(physical);
    out.entity.push_back(entity);
    for (int k = 0; k < corners; ++k) {
      const int id = index.find(static_cast<std::size_t>(tags[k]));
      if (id < 0) in.fail("element refers to undefined node " + std::to_string(tags[k]));
      out.corners.push_back(id);
    }
    out.offset.push_back(static_cast<int>(out.corners.size()));
  }
  int known_nodes(int type) {
    const int n = nodes_of(type);
    if (n == 0) in.fail("unknown element type " + std::to_string(type));
    return n;
  }

  // ---- MSH 4.1 ----
  void entities41() {
    long long count[4];
    for (auto& c : count)
      c = static_cast<long long>(in.count(binary ? static_cast<long long>(in.binary<std::uint64_t>()) : in.integer(),
                                          binary ? 36 : 10, "entity"));
    for (int dim = 0; dim < 4; ++dim) {
      for (long long i = 0; i < count[dim]; ++i) {
        const int tag = static_cast<int>(binary ? in.binary<int>() : in.integer());
        for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) real();
        const std::size_t nphys = in.count(binary ? static_cast<long long>(in.binary<std::uint64_t>()) : in.integer(),
                                           binary ? 4 : 2, "physical tag");
        for (std::size_t k = 0; k < nphys; ++k) {
          const int phys = static_cast<int>(binary ? in.binary<int>() : in.integer());
          if (k == 0) entity_physical[{dim, tag}] = phys;
        }
        if (dim > 0) {
          const std::size_t nbound =
              in.count(binary ? static_cast<long long>(in.binary<std::uint64_t>()) : in.integer(), binary ? 4 : 2,
                       "bounding entity");
          for (std::size_t k = 0; k < nbound; ++k) binary ? (void)in.binary<int>() : (void)in.integer();
        }
      }
    }
    in.expect("$EndEntities");
  }
  void nodes41() {
    const auto size = [&] { return binary ? static_cast<long long>(in.binary<std::uint64_t>()) : in.integer(); };
    const std::size_t blocks = in.count(size(), binary ? 20 : 8, "node block");
    size();
    size();
    size();
    for (std::size_t b = 0; b < blocks; ++b) {
      const int dim = static_cast<int>(binary ? in.binary<int>() : in.integer());
      binary ? (void)in.binary<int>() : (void)in.integer();
      const int parametric = static_cast<int>(binary ? in.binary<int>() : in.integer());
      const std::size_t n = in.count(size(), binary ? 32 : 8, "node");
      std::vector<std::size_t> tags(n);
      for (auto& t : tags) t = static_cast<std::size_t>(size());
      for (std::size_t i = 0; i < n; ++i) {
        Point p{real(), real(), real()};
        for (int k = 0; k < (parametric ? dim : 0); ++k) real();
        add_node(tags[i], p);
      }
    }
    in.expect("$EndNodes");
  }
  // $PhysicalNames: a count, then per name its dimension, its tag and the name in quotes.
  void physical_names() {
    const std::size_t n = in.count(in.integer(), 6, "physical name");
    for (std::size_t k = 0; k < n; ++k) {
      const long long dim = in.integer(), tag = in.integer();
      if (dim < 0 || dim > 3 || tag <= 0 || tag > std::numeric_limits<int>::max())
        in.fail("physical name with dimension " + std::to_string(dim) + " and tag " + std::to_string(tag));
      out.physical_names[{static_cast<int>(dim), static_cast<int>(tag)}] = in.quoted();
    }
    in.expect("$EndPhysicalNames");
  }

  // $NodeData: string tags (the first is the view's name), real tags, integer tags (time step, components, count),
  // then per node its tag and its components; the first component is kept.
  void node_data() {
    const long long strings = in.integer();
    if (strings < 0 || strings > 64) in.fail("$NodeData with " + std::to_string(strings) + " string tags");
    std::string name;
    for (long long i = 0; i < strings; ++i) {
      std::string w = in.word();
      if (w.size() >= 2 && w.front() == '"' && w.back() == '"') w = w.substr(1, w.size() - 2);
      if (i == 0) name = w;
    }
    const long long reals = in.integer();
    if (reals < 0 || reals > 64) in.fail("$NodeData with " + std::to_string(reals) + " real tags");
    for (long long i = 0; i < reals; ++i) in.real();
    const long long ints = in.integer();
    if (ints < 3 || ints > 64) in.fail("$NodeData needs a time step, a component count and a node count");
    std::vector<long long> tags;
    for (long long i = 0; i < ints; ++i) tags.push_back(in.integer());
    const long long components = tags[1], count = tags[2];
    if (components < 1 || components > 9) in.fail("$NodeData with " + std::to_string(components) + " components");
    if (count < 0 || count > static_cast<long long>(out.nodes.size()))
      in.fail("$NodeData for " + std::to_string(count) + " nodes of " + std::to_string(out.nodes.size()));
    std::vector<double>& values = out.node_data[name];
    values.assign(out.nodes.size(), std::numeric_limits<double>::quiet_NaN());
    if (binary) in.end_line();
    for (long long i = 0; i < count; ++i) {
      const long long tag = binary ? in.binary<int>() : in.integer();
      const int node = tag < 0 ? -1 : index.find(static_cast<std::size_t>(tag));
      if (node < 0) in.fail("$NodeData for node " + std::to_string(tag) + ", which is not defined");
      values[static_cast<std::size_t>(node)] = real();
      for (long long k = 1; k < components; ++k) real();
    }
    in.expect("$EndNodeData");
  }
  void elements41() {
    const auto size = [&] { return binary ? static_cast<long long>(in.binary<std::uint64_t>()) : in.integer(); };
    const std::size_t blocks = in.count(size(), binary ? 20 : 8, "element block");
    size();
    size();
    size();
    std::vector<long long> tags;
    for (std::size_t b = 0; b < blocks; ++b) {
      const int dim = static_cast<int>(binary ? in.binary<int>() : in.integer());
      const int entity = static_cast<int>(binary ? in.binary<int>() : in.integer());
      const int type = static_cast<int>(binary ? in.binary<int>() : in.integer());
      const int nn = known_nodes(type);
      const std::size_t n = in.count(size(), static_cast<std::size_t>(1 + nn) * (binary ? 8 : 2), "element");
      const auto it = entity_physical.find({dim, entity});
      const int physical = it == entity_physical.end() ? 0 : it->second;
      tags.resize(static_cast<std::size_t>(nn));
      for (std::size_t i = 0; i < n; ++i) {
        size();  // element tag
        for (auto& t : tags) t = size();
        add_element(type, physical, entity, tags);
      }
    }
    in.expect("$EndElements");
  }

  // ---- MSH 2.2 ----
  void nodes22() {
    const std::size_t n = in.count(in.integer(), binary ? 28 : 8, "node");
    if (binary) in.end_line();
    for (std::size_t i = 0; i < n; ++i) {
      const long long tag = binary ? in.binary<int>() : in.integer();
      Point p{real(), real(), real()};
      add_node(static_cast<std::size_t>(tag), p);
    }
    in.expect("$EndNodes");
  }
  void elements22() {
    const std::size_t n = in.count(in.integer(), 8, "element");
    std::vector<long long> tags;
    if (!binary) {
      for (std::size_t i = 0; i < n; ++i) {
        in.integer();
        const int type = static_cast<int>(in.integer());
        const std::size_t ntags = in.count(in.integer(), 2, "element tag");
        int physical = 0, entity = 0;
        for (std::size_t k = 0; k < ntags; ++k) {
          const int t = static_cast<int>(in.integer());
          if (k == 0) physical = t;
          if (k == 1) entity = t;
        }
        tags.resize(static_cast<std::size_t>(known_nodes(type)));
        for (auto& t : tags) t = in.integer();
        add_element(type, physical, entity, tags);
      }
    } else {
      in.end_line();
      for (std::size_t done = 0; done < n;) {
        const int type = in.binary<int>();
        const int follow = in.binary<int>();
        const int ntags = in.binary<int>();
        if (follow <= 0 || ntags < 0) in.fail("bad binary element header");
        tags.resize(static_cast<std::size_t>(known_nodes(type)));
        in.count(follow, (1 + static_cast<std::size_t>(ntags) + tags.size()) * 4, "element");
        for (int i = 0; i < follow; ++i) {
          in.binary<int>();
          int physical = 0, entity = 0;
          for (int k = 0; k < ntags; ++k) {
            const int t = in.binary<int>();
            if (k == 0) physical = t;
            if (k == 1) entity = t;
          }
          for (auto& t : tags) t = in.binary<int>();
          add_element(type, physical, entity, tags);
        }
        done += static_cast<std::size_t>(follow);
      }
    }
    in.expect("$EndElements");
  }
};

}  // namespace

Content read(const std::string& path, bool elements) {
  detail::Scanner in(path, detail::read_whole_file(path), "Gmsh .msh");

  in.expect("$MeshFormat");
  const std::string version = in.word();
  const long long file_type = in.integer();
  const long long data_size = in.integer();
  const bool v41 = version.rfind("4.", 0) == 0;
  if (!v41 && version.rfind("2.", 0) != 0) in.fail("version " + version + " is not supported (2.2 or 4.1)");
  if (v41 && version != "4.1") in.fail("version " + version + " is not supported (4.1)");
  if (file_type == 1) {
    if (data_size != 8) in.fail("binary data size " + std::to_string(data_size) + " is not 8");
    in.end_line();
    in.set_binary();
    if (in.binary<int>() != 1) in.fail("binary file of the other endianness");
  }
  in.expect("$EndMeshFormat");

  Reader r{in, file_type == 1, {}, {}, {}};
  bool nodes_seen = false, elements_seen = false;
  while (!in.at_end()) {
    const std::string section = in.word();
    if (section == "$Entities" && v41) {
      if (r.binary) in.end_line();
      r.entities41();
    } else if (section == "$Nodes") {
      if (r.binary && v41) in.end_line();
      v41 ? r.nodes41() : r.nodes22();
      nodes_seen = true;
    } else if (section == "$Elements") {
      if (!nodes_seen) in.fail("$Elements before $Nodes");
      if (r.binary && v41) in.end_line();
      v41 ? r.elements41() : r.elements22();
      elements_seen = true;
    } else if (section == "$PhysicalNames") {
      r.physical_names();
    } else if (section == "$NodeData") {
      if (!nodes_seen) in.fail("$NodeData before $Nodes");
      r.node_data();
    } else if (section.size() > 1 && section[0] == '$') {
      in.skip_to("$End" + section.substr(1));
    } else {
      in.fail("unexpected '" + section.substr(0, 40) + "'");
    }
  }
  if (elements && !elements_seen) in.fail("no $Elements section");
  return std::move(r.out);
}

}  // namespace hexdom::msh
