// Machine-readable reports (JSON, schema in docs/report-schema.md) and the short human summaries the CLI prints.
#pragma once
#include <string>

#include "hexdom/stats.hpp"
#include "hexdom/validate.hpp"

namespace hexdom {

constexpr int report_schema_version = 1;

std::string to_json(const SurfaceReport& report, const std::string& input);
std::string to_json(const MeshStats& stats, const std::string& input);

std::string summary(const SurfaceReport& report);
std::string summary(const MeshStats& stats);

}  // namespace hexdom
