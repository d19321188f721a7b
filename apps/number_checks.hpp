// The command line's number checks (CLI11 validators), kept apart from the commands.
#pragma once
#include <CLI/CLI.hpp>
#include <cmath>
#include <sstream>
#include <string>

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
