#include "engine/observables/OnsetTracker.hpp"

#include "engine/observables/SurfaceObservables.hpp"

namespace gyrify {

void OnsetTracker::add(double theta, double mean_sq_curvature) {
  thetas_.push_back(theta);
  curvatures_.push_back(mean_sq_curvature);
  if (onset_index_ < 0 && reaches_threshold(mean_sq_curvature, threshold_)) onset_index_ = int(thetas_.size()) - 1;
}

int OnsetTracker::steps_past_onset() const { return onset_index_ < 0 ? -1 : int(thetas_.size()) - 1 - onset_index_; }

double OnsetTracker::theta_c_between_steps() const {
  return first_crossing(thetas_, curvatures_, threshold_, geometric_);
}

}  // namespace gyrify
