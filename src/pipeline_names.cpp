// The names of the pipeline's stages and boundary outcomes, and the stage times summed.
#include "hexdom/pipeline.hpp"

namespace hexdom {

const char* stage_name(Stage s) {
  switch (s) {
    case Stage::read:
      return "read";
    case Stage::validate:
      return "validate";
    case Stage::features_and_cross_field:
      return "features and cross field";
    case Stage::size_field:
      return "size field";
    case Stage::features:
      return "features";
    case Stage::cross_field:
      return "cross field";
    case Stage::boundary_resampling:
      return "boundary resampling";
    case Stage::background_mesh:
      return "background mesh";
    case Stage::smoothing:
      return "smoothing";
    case Stage::point_insertion:
      return "point insertion";
    case Stage::tetrahedralize:
      return "tetrahedralize";
    case Stage::recombine:
      return "recombine";
    case Stage::optimization:
      return "optimization";
    case Stage::statistics:
      return "statistics";
    case Stage::measures:
      return "measures";
  }
  return "?";
}

double seconds_of(const Timings& timings, Stage stage) {
  double t = 0;
  for (const StageTime& s : timings)
    if (s.stage == stage) t += s.seconds;
  return t;
}

double total_seconds(const Timings& timings) {
  double t = 0;
  for (const StageTime& s : timings) t += s.seconds;
  return t;
}

const char* boundary_outcome_name(BoundaryOutcome b) {
  switch (b) {
    case BoundaryOutcome::resampled:
      return "resampled";
    case BoundaryOutcome::partly_remeshed:
      return "partly remeshed";
    case BoundaryOutcome::remeshed:
      return "remeshed";
    case BoundaryOutcome::partly_resampled:
      return "partly resampled";
    case BoundaryOutcome::kept:
      return "kept";
  }
  return "?";
}

}  // namespace hexdom
