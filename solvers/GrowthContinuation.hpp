// The growth schedule (docs/physics.md, Loading and Solving a growth step): theta from growth.start to growth.stop in
// steps of growth.step, each solved to static equilibrium. A step that fails is cut in half and retried from the last
// converged state; once cut twice the step solver may also use its energy descent (solver.newton.descent); below
// growth.min_step the run stops with status "failed at theta = ..." and the last converged state kept. Steps never
// cross the nominal grid start + k * step, so after a cut the schedule returns to it. With growth.max_step the
// increment doubles on the plainly stable branch up to it (grown_increment). The first step solves the state at
// theta = start itself (the equilibrium under the perturbation forces).
#pragma once

#include <functional>
#include <string>

#include "engine/io/ResultSchema.hpp"
#include "engine/io/ScheduleState.hpp"
#include "solvers/BranchSwitch.hpp"
#include "solvers/StepSolver.hpp"

namespace gyrify {

using schema::at_theta;

struct StepRecord {
  int index = 0;  // accepted steps so far (0 = the state at theta = start)
  double theta = 1.0;
  double increment = 0.0;     // theta - previous theta
  int cuts = 0;               // failed attempts before this step was accepted
  StepOutcome outcome;        // counts summed over all attempts of this step
  double wall_seconds = 0.0;  // time spent on this step, all attempts
  // With branch switching (solver.branch_switching): the stability test of the state (its
  // descent's counts are in `outcome`).
  BranchSwitchRecord branch;
  ScheduleState schedule;  // where the schedule stands after this step (for a checkpoint)
};

struct ContinuationResult : ScheduleState {
  std::string status;  // schema::status: "converged" | "failed at theta = ..." | "interrupted at theta = ..."
  bool converged = false;
  std::string branch_switch_failure;  // why branch switching stopped ("" if it did not fail)
};

class GrowthContinuation {
 public:
  // Returns false to end the schedule there (the run then counts as converged); collective:
  // every rank must return the same.
  using StepCallback = std::function<bool(const StepRecord&, const Vector& u)>;

  // Sets the growth of the solver's model (solvers/SlabModelEvaluator.hpp) step by step.
  GrowthContinuation(StepSolver& solver, const GrowthSpec& growth);

  // Collective: true on every rank when the run is to stop (e.g. a signal arrived on any rank).
  using StopQuery = std::function<bool()>;

  // Runs the schedule from u (usually 0); u ends at the last converged state. `on_step` is called
  // after every accepted step; `should_stop` is asked between steps (an interruption). With
  // `start`, continues an earlier run from its checkpoint instead of solving theta = start first
  // (u must hold the state at start->last_theta; `previous`, if given, the accepted state before
  // it, at previous_theta, for the secant predictor).
  ContinuationResult run(Vector& u, const StepCallback& on_step, const StopQuery& should_stop,
                         const ScheduleState* start = nullptr, const Vector* previous = nullptr,
                         double previous_theta = 0.0);

  // Ends the coarse steps of growth.max_step: from the next step on, increments of at most
  // growth.step (called once theta_c is reached; collective, every rank alike).
  void hold_fine_steps() { coarse_steps_ = false; }

  // Tests (and switches) every accepted state before on_step sees it; nullptr: none.
  void set_branch_switch(BranchSwitch* branch_switch) { branch_switch_ = branch_switch; }

  // The accepted state before the last one and its growth (for a checkpoint); nullptr when there
  // is none (at the start, after a branch switch).
  const Vector* previous() const { return has_previous_ ? previous_.get() : nullptr; }
  double previous_theta() const { return previous_theta_; }

 private:
  // The secant predictor (growth.predictor): sets `trial` to u + s (u - previous) with
  // s = (target - theta) / (theta - previous_theta) if that lowers ||R|| at the target growth
  // (already set), else to u. True if it predicted.
  bool predict(Vector& trial, const Vector& u, double theta, double target);
  void remember(const Vector& u, double theta);
  // The growth the step from theta tries with this increment (never past the next grid point).
  double next_target(double theta, double increment) const;
  // The increment after an accepted step without cuts: doubled, up to growth.max_step while the
  // state is plainly stable (Newton alone, a positive definite tangent) and coarse steps are
  // allowed, else up to growth.step.
  double grown_increment(const StepRecord& rec, double increment) const;
  // Solves the step from `at`, cutting the increment until it converges; false (with the status
  // set) below growth.min_step. `trial` ends at the converged state, rec.theta at its growth.
  bool solve_step(Vector& trial, const Vector& u, bool first, ContinuationResult& at, StepRecord& rec);
  // Tests the converged state u for stability and switches branch if asked (solver.branch_switching).
  void test_branch(Vector& u, const Vector& converged, double theta, ContinuationResult& at, StepRecord& rec);
  // The next state on `trial`: the step solved and tested; false when it would not converge. A
  // stop request inside propagates with the schedule as it was (its increment included).
  bool next_state(Vector& trial, const Vector& u, bool first, ContinuationResult& at, StepRecord& rec);

  SlabModelEvaluator& model_;
  RCP<Vector> previous_, scratch_, converged_;
  double previous_theta_ = 0.0;
  bool has_previous_ = false;
  BranchSwitch* branch_switch_ = nullptr;
  bool coarse_steps_ = true;
  StepSolver& solver_;
  GrowthSpec growth_;
};

}  // namespace gyrify
