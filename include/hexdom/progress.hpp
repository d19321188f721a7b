// How far a long stage has got, for whoever wants to show it: a fraction in [0, 1] of the stage's work. Stages take
// one in their options and call it now and then; an empty one costs nothing.
#pragma once
#include <functional>

namespace hexdom {

using StageProgress = std::function<void(double fraction)>;

inline void report(const StageProgress& progress, double fraction) {
  if (progress) progress(fraction);
}

}  // namespace hexdom
