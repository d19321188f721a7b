// A remeshing's defects remeshed again where they are: one size does not fit a part whose walls or gaps are smaller
// than it, and halving the size everywhere costs far more triangles than the defects' region needs.
#pragma once
#include "hexdom/validate.hpp"
#include "resample/remesh_patches.hpp"

namespace hexdom::resampling {

// The triangles of `r` (remeshed as `request` asked) that are in a defect of the validation (crossing, degenerate)
// or have a corner under `angle_floor` degrees, and two rings around them, remeshed again at half the size, twice at
// most. Returns the final surface's report; `rounds` says how many times it was remeshed again.
SurfaceReport remesh_again_at_defects(Surface& r, const RemeshRequest& request, double angle_floor, int* rounds);

}  // namespace hexdom::resampling
