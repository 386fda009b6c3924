#include "solvers/GrowthContinuation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include <Tpetra_Vector.hpp>

#include "solvers/SlabModelEvaluator.hpp"
#include "solvers/StopRequest.hpp"

namespace gyrify {

namespace {

// The most a step's retries multiply the descent's budget by (doubling after each attempt whose
// descent ran out of iterations).
constexpr int kMaxDescentBudget = 8;

void accumulate(StepOutcome& total, const StepOutcome& attempt) {
  total.newton_iterations += attempt.newton_iterations;
  total.linear_iterations += attempt.linear_iterations;
  total.descent_iterations += attempt.descent_iterations;
  total.residual_norm = attempt.residual_norm;
  total.converged = attempt.converged;
  total.last_stage = attempt.last_stage;
  total.residual_history = attempt.residual_history;
  total.converged_by_descent = attempt.converged_by_descent;
  total.descent_ran_out = attempt.descent_ran_out;
  total.negative_eigenvalues = attempt.negative_eigenvalues;
}

}  // namespace

GrowthContinuation::GrowthContinuation(StepSolver& solver, const GrowthSpec& growth)
    : model_(solver.model()),
      previous_(model_.create_vector()),
      scratch_(model_.create_vector()),
      converged_(model_.create_vector()),
      solver_(solver),
      growth_(growth) {}

double GrowthContinuation::next_target(double theta, double increment) const {
  // Never cross the nominal grid start + k * step (a coarse increment: its m-th point).
  const double k = std::floor((theta - growth_.start) / growth_.step + 1e-6);
  const double m = std::max(1.0, std::floor(increment / growth_.step + 1e-6));
  const double next_grid = growth_.start + (k + m) * growth_.step;
  return std::min({theta + increment, next_grid, growth_.stop});
}

double GrowthContinuation::grown_increment(const StepRecord& rec, double increment) const {
  const StepOutcome& o = rec.outcome;
  const bool stable =
      coarse_steps_ && o.last_stage == SolveStage::newton && o.negative_eigenvalues == 0 && !rec.branch.switched;
  const double largest = stable ? std::max(growth_.step, growth_.max_step) : growth_.step;
  return std::min(largest, 2.0 * increment);
}

void GrowthContinuation::remember(const Vector& u, double theta) {
  previous_->update(1.0, u, 0.0);
  previous_theta_ = theta;
  has_previous_ = true;
}

bool GrowthContinuation::predict(Vector& trial, const Vector& u, double theta, double target) {
  trial.update(1.0, u, 0.0);
  if (growth_.predictor != GrowthPredictor::secant || !has_previous_ || !(theta > previous_theta_)) return false;
  const bool finite_last = model_.residual(u, *scratch_);
  const double last = finite_last ? scratch_->norm2() : std::numeric_limits<double>::infinity();
  const double s = (target - theta) / (theta - previous_theta_);
  trial.update(-s, *previous_, 1.0 + s);
  const bool finite = model_.residual(trial, *scratch_);
  if (finite && scratch_->norm2() < last) return true;
  trial.update(1.0, u, 0.0);
  return false;
}

bool GrowthContinuation::solve_step(Vector& trial, const Vector& u, bool first, ContinuationResult& at,
                                    StepRecord& rec) {
  const double eps = 1e-9 * growth_.step;
  const double theta = at.last_theta;
  double& increment = at.next_increment;
  int descent_budget = 1;  // times solver.newton.descent_max_iterations
  for (;;) {
    const double target = first ? theta : next_target(theta, increment);
    model_.set_growth(target, rec.index);
    predict(trial, u, theta, target);
    // A coarse step (growth.max_step) is a trial of Newton alone that only a plainly stable state
    // ends; else the schedule goes on from u in the fine steps it would have taken without it.
    const bool coarse = !first && increment > growth_.step + eps;
    const bool allow_ptc = first || increment <= 0.25 * growth_.step + eps;
    const StepOutcome attempt =
        coarse ? solver_.solve_by_newton(trial) : solver_.solve(trial, allow_ptc, descent_budget);
    accumulate(rec.outcome, attempt);
    rec.theta = target;
    if (coarse && !(attempt.converged && attempt.negative_eigenvalues == 0)) {
      coarse_steps_ = false;
      increment = growth_.step;
      continue;
    }
    if (attempt.converged) return true;
    // A descent that ran out of iterations was still going downhill: the retry gets more.
    if (attempt.descent_ran_out) descent_budget = std::min(2 * descent_budget, kMaxDescentBudget);
    ++rec.cuts;
    increment *= 0.5;
    if (first || increment < growth_.min_step * (1.0 - 1e-12)) {
      at.status = at_theta(schema::status::failed, target);
      at.total_cuts += rec.cuts;
      model_.set_growth(theta, rec.index);
      return false;
    }
  }
}

void GrowthContinuation::test_branch(Vector& u, const Vector& converged, double theta, ContinuationResult& at,
                                     StepRecord& rec) {
  if (!branch_switch_ || branch_switch_->done()) return;
  BranchSwitchRecord b;
  try {
    b = branch_switch_->after_step(u);
  } catch (const StopRequested&) {
    throw;  // not a failure of the test: the step is not accepted (next_state)
  } catch (const std::exception& e) {
    // An optional analysis: the run goes on from the converged state, without switching.
    u.update(1.0, converged, 0.0);
    branch_switch_ = nullptr;
    at.branch_switch_failure = at_theta(schema::status::failed, theta) + ": " + e.what();
  }
  rec.branch = b;
  if (b.switched) {
    const SolveStage stage = rec.outcome.last_stage;
    accumulate(rec.outcome, b.descent);
    rec.outcome.last_stage = stage;
  }
}

bool GrowthContinuation::next_state(Vector& trial, const Vector& u, bool first, ContinuationResult& at,
                                    StepRecord& rec) {
  const double increment = at.next_increment;
  try {
    if (!solve_step(trial, u, first, at, rec)) return false;
    converged_->update(1.0, trial, 0.0);
    test_branch(trial, *converged_, rec.theta, at, rec);
    return true;
  } catch (const StopRequested&) {  // nothing of the step is kept: the schedule as it was
    at.next_increment = increment;
    model_.set_growth(at.last_theta, rec.index);
    throw;
  }
}

ContinuationResult GrowthContinuation::run(Vector& u, const StepCallback& on_step, const StopQuery& should_stop,
                                           const ScheduleState* start, const Vector* previous, double previous_theta) {
  using clock = std::chrono::steady_clock;
  ContinuationResult at;
  at.last_theta = growth_.start;
  at.next_increment = growth_.step;
  Vector trial(u, Teuchos::Copy);
  const double eps = 1e-9 * growth_.step;
  bool first = start == nullptr;
  if (start) static_cast<ScheduleState&>(at) = *start;
  if (start && previous) remember(*previous, previous_theta);

  while (first || at.last_theta < growth_.stop - eps) {
    if (should_stop && should_stop()) {
      at.status = at_theta(schema::status::interrupted, at.last_theta);
      return at;
    }
    if (!coarse_steps_) at.next_increment = std::min(at.next_increment, growth_.step);
    StepRecord rec;
    rec.index = at.steps;
    const auto t0 = clock::now();
    bool solved = false;
    try {
      solved = next_state(trial, u, first, at, rec);
    } catch (const StopRequested&) {  // u is the last accepted state
      at.status = at_theta(schema::status::interrupted, at.last_theta);
      return at;
    }
    if (!solved) {
      if (first) at.last_theta = 0.0;  // no state converged
      return at;
    }
    if (!first) remember(u, at.last_theta);
    if (rec.branch.switched) has_previous_ = false;  // the secant through the old branch points nowhere useful
    u.update(1.0, trial, 0.0);
    rec.increment = rec.theta - at.last_theta;
    rec.wall_seconds = std::chrono::duration<double>(clock::now() - t0).count();
    at.last_theta = rec.theta;
    at.total_cuts += rec.cuts;
    ++at.steps;
    if (rec.cuts == 0) at.next_increment = grown_increment(rec, at.next_increment);
    first = false;
    rec.schedule = at;
    if (on_step && !on_step(rec, u)) break;
  }
  at.converged = true;
  at.status = schema::status::converged;
  return at;
}

}  // namespace gyrify
