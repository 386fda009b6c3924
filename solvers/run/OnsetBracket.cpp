#include "solvers/run/OnsetBracket.hpp"

#include <cmath>
#include <cstdio>

#include <Tpetra_Vector.hpp>

#include "engine/observables/SurfaceObservables.hpp"
#include "solvers/SlabModelEvaluator.hpp"
#include "solvers/StepSolver.hpp"

namespace gyrify {

OnsetBracket bracket_onset(StepSolver& solver, const Vector& state_below, OnsetEnd below, OnsetEnd above, int step,
                           const CurvatureOf& mean_sq_curvature, const ObservablesSpec& spec) {
  OnsetBracket b;
  b.below = below;
  b.above = above;
  Vector lower(state_below, Teuchos::Copy), trial(state_below, Teuchos::Copy);
  const double width = spec.onset_bracket * (1.0 + 1e-9);
  while (spec.onset_bracket > 0.0 && b.above.theta - b.below.theta > width) {
    const double mid = 0.5 * (b.below.theta + b.above.theta);
    trial.update(1.0, lower, 0.0);
    solver.model().set_growth(mid, step);
    const StepOutcome outcome = solver.solve(trial, true);
    ++b.solves;
    b.newton_iterations += outcome.newton_iterations;
    if (!outcome.converged) {
      char text[160];
      std::snprintf(text, sizeof text, "the re-solve at theta = %.6f did not converge", mid);
      b.reason = text;
      break;
    }
    const OnsetEnd at{mid, mean_sq_curvature(trial)};
    if (reaches_threshold(at.mean_sq_curvature, spec.curvature_threshold)) {
      b.above = at;
    } else {
      b.below = at;
      lower.update(1.0, trial, 0.0);
    }
  }
  b.theta_c = first_crossing({b.below.theta, b.above.theta}, {b.below.mean_sq_curvature, b.above.mean_sq_curvature},
                             spec.curvature_threshold, spec.onset_interpolation == OnsetInterpolation::geometric);
  return b;
}

}  // namespace gyrify
