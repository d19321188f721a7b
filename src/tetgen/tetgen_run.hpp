// TetGen's library call, with its Delaunay recovery bounded in memory (src/tetgen_run.cpp says why).
#pragma once
#include <string>

#include "hexdom/progress.hpp"

class tetgenio;

namespace hexdom {

// The same steps as TetGen 1.5's tetrahedralize() for the switches hexdom uses (p, Y, q, a, A, Q, z): Delaunay
// tetrahedralization, boundary recovery, carving, Delaunay recovery, refinement, flip optimization, output.
// Throws TetGen's int error codes as TetGen does. `step` is told the share of the steps done after each.
void run_tetgen(const std::string& switches, tetgenio& in, tetgenio& out, const StageProgress& step = {});

}  // namespace hexdom
