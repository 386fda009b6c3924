#include "solvers/InertiaDescent.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Vector.hpp>

#include "engine/scene/Scales.hpp"
#include "solvers/SlabModelEvaluator.hpp"
#include "solvers/StopRequest.hpp"

namespace gyrify {

namespace {

constexpr double kShiftFactor = 8.0;         // mu up after an indefinite factorisation, down after a full step
constexpr double kArmijo = 1e-4;             // sufficient decrease of W
constexpr int kMaxHalvings = 30;             // line-search steps 1, 1/2, ... 2^-29
constexpr double kEnergyResolution = 1e-12;  // |dW| / |W| below which W cannot tell two iterates apart

double residual_norm(const SlabModelEvaluator& m, const Vector& u, Vector& r) {
  return m.residual(u, r) ? r.norm2() : std::numeric_limits<double>::infinity();
}

// Factors K(u) + mu M with the smallest mu of `from`, then `first` * 8^k (k = 0, 1, ...) that
// leaves no negative pivot; false if the factorisation fails or mu runs past mu_max.
bool positive_definite_shift(const SlabModelEvaluator& model, SymmetricFactorization& f, const Vector& u, CrsMatrix& K,
                             double from, double first, double mu_max, double& mu, int& factorizations) {
  for (mu = from;;) {
    model.shifted_tangent(u, mu, 1.0, K);
    ++factorizations;
    if (!f.factor(K, mu)) return false;
    if (f.negative_eigenvalues() == 0) return true;
    mu = mu < first ? first : kShiftFactor * mu;
    if (mu > mu_max) return false;
  }
}

// Backtracks along du from u (slope = R . du < 0) until W decreases enough (Armijo) or, where W
// no longer resolves the step, ||R|| decreases; moves u there and updates `energy`. Returns the
// number of halvings taken, -1 if none was accepted (u unchanged).
int energy_line_search(const SlabModelEvaluator& m, Vector& u, const Vector& du, double slope, double norm,
                       double& energy, Vector& trial, Vector& r_trial) {
  double alpha = 1.0;
  for (int k = 0; k < kMaxHalvings; ++k, alpha *= 0.5) {
    trial.update(1.0, u, alpha, du, 0.0);
    const double e = m.energy(trial);
    if (!std::isfinite(e)) continue;
    const bool decrease = e <= energy + kArmijo * alpha * slope;
    const bool unresolved = std::abs(e - energy) <= kEnergyResolution * std::max(1.0, std::abs(energy));
    if (decrease || (unresolved && residual_norm(m, trial, r_trial) < norm)) {
      u.update(1.0, trial, 0.0);
      energy = e;
      return k;
    }
  }
  return -1;
}

}  // namespace

DescentOutcome inertia_descent(SlabModelEvaluator& model, SymmetricFactorization& factorization, const Scene& scene,
                               double tolerance, int max_iterations, Vector& u) {
  const double mu_min = Scales::of(scene).stiffness(1e-4);
  DescentOutcome out;
  RCP<Vector> r = model.create_vector(), du = model.create_vector(), trial = model.create_vector();
  RCP<Vector> r_trial = model.create_vector();
  double norm = residual_norm(model, u, *r);
  // A state whose residual is not finite (an inverted cell) is never converged, also not relatively.
  const double target = std::max(tolerance, std::isfinite(norm) ? scene.solver.newton.rel_tolerance * norm : 0.0);
  double energy = model.energy(u);
  // Each iteration tries the plain tangent first (mu = 0: Newton's step wherever K is positive
  // definite), then shifts from where the last shifted iteration left off: an eighth of its
  // shift after a full step, the same after a shortened one. After a failed line search the
  // same iterate is tried with 8 times the shift.
  const double mu_max = 1e12 * mu_min;
  double mu = 0.0, from = 0.0, first = mu_min;
  out.residual_history.push_back(norm);
  for (; out.iterations < max_iterations && std::isfinite(norm);) {
    stop_if_requested();
    if (norm <= target) break;
    if (model.refresh_couplings(u)) norm = residual_norm(model, u, *r);
    RCP<CrsMatrix> K = model.create_tangent();
    if (!positive_definite_shift(model, factorization, u, *K, from, first, mu_max, mu, out.factorizations)) break;
    factorization.solve(*r, *du);
    du->scale(-1.0);
    const double slope = r->dot(*du);  // < 0: K + mu M is positive definite
    const int halvings = energy_line_search(model, u, *du, slope, norm, energy, *trial, *r_trial);
    if (halvings < 0) {
      from = first = std::max(mu_min, kShiftFactor * mu);
      if (from > mu_max) break;
      continue;  // the same iterate, a larger shift (counted in factorizations, not iterations)
    }
    if (mu > 0.0) first = std::max(mu_min, halvings == 0 ? mu / kShiftFactor : mu);
    from = 0.0;
    ++out.iterations;
    norm = residual_norm(model, u, *r);
    if (std::getenv("GYRIFY_DESCENT_VERBOSE") && model.assembler().dofs().comm()->getRank() == 0)
      std::fprintf(stderr, "descent %d: mu %.3g halvings %d |R| %.3e W %.10g\n", out.iterations, mu, halvings, norm,
                   energy);
    out.residual_history.push_back(norm);
  }
  out.residual_norm = norm;
  out.converged = std::isfinite(norm) && norm <= target;
  out.ran_out = !out.converged && out.iterations >= max_iterations;
  return out;
}

}  // namespace gyrify
