#include "solvers/GrowthContinuation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include <Tpetra_Vector.hpp>

namespace gyrify {

namespace {

void accumulate(StepOutcome& total, const StepOutcome& attempt) {
  total.newton_iterations += attempt.newton_iterations;
  total.linear_iterations += attempt.linear_iterations;
  total.pseudo_transient_iterations += attempt.pseudo_transient_iterations;
  total.residual_norm = attempt.residual_norm;
  total.converged = attempt.converged;
  total.method = attempt.method;
  total.residual_history = attempt.residual_history;
  total.converged_by_pseudo_transient = attempt.converged_by_pseudo_transient;
  total.negative_eigenvalues = attempt.negative_eigenvalues;
}

}  // namespace

GrowthContinuation::GrowthContinuation(Assembler& assembler, StepSolver& solver, const GrowthSpec& growth)
    : previous_(assembler.create_vector()),
      scratch_(assembler.create_vector()),
      assembler_(assembler),
      solver_(solver),
      growth_(growth) {}

double GrowthContinuation::next_target(double theta, double increment) const {
  // Never cross the nominal grid start + k * step.
  const double k = std::floor((theta - growth_.start) / growth_.step + 1e-6);
  const double next_grid = growth_.start + (k + 1.0) * growth_.step;
  return std::min({theta + increment, next_grid, growth_.stop});
}

void GrowthContinuation::remember(const Vector& u, double theta) {
  previous_->update(1.0, u, 0.0);
  previous_theta_ = theta;
  has_previous_ = true;
}

bool GrowthContinuation::predict(Vector& trial, const Vector& u, double theta, double target) {
  trial.update(1.0, u, 0.0);
  if (growth_.predictor != "secant" || !has_previous_ || !(theta > previous_theta_)) return false;
  const bool finite_last = assembler_.residual(u, *scratch_);
  const double last = finite_last ? scratch_->norm2() : std::numeric_limits<double>::infinity();
  const double s = (target - theta) / (theta - previous_theta_);
  trial.update(-s, *previous_, 1.0 + s);
  const bool finite = assembler_.residual(trial, *scratch_);
  if (finite && scratch_->norm2() < last) return true;
  trial.update(1.0, u, 0.0);
  return false;
}

ContinuationResult GrowthContinuation::run(Vector& u, const StepCallback& on_step, const StopQuery& should_stop,
                                           const ContinuationStart* start) {
  using clock = std::chrono::steady_clock;
  ContinuationResult result;
  Vector trial(u, Teuchos::Copy);
  const double eps = 1e-9 * growth_.step;
  double theta = growth_.start;
  double increment = growth_.step;
  bool first = true;
  if (start) {
    theta = start->theta;
    increment = start->increment;
    result.steps = start->steps;
    result.total_cuts = start->total_cuts;
    result.last_theta = theta;
    first = false;
    if (start->previous) remember(*start->previous, start->previous_theta);
  }

  while (first || theta < growth_.stop - eps) {
    if (should_stop && should_stop()) {
      result.status = at_theta("interrupted", theta);
      result.next_increment = increment;
      return result;
    }
    StepRecord rec;
    rec.index = result.steps;
    const auto t0 = clock::now();
    double target = theta;
    for (;;) {
      if (!first) target = next_target(theta, increment);
      assembler_.set_growth(target, rec.index);
      predict(trial, u, theta, target);
      const bool allow_ptc = first || increment <= 0.25 * growth_.step + eps;
      const StepOutcome attempt = solver_.solve(trial, allow_ptc);
      accumulate(rec.outcome, attempt);
      if (attempt.converged) break;
      ++rec.cuts;
      increment *= 0.5;
      if (first || increment < growth_.min_step * (1.0 - 1e-12)) {
        result.status = at_theta("failed", target);
        result.total_cuts += rec.cuts;
        assembler_.set_growth(theta, rec.index);
        return result;
      }
    }
    if (!first) remember(u, theta);
    u.update(1.0, trial, 0.0);
    if (branch_switch_ && !branch_switch_->done()) {
      BranchSwitchRecord b;
      try {
        b = branch_switch_->after_step(u);
      } catch (const std::exception& e) {
        // An optional analysis: the run goes on from the converged state, without switching.
        u.update(1.0, trial, 0.0);
        branch_switch_ = nullptr;
        result.branch_switch_failure = at_theta("failed", target) + ": " + e.what();
      }
      rec.stability_tested = b.tested;
      rec.negative_eigenvalue = b.eigenvalue;
      rec.branch_switched = b.switched;
      if (b.switched) {
        has_previous_ = false;  // the secant through the old branch points nowhere useful
        const std::string method = rec.outcome.method;
        accumulate(rec.outcome, b.descent);
        rec.outcome.method = method;
      }
    }
    rec.increment = target - theta;
    theta = target;
    rec.theta = theta;
    rec.energy = assembler_.energy(u);
    rec.min_det_F = assembler_.min_det_F(u);
    rec.wall_seconds = std::chrono::duration<double>(clock::now() - t0).count();
    result.last_theta = theta;
    result.total_cuts += rec.cuts;
    ++result.steps;
    if (rec.cuts == 0) increment = std::min(growth_.step, 2.0 * increment);
    first = false;
    rec.next_increment = increment;
    rec.total_cuts = result.total_cuts;
    if (on_step && !on_step(rec, u)) break;
  }
  result.next_increment = increment;
  result.converged = true;
  result.status = "converged";
  return result;
}

}  // namespace gyrify
