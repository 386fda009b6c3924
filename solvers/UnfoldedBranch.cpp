#include "solvers/UnfoldedBranch.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <Tpetra_Vector.hpp>

#include <Teuchos_CommHelpers.hpp>

#include "engine/assembly/Assembler.hpp"
#include "engine/dofs/RootGather.hpp"
#include "engine/effects/SceneTerms.hpp"
#include "engine/observables/ModeShape.hpp"
#include "solvers/CriticalMode.hpp"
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

// The critical mode at (u_hi, theta_hi), the first state found indefinite (probe
// `probe` of the estimate), into est: its eigenvalue (also the probe's negative_eigenvalue where
// the inertia left it NaN), the normalised field on rank 0 and its wavelength. A mode that cannot
// be computed leaves them NaN and says why in the reason; theta_bifurcation stands.
void add_critical_mode(const DofMap& dofs, StepSolver& solver, const Scene& branch, const Vector& u_hi, double theta_hi,
                       std::size_t probe, BifurcationEstimate& est) {
  try {
    solver.model().set_growth(theta_hi, 0);
    const CriticalEigenpair pair = critical_mode(solver, branch, u_hi);
    std::vector<double> mode = RootGather(dofs).displacement(*pair.mode);  // collective
    double wavelength = 0.0;
    int shaped = 1;  // rank 0 shapes the mode; a failure there must end the others' try too
    std::string why;
    if (dofs.comm()->getRank() == 0) {
      try {
        normalise_mode(dofs.mesh(), mode);
        wavelength = mode_wavelength(dofs.mesh(), mode).wavelength;
      } catch (const std::exception& e) {
        shaped = 0;
        why = e.what();
      }
    }
    Teuchos::broadcast(*dofs.comm(), 0, Teuchos::outArg(shaped));
    if (!shaped) throw std::runtime_error(why);
    Teuchos::broadcast(*dofs.comm(), 0, Teuchos::outArg(wavelength));
    est.mode_eigenvalue = pair.eigenvalue;
    est.mode_residual = pair.residual;
    est.mode_theta = theta_hi;
    est.wavelength = wavelength;
    est.mode = std::move(mode);
    if (std::isnan(est.eigenvalues.at(probe))) est.eigenvalues[probe] = pair.eigenvalue;
  } catch (const StopRequested&) {
    throw;
  } catch (const std::exception& e) {
    est.reason += std::string("; no critical mode: ") + e.what();
  }
}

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
  Vector u_lo(*u, Teuchos::Copy), u_hi(*u, Teuchos::Copy);
  double theta_hi = search.first_probe > start ? search.first_probe : start + search.probe;
  for (;;) {
    theta_hi = std::min(theta_hi, search.theta_max);
    if (!advance(*u, theta_lo, theta_hi)) {
      est.reason = "the unfolded branch did not converge beyond theta = " + growth(theta_lo);
      return est;
    }
    const bool found = indefinite(*u, theta_hi);
    if (search.on_probe) search.on_probe(theta_lo, theta_hi);
    if (found) {
      u_hi.update(1.0, *u, 0.0);
      break;
    }
    theta_lo = theta_hi;
    u_lo.update(1.0, *u, 0.0);
    if (theta_lo >= search.theta_max - 1e-12) {
      est.reason =
          "the tangent stiffness stays positive definite on the unfolded branch up to theta = " + growth(theta_lo);
      return est;
    }
    theta_hi = theta_lo + search.probe;
  }
  std::size_t hi_probe = est.thetas.size() - 1;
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
      u_hi.update(1.0, *u, 0.0);
      hi_probe = est.thetas.size() - 1;
    } else {
      theta_lo = theta_m;
      u_lo.update(1.0, *u, 0.0);
    }
  }
  est.theta = 0.5 * (theta_lo + theta_hi);
  est.reason = "the tangent stiffness of the unfolded branch turns indefinite between theta = " + growth(theta_lo) +
               " and " + growth(theta_hi);
  add_critical_mode(dofs, solver, branch, u_hi, theta_hi, hi_probe, est);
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
