// theta_c as a run goes (docs/physics.md, What is measured): the growth at which <C^2> first
// reaches the threshold, by first_crossing (engine/observables/SurfaceObservables.hpp, the one
// place the crossing is defined), and how many accepted steps have passed since then (for
// growth.stop_after_onset). Between the stored steps theta_c is known only to the step; once the
// crossing step has been re-solved (solvers/run/OnsetBracket.hpp) the tracker holds the final
// bracket and theta_c is interpolated inside it. Pure: no Trilinos, no MPI.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace gyrify {

// One end of a bracket of theta_c: a growth and the <C^2> of the state there.
struct OnsetEnd {
  double theta = 0.0;
  double mean_sq_curvature = 0.0;
};

// theta_c located inside the crossing step.
struct OnsetBracket {
  double theta_c = 0.0;       // interpolated inside [below, above]
  OnsetEnd below, above;      // <C^2> below the threshold at below, at or above it at above
  int solves = 0;             // trial growths solved
  int newton_iterations = 0;  // their Newton iterations (both stages)
  std::string reason;         // "" when the bracket reached observables.onset_bracket; else why not
};

class OnsetTracker {
 public:
  // geometric: interpolate the crossing in log <C^2> (observables.onset_interpolation).
  OnsetTracker(double threshold, bool geometric) : threshold_(threshold), geometric_(geometric) {}
  // One accepted step (in growth order).
  void add(double theta, double mean_sq_curvature);
  // Accepted steps after the one that reached the threshold; -1 until one has.
  int steps_past_onset() const;
  // The step that reached the threshold and the one before it (steps_past_onset() >= 1 step
  // exists before it: onset_index() >= 1).
  int onset_index() const { return onset_index_; }
  OnsetEnd end(int index) const { return {thetas_.at(std::size_t(index)), curvatures_.at(std::size_t(index))}; }
  // The crossing step re-solved (solvers/run/OnsetBracket.hpp).
  void set_bracket(const OnsetBracket& bracket) { bracket_ = bracket; }
  const std::optional<OnsetBracket>& bracket() const { return bracket_; }
  // theta_c interpolated between the accepted steps; NaN while the threshold has not been reached.
  double theta_c_between_steps() const;
  // theta_c: inside the bracket when there is one, else between the steps.
  double theta_c() const { return bracket_ ? bracket_->theta_c : theta_c_between_steps(); }
  double threshold() const { return threshold_; }
  bool geometric() const { return geometric_; }

 private:
  double threshold_;
  bool geometric_;
  std::vector<double> thetas_, curvatures_;
  int onset_index_ = -1;
  std::optional<OnsetBracket> bracket_;
};

}  // namespace gyrify
