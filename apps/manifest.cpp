#include "manifest.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hexdom/error.hpp"

namespace hexdom::batch {

namespace {

[[noreturn]] void refuse(const std::string& where, const std::string& why) {
  throw Error(ExitCode::unreadable_input, where + ": " + why);
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::istringstream in(text);
  for (std::string p; std::getline(in, p, separator);)
    if (!p.empty()) parts.push_back(p);
  return parts;
}

// One CSV record from `in` (RFC 4180: quoted fields may hold commas, quotes doubled and line breaks); false at the
// end of the file.
bool read_record(std::istream& in, std::vector<std::string>& fields, int& line, const std::string& path) {
  fields.clear();
  std::string field;
  bool quoted = false, any = false;
  for (char ch; in.get(ch);) {
    any = true;
    if (quoted) {
      if (ch == '"' && in.peek() == '"')
        field += '"', in.get();
      else if (ch == '"')
        quoted = false;
      else
        field += ch, line += ch == '\n';
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      fields.push_back(field), field.clear();
    } else if (ch == '\n') {
      ++line;
      break;
    } else if (ch != '\r') {
      field += ch;
    }
  }
  if (quoted) refuse(path + ":" + std::to_string(line), "a quoted field is not closed");
  if (!any) return false;
  fields.push_back(field);
  return true;
}

// The tokens of one part's columns, in the order the mesh command takes them.
void add_columns(PartSpec& part, const std::string& size, const std::vector<std::string>& groups,
                 const std::vector<std::string>& options) {
  if (!size.empty()) part.options.insert(part.options.end(), {"--size", size});
  for (const std::string& g : groups) part.options.insert(part.options.end(), {"--group", g});
  part.options.insert(part.options.end(), options.begin(), options.end());
}

std::vector<PartSpec> read_csv(std::istream& in, const std::string& path) {
  std::vector<std::string> head, fields;
  int line = 1;
  if (!read_record(in, head, line, path)) refuse(path, "empty manifest (a header line with a 'part' column first)");
  std::map<std::string, std::size_t> column;
  for (std::size_t k = 0; k < head.size(); ++k) {
    static const char* known[] = {"part", "size", "format", "groups", "options"};
    if (std::find(std::begin(known), std::end(known), head[k]) == std::end(known))
      refuse(path + ":1", "unknown column '" + head[k] + "' (part, size, format, groups, options)");
    column[head[k]] = k;
  }
  if (!column.count("part")) refuse(path + ":1", "no 'part' column");
  std::vector<PartSpec> parts;
  for (int at = line; read_record(in, fields, line, path); at = line) {
    if (fields.size() == 1 && fields[0].empty()) continue;  // a blank line
    const std::string where = path + ":" + std::to_string(at);
    if (fields.size() != head.size())
      refuse(where, std::to_string(fields.size()) + " fields where the header has " + std::to_string(head.size()));
    const auto get = [&](const char* name) { return column.count(name) ? fields[column[name]] : std::string(); };
    PartSpec p{get("part"), get("format"), {}, where};
    if (p.input.empty()) refuse(where, "no part");
    add_columns(p, get("size"), split(get("groups"), ';'), split(get("options"), ' '));
    parts.push_back(p);
  }
  return parts;
}

std::vector<PartSpec> read_json(std::istream& in, const std::string& path) {
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) refuse(path, "not valid JSON");
  if (j.is_object() && j.contains("parts")) j = j["parts"];
  if (!j.is_array()) refuse(path, "expected a list of parts, or {\"parts\": [...]}");
  std::vector<PartSpec> parts;
  for (std::size_t k = 0; k < j.size(); ++k) {
    const std::string where = path + ": part " + std::to_string(k + 1);
    const nlohmann::json& e = j[k];
    if (!e.is_object() || !e.contains("part") || !e["part"].is_string())
      refuse(where, "expected {\"part\": FILE, ...}");
    for (const auto& [key, value] : e.items())
      if (key != "part" && key != "size" && key != "format" && key != "groups" && key != "options")
        refuse(where, "unknown key '" + key + "' (part, size, format, groups, options)");
    const auto strings = [&](const char* key) {
      std::vector<std::string> v;
      if (!e.contains(key)) return v;
      if (!e[key].is_array()) refuse(where, std::string(key) + ": expected a list of strings");
      for (const auto& s : e[key]) {
        if (!s.is_string()) refuse(where, std::string(key) + ": expected a list of strings");
        v.push_back(s.get<std::string>());
      }
      return v;
    };
    std::string size;
    if (e.contains("size")) {
      if (e["size"].is_number())
        size = e["size"].dump();  // the shortest text that reads back as the same double
      else if (e["size"].is_string())
        size = e["size"].get<std::string>();
      else
        refuse(where, "size: expected a number or a percentage such as \"2%\"");
    }
    std::string format;
    if (e.contains("format")) {
      if (!e["format"].is_string()) refuse(where, "format: expected vtu, msh or inp");
      format = e["format"].get<std::string>();
    }
    PartSpec p{e["part"].get<std::string>(), format, {}, where};
    add_columns(p, size, strings("groups"), strings("options"));
    parts.push_back(p);
  }
  return parts;
}

}  // namespace

std::vector<PartSpec> read_manifest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) refuse(path, "cannot be read");
  const std::string ext = std::filesystem::path(path).extension().string();
  std::vector<PartSpec> parts;
  if (ext == ".csv")
    parts = read_csv(in, path);
  else if (ext == ".json")
    parts = read_json(in, path);
  else
    throw Error(ExitCode::usage, path + ": a manifest is a .csv or a .json file");
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  for (PartSpec& p : parts) {
    if (!p.format.empty() && p.format != "vtu" && p.format != "msh" && p.format != "inp")
      refuse(p.where, "format '" + p.format + "': expected vtu, msh or inp");
    if (std::filesystem::path(p.input).is_relative()) p.input = (folder / p.input).lexically_normal().string();
  }
  if (parts.empty()) refuse(path, "names no part");
  return parts;
}

}  // namespace hexdom::batch
