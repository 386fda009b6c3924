// theta_c as a run goes (docs/physics.md, What is measured): the growth at which <C^2> first
// reaches the threshold, by first_crossing (engine/observables/SurfaceObservables.hpp, the one
// place the crossing is defined), and how many accepted steps have passed since then (for
// growth.stop_after_onset). Pure: no Trilinos, no MPI.
#pragma once

#include <vector>

namespace gyrify {

class OnsetTracker {
 public:
  // geometric: interpolate the crossing in log <C^2> (observables.onset_interpolation).
  OnsetTracker(double threshold, bool geometric) : threshold_(threshold), geometric_(geometric) {}
  // One accepted step (in growth order).
  void add(double theta, double mean_sq_curvature);
  // Accepted steps after the one that reached the threshold; -1 until one has.
  int steps_past_onset() const;
  // theta_c, interpolated between steps; NaN while the threshold has not been reached.
  double theta_c() const;

 private:
  double threshold_;
  bool geometric_;
  std::vector<double> thetas_, curvatures_;
  int onset_index_ = -1;
};

}  // namespace gyrify
