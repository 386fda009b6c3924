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

namespace {

// The steps in which confirmed() crosses a narrowed bracket: on T0 = 0.35, A = 0.1 T0, three cells
// across, the knee is 2e-4 of growth wide and the bracket the bisection reached 3.9e-4.
constexpr int kConfirmationSteps = 16;

// The unfolded branch of a scene (no perturbation, no contact, line-search Newton only) and the
// bracket of its loss of positive definiteness: (theta_lo, u_lo) the last state found (or taken)
// positive definite, (theta_hi, u_hi) the first found indefinite, probe `hi_probe` of the estimate.
class BranchSearch {
 public:
  BranchSearch(const DofMap& dofs, const Scene& scene, BifurcationEstimate& est)
      : branch_(unfolded(scene)),
        assembler_(dofs, branch_, scene_terms(dofs, branch_)),
        solver_(assembler_, branch_),
        est_(est),
        indefinite_(solver_, branch_, est),
        u_(assembler_.create_vector()),
        u_lo_(*u_, Teuchos::Copy),
        u_hi_(*u_, Teuchos::Copy) {
    est_.method = solver_.direct() ? schema::bifurcation_method::inertia : schema::bifurcation_method::eigensolver;
  }

  // Probes every search.probe from search.first_probe until K has a negative eigenvalue; false
  // (the reason set) if the branch is lost or stays positive definite up to search.theta_max.
  bool bracket(const BifurcationSearch& search);
  // The same from the bracket's lower end on, the first probe at theta_lo + search.probe (after a
  // bracket that was not confirmed).
  bool bracket_beyond(const BifurcationSearch& search) { return probe_from(search, theta_lo_ + search.probe); }
  // Whether the bracket's upper end lies on the branch followed. A trial across a wide interval
  // (a probe, an early bisection) can converge to an equilibrium of another branch, a saddle whose
  // negative eigenvalue is not small; so the narrowed bracket is crossed once more from u_lo, in
  // kConfirmationSteps equal steps (one step can jump the steep knee of an imperfect pitchfork,
  // where the fold grows a thousandfold within 2e-4 of growth, onto the saddle beside it): K
  // indefinite there (that state replaces u_hi), or the advance fails (the branch ends inside the
  // bracket), confirms it; K positive definite means the upper end was on another branch, and
  // theta_hi becomes the lower end of a search beyond (false).
  bool confirmed();
  // Halves the bracket down to `width`, each trial solved again from u_lo; stops where the
  // branch is lost (the bracket reached stands, lost_ says where).
  void bisect(const BifurcationSearch& search, double width);
  void finish(const DofMap& dofs) {
    est_.theta = 0.5 * (theta_lo_ + theta_hi_);
    est_.low = theta_lo_;
    est_.high = theta_hi_;
    est_.reason = (ended_ ? "the unfolded branch ends at a limit point (K singular) between theta = "
                          : "the tangent stiffness of the unfolded branch turns indefinite between theta = ") +
                  growth(theta_lo_) + " and " + growth(theta_hi_) + lost_ + detours_;
    if (ended_)
      est_.reason += "; no critical mode: no state beyond the limit point";
    else
      add_critical_mode(dofs, solver_, branch_, u_hi_, theta_hi_, hi_probe_, est_);
  }

 private:
  static Scene unfolded(Scene branch) {
    branch.effects.noise.enabled = false;
    branch.effects.contact.enabled = false;
    branch.solver.newton.descent = false;
    return branch;
  }
  // Moves u from its converged state at `from` to `to` along the branch: in the scene's steps,
  // coarse ones where growth.max_step allows (solvers/GrowthContinuation.hpp), or in fixed steps of
  // `step` if given.
  bool advance(double from, double to, double step = 0.0) {
    GrowthSpec g = branch_.growth;
    g.start = from;
    g.stop = to;
    if (step > 0.0) {
      g.step = step;
      g.min_step = std::min(g.min_step, step / 16.0);
      g.max_step = 0.0;
    }
    GrowthContinuation continuation(solver_, g);
    const ContinuationResult r = continuation.run(*u_, {}, {});
    if (schema::run_status(r.status) == schema::RunStatus::interrupted) throw StopRequested();
    reached_ = r.last_theta;
    failed_at_ = r.last_theta + 2.0 * r.next_increment;  // the last trial (its increment was halved once more)
    return r.converged;
  }
  bool probe_from(const BifurcationSearch& search, double first);
  // The last advance from theta_lo_ failed past where it reached (theta_lo_ < reached_): that state
  // is the bracket's new lower end if K is positive definite there, and the growth it failed at the
  // upper end (the loss of stability is then the branch's limit point, K singular, between them);
  // if K is indefinite there, it is the bracket's upper end. False if the advance reached nothing.
  bool ended_where_advance_failed();

