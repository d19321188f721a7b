// Comparisons as the tests run them: one input meshed twice, everything equal but one option (the paper's: the
// insertion order).
#pragma once
#include <cstdio>
#include <string>
#include <utility>

#include "hexdom/io.hpp"
#include "hexdom/pipeline.hpp"

// `file` meshed with `o`, then with `change(o)` applied: {as given, changed}.
template <class Change>
std::pair<hexdom::MeshResult, hexdom::MeshResult> mesh_as_given_and_changed(const std::string& file,
                                                                            hexdom::MeshOptions o, Change change) {
  const hexdom::Surface surface = hexdom::read_surface(file);
  hexdom::MeshResult given = hexdom::mesh(surface, o);
  change(o);
  return {std::move(given), hexdom::mesh(surface, o)};
}

struct SmoothAndFrontal {
  hexdom::MeshResult smooth, frontal;
};

// Meshes `file` with `o` in both insertion orders and prints the pair of hex ratios under `label`.
inline SmoothAndFrontal smooth_and_frontal(const std::string& file, hexdom::MeshOptions o, const char* label) {
  o.insertion.mode = hexdom::Insertion::smooth;
  auto [smooth, frontal] =
      mesh_as_given_and_changed(file, o, [](hexdom::MeshOptions& x) { x.insertion.mode = hexdom::Insertion::frontal; });
  SmoothAndFrontal r{std::move(smooth), std::move(frontal)};
  std::printf("%s: smooth %.1f %% / %.1f %% (%zu vertices), frontal %.1f %% / %.1f %% (%zu)\n", label,
              100 * r.smooth.stats.hex_ratio_number, 100 * r.smooth.stats.hex_ratio_volume, r.smooth.stats.vertices,
              100 * r.frontal.stats.hex_ratio_number, 100 * r.frontal.stats.hex_ratio_volume, r.frontal.stats.vertices);
  return r;
}
