// The paper's comparison as the tests run it: one input meshed twice, everything equal but the insertion order.
#pragma once
#include <cstdio>
#include <string>

#include "hexdom/pipeline.hpp"

struct SmoothAndFrontal {
  hexdom::MeshResult smooth, frontal;
};

// Meshes `file` with `o` in both insertion orders and prints the pair of hex ratios under `label`.
inline SmoothAndFrontal smooth_and_frontal(const std::string& file, hexdom::MeshOptions o, const char* label) {
  SmoothAndFrontal r;
  o.insertion.mode = hexdom::Insertion::smooth;
  r.smooth = hexdom::mesh_file(file, o);
  o.insertion.mode = hexdom::Insertion::frontal;
  r.frontal = hexdom::mesh_file(file, o);
  std::printf("%s: smooth %.1f %% / %.1f %% (%zu vertices), frontal %.1f %% / %.1f %% (%zu)\n", label,
              100 * r.smooth.stats.hex_ratio_number, 100 * r.smooth.stats.hex_ratio_volume, r.smooth.stats.vertices,
              100 * r.frontal.stats.hex_ratio_number, 100 * r.frontal.stats.hex_ratio_volume, r.frontal.stats.vertices);
  return r;
}
