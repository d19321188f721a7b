// Internal to src/report: the pieces the JSON reports and the text summaries share.
#pragma once
#include <cstdio>
#include <string>

#include "hexdom/point_insertion.hpp"

namespace hexdom::report_detail {

inline std::string format(const char* fmt, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, fmt, v);
  return buffer;
}

inline const char* insertion_name(Insertion i) { return i == Insertion::smooth ? "smooth" : "frontal"; }

}  // namespace hexdom::report_detail
