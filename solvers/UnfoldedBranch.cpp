#include "solvers/UnfoldedBranch.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <memory>
#include <sstream>
#include <utility>

#include <Tpetra_Vector.hpp>

#include "engine/assembly/Assembler.hpp"
#include "engine/effects/SceneTerms.hpp"
#include "solvers/GrowthContinuation.hpp"
#include "solvers/SlabModelEvaluator.hpp"
#include "solvers/StepSolver.hpp"
#include "solvers/StiffnessEigenvalue.hpp"
#include "solvers/StopRequest.hpp"

namespace gyrify {

namespace {

// A growth to the digits a bracket of 1e-9 needs.
std::string growth(double theta) {
  std::ostringstream out;
  out << std::setprecision(10) << theta;
  return out.str();
}

// Whether K at (u, theta) has an eigenvalue of (K, M) below -StiffnessEigenvalue::zero_tolerance,
// each probe recorded in the estimate: from the inertia on the direct route, else (or if the
// factorisation fails) from the eigensolver, which is made only then.
class IndefinitenessProbe {
 public:
  IndefinitenessProbe(StepSolver& solver, const Scene& branch, BifurcationEstimate& est)
      : solver_(solver), branch_(branch), est_(est), zero_(StiffnessEigenvalue::zero_tolerance(branch)) {}

  bool operator()(const Vector& u, double theta) {
    stop_if_requested();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    solver_.model().set_growth(theta, 0);
    est_.thetas.push_back(theta);
    const long long count = solver_.direct() ? solver_.negative_eigenvalues(u, zero_) : -1;
    if (count >= 0) {
      ++est_.factorizations;
      est_.negative_counts.push_back(double(count));
      est_.eigenvalues.push_back(nan);
      return count > 0;
    }
    if (!eigen_) eigen_ = std::make_unique<StiffnessEigenvalue>(solver_.model(), branch_);
    est_.method = schema::bifurcation_method::eigensolver;
    const double l = eigen_->negative_eigenvalue(u);
    est_.eigen_iterations += eigen_->last_iterations();
    est_.negative_counts.push_back(nan);
    est_.eigenvalues.push_back(std::isfinite(l) ? l : nan);
    return l < 0.0;
  }

 private:
  StepSolver& solver_;
  const Scene& branch_;
  BifurcationEstimate& est_;
  const double zero_;
  std::unique_ptr<StiffnessEigenvalue> eigen_;
};

}  // namespace

BifurcationEstimate find_bifurcation(const DofMap& dofs, const Scene& scene, const BifurcationSearch& search) {
  Scene branch = scene;
  branch.effects.noise.enabled = false;
  branch.effects.contact.enabled = false;
  branch.solver.newton.pseudo_transient = false;
  Assembler assembler(dofs, branch, scene_terms(dofs, branch));
  StepSolver solver(assembler, branch);
  BifurcationEstimate est;
  est.theta = std::numeric_limits<double>::quiet_NaN();
  est.method = solver.direct() ? schema::bifurcation_method::inertia : schema::bifurcation_method::eigensolver;
  IndefinitenessProbe indefinite(solver, branch, est);

  // Moves u from its converged state at `from` to `to` along the branch (steps of growth.step).
  auto advance = [&](Vector& u, double from, double to) {
    GrowthSpec g = branch.growth;
    g.start = from;
    g.stop = to;
    GrowthContinuation continuation(solver, g);
    const ContinuationResult r = continuation.run(u, {}, {});
    if (schema::run_status(r.status) == schema::RunStatus::interrupted) throw StopRequested();
    return r.converged;
  };

  const double start = branch.growth.start;
  RCP<Vector> u = assembler.create_vector();
  if (!advance(*u, start, start)) {
    est.reason = at_theta("the unfolded branch did not converge", start);
    return est;
  }
  // Probe until K has a negative eigenvalue; (theta_lo, u_lo): the last state found (or taken)
  // positive definite.
  double theta_lo = start;
  Vector u_lo(*u, Teuchos::Copy);
  double theta_hi = search.first_probe > start ? search.first_probe : start + search.probe;
  for (;;) {
    theta_hi = std::min(theta_hi, search.theta_max);
    if (!advance(*u, theta_lo, theta_hi)) {
      est.reason = "the unfolded branch did not converge beyond theta = " + growth(theta_lo);
      return est;
    }
    const bool found = indefinite(*u, theta_hi);
    if (search.on_probe) search.on_probe(theta_lo, theta_hi);
    if (found) break;
    theta_lo = theta_hi;
    u_lo.update(1.0, *u, 0.0);
    if (theta_lo >= search.theta_max - 1e-12) {
      est.reason =
          "the tangent stiffness stays positive definite on the unfolded branch up to theta = " + growth(theta_lo);
      return est;
    }
    theta_hi = theta_lo + search.probe;
  }
  while (theta_hi - theta_lo > scene.observables.bifurcation_tolerance) {
    const double theta_m = 0.5 * (theta_lo + theta_hi);
    u->update(1.0, u_lo, 0.0);
    if (!advance(*u, theta_lo, theta_m)) {
      est.reason = at_theta("the unfolded branch did not converge", theta_m);
      return est;
    }
    const bool found = indefinite(*u, theta_m);
    if (search.on_probe) search.on_probe(found ? theta_lo : theta_m, theta_m);
    if (found) {
      theta_hi = theta_m;
    } else {
      theta_lo = theta_m;
      u_lo.update(1.0, *u, 0.0);
    }
  }
  est.theta = 0.5 * (theta_lo + theta_hi);
  est.reason = "the tangent stiffness of the unfolded branch turns indefinite between theta = " + growth(theta_lo) +
               " and " + growth(theta_hi);
  return est;
}

BifurcationEstimate estimate_bifurcation(const DofMap& dofs, const Scene& scene, double theta_c,
                                         std::function<void(double, double)> on_probe) {
  const GrowthSpec& growth = scene.growth;
  BifurcationSearch search;
  search.on_probe = std::move(on_probe);
  search.theta_max = std::isfinite(theta_c) ? std::min(growth.stop, theta_c + kBranchBeyondOnset) : growth.stop;
  if (std::isfinite(theta_c))
    search.first_probe = growth.start + search.probe * std::floor((theta_c - 0.1 - growth.start) / search.probe);
  try {
    return find_bifurcation(dofs, scene, search);
  } catch (const StopRequested&) {
    throw;  // not a failure of the search: the run ends interrupted
  } catch (const std::exception& e) {
    BifurcationEstimate failed;
    failed.theta = std::nan("");
    failed.reason = std::string("the search failed: ") + e.what();
    failed.method = schema::bifurcation_method::failed;
    return failed;
  }
}

}  // namespace gyrify
