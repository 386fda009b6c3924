// Solves one growth step, R(u; theta) = 0, with NOX (docs/physics.md, Solving a growth step):
//  1. line-search Newton (backtracking on ||R||); linear solves by the direct route (MUMPS
//     L D L^T, which also gives the inertia) or Krylov + AMG (solvers/LinearSolverSetup.hpp). On
//     the direct route Newton stops as soon as a factored tangent is indefinite;
//  2. then, or if Newton fails and the caller allows it, an energy descent that follows W
//     downhill where the tangent is indefinite (across a snap-through): on the direct route the
//     inertia-shifted Newton descent (solvers/InertiaDescent.hpp); on the Krylov route
//     pseudo-transient continuation (M/delta + K) du = -R with delta grown by switched evolution
//     relaxation and a backtracking line search on W, in chunks that re-choose delta (larger
//     after a chunk that ran out, smaller after a failed line search); then line-search Newton
//     again from where it stopped.
// See docs/solver.md for why and for measured behaviour.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/assembly/Assembler.hpp"

namespace gyrify {

class SlabModelEvaluator;
class SymmetricFactorization;

// The stages of a solve: line-search Newton, then (when allowed and needed) the energy descent.
enum class SolveStage { newton, descent };

struct StepOutcome {
  bool converged = false;
  int newton_iterations = 0;  // all nonlinear iterations, both stages
  int linear_iterations = 0;  // all Krylov iterations
  int descent_iterations = 0;
  double residual_norm = 0.0;                  // ||R||_2 at the end
  SolveStage last_stage = SolveStage::newton;  // descent: the energy descent was used
  bool converged_by_descent = false;           // the solve that converged was the descent
  bool descent_ran_out = false;                // the descent stopped at its iteration budget
  // Negative eigenvalues of the tangent at the converged state (the inertia of its L D L^T
  // factorisation); -1 off the direct route or when not converged.
  long long negative_eigenvalues = -1;
  // ||R||_2 of every iterate of the last NOX solve (for a converged step: the one that
  // converged), the starting iterate first.
  std::vector<double> residual_history;
};

class StepSolver {
 public:
  StepSolver(Assembler& assembler, const Scene& scene);
  ~StepSolver();

  // Starts from u and leaves the final iterate in u (converged or not). First refreshes the
  // Jacobian's graph for the contact pairs near each other at u.
  // The descent's budget is solver.newton.descent_max_iterations times `descent_budget_factor`.
  StepOutcome solve(Vector& u, bool allow_descent, int descent_budget_factor = 1);
  // Line-search Newton alone (no descent; on the direct route it stops at the first indefinite
  // tangent): for a trial that only a plainly stable state may end (growth.max_step).
  StepOutcome solve_by_newton(Vector& u);
  // Descends the energy from u first (the descent stage), then converges with Newton
  // from where it ended: for leaving an unstable equilibrium (BranchSwitch).
  StepOutcome descend(Vector& u);

  // Collective. The number of eigenvalues of (K(u), M) below -shift, counted as the negative
  // pivots of the factorisation of K(u) + shift M; -1 off the direct route or if the
  // factorisation fails.
  long long negative_eigenvalues(const Vector& u, double shift = 0.0);
  bool direct() const;
  // The direct route's factorisation (the last matrix factored: a Newton tangent or the one of
  // negative_eigenvalues); nullptr off the direct route.
  SymmetricFactorization* factorization() const;

  // Convergence threshold on ||R||_2 in force units.
  double tolerance() const;

  // The discrete problem it solves, with the growth as its parameter (solvers/SlabModelEvaluator.hpp).
  SlabModelEvaluator& model();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gyrify
