#include "hexdom/report.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace hexdom {

namespace {

using nlohmann::ordered_json;

ordered_json box_json(const BoundingBox& b) {
  return {{"min", {b.min[0], b.min[1], b.min[2]}}, {"max", {b.max[0], b.max[1], b.max[2]}}};
}

std::string format(const char* fmt, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, fmt, v);
  return buffer;
}

}  // namespace

std::string to_json(const SurfaceReport& r, const std::string& input) {
  ordered_json j;
  j["schema"] = "hexdom.check";
  j["schema_version"] = report_schema_version;
  j["input"] = input;
  j["valid"] = r.valid();
  if (!r.valid()) j["refusal"] = r.refusal;
  j["vertices"] = r.vertices;
  j["triangles"] = r.triangles;
  j["edges"] = r.edges;
  j["components"] = r.components;
  j["genus"] = r.genus;
  j["volume"] = r.volume;
  j["area"] = r.area;
  j["bounding_box"] = box_json(r.box);
  j["sharp_edges"] = r.sharp_edges;
  j["min_angle_degrees"] = r.min_angle;
  j["defects"] = {{"boundary_edges", r.boundary_edges},
                  {"non_manifold_edges", r.non_manifold_edges},
                  {"non_manifold_vertices", r.non_manifold_vertices},
                  {"degenerate_triangles", r.degenerate_triangles},
                  {"duplicate_triangles", r.duplicate_triangles},
                  {"self_intersections", r.self_intersections},
                  {"misoriented_edges", r.misoriented_edges}};
  if (r.self_intersections > 0) j["defects"]["first_intersecting_pair"] = {r.intersecting_pair.first, r.intersecting_pair.second};
  j["repairs"] = r.repairs;
  return j.dump(2);
}

std::string to_json(const MeshStats& s, const std::string& input) {
  ordered_json j;
  j["schema"] = "hexdom.stats";
  j["schema_version"] = report_schema_version;
  j["input"] = input;
  j["vertices"] = s.vertices;
  j["cells"] = s.cells;
  ordered_json types = ordered_json::object();
  for (int t = 0; t < cell_type_count; ++t) {
    const CellTypeStats& c = s.by_type[t];
    types[std::string(cell_type_name(static_cast<CellType>(t)))] = {{"count", c.count},
                                                                     {"volume", c.volume},
                                                                     {"min_quality", c.min_quality},
                                                                     {"mean_quality", c.mean_quality},
                                                                     {"inverted", c.inverted}};
  }
  j["cells_by_type"] = types;
  j["volume"] = s.volume;
  j["hex_ratio"] = {{"number", s.hex_ratio_number}, {"volume", s.hex_ratio_volume}};
  j["boundary"] = {{"triangles", s.boundary_triangles},
                   {"quads", s.boundary_quads},
                   {"enclosed_volume", s.boundary_volume}};
  j["conformity"] = {{"conforming", s.conforming()},
                     {"interior_faces", s.interior_faces},
                     {"non_manifold_faces", s.non_manifold_faces},
                     {"hanging_quads", s.hanging_quads}};
  j["validity"] = {{"valid", s.valid()}, {"inverted_cells", s.inverted_cells}, {"zero_volume_cells", s.zero_volume_cells}};
  return j.dump(2);
}

std::string summary(const SurfaceReport& r) {
  std::ostringstream o;
  o << r.vertices << " vertices, " << r.triangles << " triangles, " << r.components << " component"
    << (r.components == 1 ? "" : "s") << ", genus " << r.genus << "\n";
  o << "volume " << format("%.6g", r.volume) << ", area " << format("%.6g", r.area) << ", bounding box ["
    << format("%.4g", r.box.min[0]) << ", " << format("%.4g", r.box.min[1]) << ", " << format("%.4g", r.box.min[2])
    << "] - [" << format("%.4g", r.box.max[0]) << ", " << format("%.4g", r.box.max[1]) << ", "
    << format("%.4g", r.box.max[2]) << "]\n";
  o << r.sharp_edges << " sharp edges, smallest angle " << format("%.3g", r.min_angle) << " deg\n";
  o << "defects: boundary edges " << r.boundary_edges << ", non-manifold edges " << r.non_manifold_edges
    << ", non-manifold vertices " << r.non_manifold_vertices << ", degenerate " << r.degenerate_triangles
    << ", duplicate " << r.duplicate_triangles << ", self-intersecting pairs " << r.self_intersections
    << ", mis-oriented edges " << r.misoriented_edges << "\n";
  for (const std::string& repair : r.repairs) o << "repaired: " << repair << "\n";
  o << (r.valid() ? "valid closed solid" : "invalid: " + r.refusal) << "\n";
  return o.str();
}

std::string summary(const MeshStats& s) {
  std::ostringstream o;
  o << s.vertices << " vertices, " << s.cells << " cells\n";
  for (int t = cell_type_count - 1; t >= 0; --t) {
    const CellTypeStats& c = s.by_type[t];
    if (c.count == 0) continue;
    o << "  " << cell_type_name(static_cast<CellType>(t)) << ": " << c.count << "  (quality min "
      << format("%.3f", c.min_quality) << ", mean " << format("%.3f", c.mean_quality) << ", inverted " << c.inverted
      << ")\n";
  }
  o << "hex ratio: " << format("%.1f", 100 * s.hex_ratio_number) << " % by number, "
    << format("%.1f", 100 * s.hex_ratio_volume) << " % by volume\n";
  o << "volume " << format("%.9g", s.volume) << " (boundary encloses " << format("%.9g", s.boundary_volume)
    << "), boundary " << s.boundary_triangles << " triangles + " << s.boundary_quads << " quads\n";
  o << "conformity: " << (s.conforming() ? "conforming" : "NOT conforming") << " (" << s.non_manifold_faces
    << " faces shared by more than two cells, " << s.hanging_quads << " hanging quads)\n";
  o << "validity: " << (s.valid() ? "valid" : "NOT valid") << " (" << s.inverted_cells << " inverted, "
    << s.zero_volume_cells << " zero-volume cells)\n";
  return o.str();
}

}  // namespace hexdom
