// Internal to the pipeline: one run of every stage of `hexdom mesh` with the options given (pipeline.cpp). mesh()
// (pipeline_floor.cpp) makes a second when the first is short of the quality floor at its boundary's size or holds
// too few cubes of the default h, and keeps one of the two.
#pragma once
#include <string>

#include "hexdom/pipeline.hpp"

namespace hexdom::internal {

MeshResult run_mesh(const Surface& input, const MeshOptions& options, const Progress& progress,
                    const std::string& name);

}  // namespace hexdom::internal
