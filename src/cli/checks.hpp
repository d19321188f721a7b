// What the command line checks before any work: numbers (CLI11 validators), output extensions, output folders; and
// the commands' writes made all together or not at all.
#pragma once
#include <CLI/CLI.hpp>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include "hexdom/atomic_file.hpp"
#include "hexdom/error.hpp"

// A number in [lo, hi], finite and not subnormal (CLI11's own range checks let NaN through: every comparison with it
// is false).
inline CLI::Validator range(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0') return "'" + text + "' is not a number";
        if (!std::isfinite(v)) return "'" + text + "' is not a finite number";
        if (v != 0 && std::fabs(v) < 2.2250738585072014e-308) return "'" + text + "' is too close to 0";
        if (v < lo || v > hi) {
          std::ostringstream o;
          o << "'" << text << "' is not in [" << lo << ", " << hi << "]";
          if (hi == HUGE_VAL) o.str("'" + text + "' is not a positive number");
          return o.str();
        }
        return std::string();
      },
      "NUMBER");
}
// A positive number, finite and not subnormal.
inline CLI::Validator positive() { return range(std::nextafter(0.0, 1.0), HUGE_VAL); }

// An output's extension, checked before the work starts: a typo fails at once, not after the mesh.
inline void require_extension(const std::string& path, const std::vector<std::string>& known) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  std::string list;
  for (const std::string& k : known) {
    if (ext == k) return;
    list += std::string(list.empty() ? "" : ", ") + k;
  }
  throw hexdom::Error(hexdom::ExitCode::usage, path + ": unknown output format '" + ext + "' (use " + list + ")");
}

// Every command's outputs: their folders checked before the work starts, and their writes all made or none.
class Outputs {
 public:
  explicit Outputs(std::initializer_list<const std::string*> paths) {
    for (const std::string* p : paths)
      if (!p->empty()) hexdom::require_writable(*p);
  }
  void commit() { batch_.commit(); }

 private:
  hexdom::OutputBatch batch_;
};
