// The snap-through descent of the direct route: Newton's method on the energy W with the tangent
// made positive definite by a shift found from the inertia (a Hessian modification as in
// Nocedal & Wright, section 3.4, with the inertia test of interior-point codes):
//   (K(u) + mu M) du = -R(u),  mu >= 0 the smallest of mu_min * 8^k that leaves no negative
//                              pivot in the L D L^T factorisation,
// then a backtracking line search on W (Armijo; near convergence, where W no longer resolves
// the step, on ||R||). K + mu M positive definite makes du a descent direction of W, so the
// iterate goes downhill across a snap-through instead of stalling at the limit point; a full
// step lowers mu by 8, a failed line search raises it. Once the iterate reaches a stable state
// mu is 0 and the steps are Newton's (quadratic convergence).
// M is the lumped reference area; mu_min = 1e-4 E_GM / T0^2 (the stiffness scale of the cortex).
// The contact couplings are refreshed before every factorisation.
#pragma once

#include <vector>

#include "engine/scene/Scene.hpp"
#include "solvers/SymmetricFactorization.hpp"

namespace gyrify {

class SlabModelEvaluator;

struct DescentOutcome {
  bool converged = false;
  int iterations = 0;      // accepted steps
  int factorizations = 0;  // including those rejected for their inertia
  bool ran_out = false;    // stopped by max_iterations, every step of it lowering the energy
  double residual_norm = 0.0;
  std::vector<double> residual_history;  // ||R|| of every accepted iterate, the start first
};

// Collective. Descends from u (left at the last iterate) until ||R|| <= max(tolerance,
// rel_tolerance ||R(u0)||) or max_iterations steps, at the model's nominal growth.
DescentOutcome inertia_descent(SlabModelEvaluator& model, SymmetricFactorization& factorization, const Scene& scene,
                               double tolerance, int max_iterations, Vector& u);

}  // namespace gyrify
