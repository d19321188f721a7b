// The tables: text, markdown and CSV rendering, and the batch summary's rows.
#include <algorithm>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hexdom/error.hpp"
#include "report/internal.hpp"

namespace hexdom {

namespace report_detail {

std::string render_table(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows,
                         TableFormat f, const std::string& align) {
  std::ostringstream o;
  if (f == TableFormat::csv) {
    // RFC 4180: a field with a comma, a quote or a line break is quoted, its quotes doubled.
    const auto field = [](const std::string& v) {
      if (v.find_first_of(",\"\n") == std::string::npos) return v;
      std::string q = "\"";
      for (char ch : v) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
      return q + "\"";
    };
    for (std::size_t k = 0; k < head.size(); ++k) o << (k ? "," : "") << field(head[k]);
    o << "\n";
    for (const auto& r : rows) {
      for (std::size_t k = 0; k < r.size(); ++k) o << (k ? "," : "") << field(r[k]);
      o << "\n";
    }
    return o.str();
  }
  if (f == TableFormat::markdown) {
    o << "|";
    for (const std::string& h : head) o << " " << h << " |";
    o << "\n|";
    for (std::size_t k = 0; k < head.size(); ++k) o << (align[k] == 'l' ? "---|" : "---:|");
    o << "\n";
    for (const auto& r : rows) {
      o << "|";
      for (const std::string& c : r) {
        std::string cell;  // a '|' in a cell (an error message) would end it
        for (char ch : c) cell += ch == '|' ? std::string("\\|") : std::string(1, ch);
        o << " " << cell << " |";
      }
      o << "\n";
    }
    return o.str();
  }
  std::vector<std::vector<std::string>> all{head};
  all.insert(all.end(), rows.begin(), rows.end());
  std::vector<std::size_t> width(head.size(), 0);
  for (const auto& r : all)
    for (std::size_t k = 0; k < r.size(); ++k) width[k] = std::max(width[k], r[k].size());
  for (const auto& r : all) {
    std::string line;
    for (std::size_t k = 0; k < r.size(); ++k) {
      const std::string pad(width[k] - r[k].size(), ' ');
      line += (k ? "  " : "") + (align[k] == 'l' ? r[k] + pad : pad + r[k]);
    }
    o << line.substr(0, line.find_last_not_of(' ') + 1) << "\n";
  }
  return o.str();
}

}  // namespace report_detail

BatchRow batch_row(const std::string& path, const std::string& report, const std::string& status) {
  const nlohmann::json j = nlohmann::json::parse(report, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("schema", "") != "hexdom.mesh" || !j.contains("stats"))
    throw Error(ExitCode::unreadable_input, path + ": not a mesh report (hexdom mesh --report)");
  try {
    const nlohmann::json& s = j.at("stats");
    BatchRow row;
    const std::string input = j.at("input").get<std::string>();
    row.part = input.substr(input.find_last_of('/') + 1);
    row.part = row.part.substr(0, row.part.find_last_of('.'));
    row.status = status;
    row.cells = s.at("cells").get<std::size_t>();
    row.hex_ratio_number = s.at("hex_ratio").at("number").get<double>();
    row.hex_ratio_volume = s.at("hex_ratio").at("volume").get<double>();
    row.worst_quality = std::numeric_limits<double>::quiet_NaN();
    for (const auto& [type, t] : s.at("cells_by_type").items())
      if (t.at("count").get<std::size_t>() > 0 &&
          !(t.at("min_quality").get<double>() >= row.worst_quality))  // NaN: the first type
        row.worst_quality = t.at("min_quality").get<double>();
    row.seconds = j.at("total_seconds").get<double>();
    row.peak_memory = j.at("peak_memory_bytes").get<std::size_t>();
    return row;
  } catch (const nlohmann::json::exception& e) {
    throw Error(ExitCode::unreadable_input, path + ": not a mesh report (" + e.what() + ")");
  }
}

std::string batch_summary(const std::vector<BatchRow>& rows, TableFormat f) {
  using report_detail::format;
  if (f == TableFormat::json) {
    nlohmann::ordered_json j = nlohmann::ordered_json::array();
    for (const BatchRow& r : rows) {
      nlohmann::ordered_json o{{"part", r.part}, {"status", r.status}};
      if (r.status == "failed") {
        o["error"] = r.error;
        o["exit_code"] = r.exit_code;
      } else {
        o["cells"] = r.cells;
        o["hex_ratio"] = {{"number", r.hex_ratio_number}, {"volume", r.hex_ratio_volume}};
        o["worst_quality"] = r.worst_quality;
      }
      o["seconds"] = r.seconds;
      o["peak_memory_bytes"] = r.peak_memory;
      j.push_back(o);
    }
    return j.dump(2) + "\n";
  }
  const std::vector<std::string> head{"part",          "status",  "cells",   "hex % number", "hex % volume",
                                      "worst quality", "seconds", "peak MB", "error"};
  std::vector<std::vector<std::string>> cells;
  for (const BatchRow& r : rows) {
    const bool failed = r.status == "failed";
    cells.push_back({r.part, r.status, failed ? "" : std::to_string(r.cells),
                     failed ? "" : format("%.1f", 100 * r.hex_ratio_number),
                     failed ? "" : format("%.1f", 100 * r.hex_ratio_volume),
                     failed ? "" : format("%.3f", r.worst_quality), format("%.2f", r.seconds),
                     format("%.0f", r.peak_memory / 1048576.0), r.error});
  }
  return report_detail::render_table(head, cells, f, "llrrrrrrl");
}

}  // namespace hexdom
