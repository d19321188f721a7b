// Internal to src/report: the pieces the JSON reports and the text summaries share.
#pragma once
#include <cstdio>
#include <string>
#include <vector>

#include "hexdom/point_insertion.hpp"
#include "hexdom/report.hpp"

namespace hexdom::report_detail {

inline std::string format(const char* fmt, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, fmt, v);
  return buffer;
}

inline const char* insertion_name(Insertion i) { return i == Insertion::smooth ? "smooth" : "frontal"; }
inline const char* frame_init_name(FrameInit i) {
  return i == FrameInit::flat ? "flat" : i == FrameInit::smoothest ? "smoothest" : "nearest";
}

// A table of strings as text (aligned columns), markdown or CSV: `head` its header, `align` a letter per column, l
// (left) or r (right). (JSON tables are built by their callers.)
std::string render_table(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows,
                         TableFormat format, const std::string& align);

}  // namespace hexdom::report_detail