  Scene branch_;
  Assembler assembler_;
  StepSolver solver_;
  BifurcationEstimate& est_;
  IndefinitenessProbe indefinite_;
  RCP<Vector> u_;
  Vector u_lo_, u_hi_;
  double theta_lo_ = 0.0, theta_hi_ = 0.0;
  std::size_t hi_probe_ = 0;
  std::string lost_;                        // where the bisection lost the branch ("" if it did not)
  std::string detours_;                     // the upper ends found on other branches (confirmed)
  double reached_ = 0.0, failed_at_ = 0.0;  // the last advance: its last converged growth, the growth it failed at
  bool ended_ = false;                      // the branch ends inside the bracket (ended_where_advance_failed)
};

bool BranchSearch::ended_where_advance_failed() {
  if (!(reached_ > theta_lo_)) return false;
  if (indefinite_(*u_, reached_)) {  // the branch turned indefinite before it was lost: an ordinary bracket
    theta_hi_ = reached_;
    u_hi_.update(1.0, *u_, 0.0);
    hi_probe_ = est_.thetas.size() - 1;
    return true;
  }
  theta_lo_ = reached_;
  u_lo_.update(1.0, *u_, 0.0);
  theta_hi_ = std::min(theta_hi_, failed_at_);
  ended_ = true;  // no indefinite state below theta_hi_ is known: no critical mode
  return true;
}

bool BranchSearch::bracket(const BifurcationSearch& search) {
  const double start = branch_.growth.start;
  if (!advance(start, start)) {
    est_.reason = at_theta("the unfolded branch did not converge", start);
    return false;
  }
  theta_lo_ = start;
  u_lo_.update(1.0, *u_, 0.0);
  return probe_from(search, search.first_probe > start ? search.first_probe : start + search.probe);
}

bool BranchSearch::probe_from(const BifurcationSearch& search, double first) {
  theta_hi_ = first;
  for (;;) {
    theta_hi_ = std::min(theta_hi_, search.theta_max);
    if (!advance(theta_lo_, theta_hi_)) {
      if (ended_where_advance_failed()) return true;
      est_.reason = "the unfolded branch did not converge beyond theta = " + growth(theta_lo_);
      return false;
    }
    const bool found = indefinite_(*u_, theta_hi_);
    if (search.on_probe) search.on_probe(theta_lo_, theta_hi_);
    if (found) {
      u_hi_.update(1.0, *u_, 0.0);
      hi_probe_ = est_.thetas.size() - 1;
      return true;
    }
    theta_lo_ = theta_hi_;
    u_lo_.update(1.0, *u_, 0.0);
    if (theta_lo_ >= search.theta_max - 1e-12) {
      est_.reason =
          "the tangent stiffness stays positive definite on the unfolded branch up to theta = " + growth(theta_lo_) +
          detours_;
      return false;
    }
    theta_hi_ = theta_lo_ + search.probe;
  }
}

bool BranchSearch::confirmed() {
  if (ended_) return true;
  const double upper = theta_hi_;
  u_->update(1.0, u_lo_, 0.0);
  if (!advance(theta_lo_, upper, (upper - theta_lo_) / kConfirmationSteps)) {
    if (!ended_where_advance_failed()) ended_ = true;  // lost within the bracket: it ends there
    return true;
  }
  if (indefinite_(*u_, upper)) {
    u_hi_.update(1.0, *u_, 0.0);
    hi_probe_ = est_.thetas.size() - 1;
    return true;
  }
  detours_ += " (K indefinite at theta = " + growth(upper) +
              " only on another branch, reached by a wide trial; the branch followed is positive definite there)";
  theta_lo_ = upper;
  u_lo_.update(1.0, *u_, 0.0);
  lost_.clear();
  return false;
}

void BranchSearch::bisect(const BifurcationSearch& search, double width) {
  while (theta_hi_ - theta_lo_ > width) {
    const double theta_m = 0.5 * (theta_lo_ + theta_hi_);
    u_->update(1.0, u_lo_, 0.0);
    if (!advance(theta_lo_, theta_m)) {  // narrowed to where the branch ends, else the bracket reached stands
      if (ended_where_advance_failed()) continue;
      lost_ = " (bisection stopped: the unfolded branch did not converge at theta = " + growth(theta_m) + ")";
      return;
    }
    const bool found = indefinite_(*u_, theta_m);
    if (search.on_probe) search.on_probe(found ? theta_lo_ : theta_m, theta_m);
    if (found) {
      theta_hi_ = theta_m;
      u_hi_.update(1.0, *u_, 0.0);
      hi_probe_ = est_.thetas.size() - 1;
    } else {
      theta_lo_ = theta_m;
      u_lo_.update(1.0, *u_, 0.0);
    }
  }
}

}  // namespace

BifurcationEstimate find_bifurcation(const DofMap& dofs, const Scene& scene, const BifurcationSearch& search) {
  BifurcationEstimate est;
  est.theta = std::numeric_limits<double>::quiet_NaN();
  BranchSearch branch(dofs, scene, est);
  if (!branch.bracket(search)) return est;
  for (;;) {
    branch.bisect(search, scene.observables.bifurcation_tolerance);
    if (branch.confirmed()) break;
    if (!branch.bracket_beyond(search)) return est;
  }
  branch.finish(dofs);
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
