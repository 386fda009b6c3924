#include "solvers/StepSolver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <NOX.H>
#include <NOX_Thyra.H>
#include <NOX_SolverStats.hpp>
#include <NOX_Solver_PseudoTransient.hpp>
#include <Teuchos_oblackholestream.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_Vector.hpp>

#include "engine/scene/Scales.hpp"
#include "solvers/DirectLinearSolver.hpp"
#include "solvers/EnergyMerit.hpp"
#include "solvers/InertiaDescent.hpp"
#include "solvers/LinearSolverSetup.hpp"
#include "solvers/SlabModelEvaluator.hpp"
#include "solvers/StopRequest.hpp"

namespace gyrify {

using Teuchos::ParameterList;
using Teuchos::rcp;

namespace {

// Records ||F|| of every iterate (the initial one included) of a NOX solve; never decides.
class ResidualHistory : public NOX::StatusTest::Generic {
 public:
  explicit ResidualHistory(std::vector<double>& out) : out_(out) {}
  NOX::StatusTest::StatusType checkStatus(const NOX::Solver::Generic& problem, NOX::StatusTest::CheckType) override {
    out_.push_back(problem.getSolutionGroup().getNormF());
    return NOX::StatusTest::Unconverged;  // an OR combo then goes on to the real tests
  }
  NOX::StatusTest::StatusType getStatus() const override { return NOX::StatusTest::Unconverged; }
  std::ostream& print(std::ostream& stream, int) const override { return stream; }

 private:
  std::vector<double>& out_;
};

// Polls for a stop request at every iteration (throws StopRequested; solvers/StopRequest.hpp).
class StopPollTest : public NOX::StatusTest::Generic {
 public:
  NOX::StatusTest::StatusType checkStatus(const NOX::Solver::Generic&, NOX::StatusTest::CheckType) override {
    stop_if_requested();
    return NOX::StatusTest::Unconverged;
  }
  NOX::StatusTest::StatusType getStatus() const override { return NOX::StatusTest::Unconverged; }
  std::ostream& print(std::ostream& stream, int) const override { return stream; }
};

// Stops line-search Newton as soon as a tangent it factored has a negative eigenvalue (the
// inertia of the direct route): the iterate is then outside the basin of a stable state, and
// Newton on ||R|| heads for a saddle or stalls at a limit point; the energy descent takes over
// at once instead of after failed attempts and step cuts.
class IndefiniteTangent : public NOX::StatusTest::Generic {
 public:
  explicit IndefiniteTangent(const SymmetricFactorization& f) : f_(f), start_(f.stamp().serial) {}
  NOX::StatusTest::StatusType checkStatus(const NOX::Solver::Generic&, NOX::StatusTest::CheckType) override {
    const FactorizationStamp& last = f_.stamp();
    const bool indefinite = last.plain_tangent_since(start_) && last.negative_eigenvalues > 0;
    status_ = indefinite ? NOX::StatusTest::Failed : NOX::StatusTest::Unconverged;
    return status_;
  }
  NOX::StatusTest::StatusType getStatus() const override { return status_; }
  std::ostream& print(std::ostream& stream, int) const override { return stream; }

 private:
  const SymmetricFactorization& f_;
  std::uint64_t start_;
  NOX::StatusTest::StatusType status_ = NOX::StatusTest::Unconverged;
};

// The pseudo-transient descent in chunks: between two chunks the Jacobian's contact couplings
// are refreshed (a descent through a snap-through moves a closed sulcus's walls by centimetres,
// past the pairs the graph was built for, and a Jacobian that silently drops the new pairs'
// entries leaves Newton linear) and the pseudo-time step is re-chosen (docs/solver.md):
//  * a chunk that ran to its end continues at kBoost times the step it ended at. Switched
//    evolution relaxation grows delta only as fast as ||R|| falls, so along a soft mode (an
//    eigenvalue of K near zero, as near a limit point) the two hold each other back: ||R|| fell
//    by 1.3% per iteration at delta = 12 where delta ~ 1000 would have converged;
//  * a chunk whose energy line search failed (M/delta + K indefinite: the direction climbs)
//    continues from its last accepted iterate at delta / kBoost.
constexpr int kPseudoTransientChunk = 100;
constexpr double kBoost = 10.0;

// NOX's pseudo-transient solver, telling the pseudo-time step it ended at.
class PseudoTransientSolver : public NOX::Solver::PseudoTransient {
 public:
  using NOX::Solver::PseudoTransient::PseudoTransient;
  double pseudo_time_step() const { return delta; }
};

}  // namespace

struct StepSolver::Impl {
  const Scene& scene;
  RCP<SlabModelEvaluator> model;
  RCP<EnergyMerit> merit;
  RCP<const DirectSolveFactory> direct;  // null off the direct route
  double tolerance;

  Impl(Assembler& a, const Scene& s)
      : scene(s),
        model(rcp(new SlabModelEvaluator(a, make_linear_solver(s, a)))),
        merit(rcp(new EnergyMerit(*model))),
        direct(Teuchos::rcp_dynamic_cast<const DirectSolveFactory>(model->get_W_factory())),
        tolerance(Scales::of(s).force(s.solver.newton.abs_tolerance)) {}

  long long negative_eigenvalues(const Vector& u, double shift) const {
    if (direct.is_null()) return -1;
    const RCP<CrsMatrix> K = model->create_tangent();
    model->shifted_tangent(u, shift, 1.0, *K);
    SymmetricFactorization& f = direct->factorization();
    return f.factor(*K, shift) ? f.negative_eigenvalues() : -1;
  }

  // The inertia at the converged u: the last factorisation's when it was the plain tangent at
  // the last Newton iterate of this solve (within the step's tolerance of u, so the count is the
  // same unless an eigenvalue is within that distance of zero), otherwise a new one at u.
  long long converged_inertia(const Vector& u, std::uint64_t serial_at_start) const {
    if (direct.is_null()) return -1;
    const FactorizationStamp& last = direct->factorization().stamp();
    if (last.plain_tangent_since(serial_at_start)) return last.negative_eigenvalues;
    return negative_eigenvalues(u, 0.0);
  }

  std::uint64_t last_serial() const { return direct.is_null() ? 0 : direct->factorization().stamp().serial; }

  void common_parameters(ParameterList& p) const {
    auto& print = p.sublist("Printing");
    // Identical on every rank: NOX computes extra collective norms only when it prints, so a
    // rank-dependent verbosity deadlocks. GYRIFY_NOX_VERBOSE=1 prints every Newton
    // iteration and line search, for diagnosing a step that does not converge.
    const bool verbose = std::getenv("GYRIFY_NOX_VERBOSE") != nullptr;
    print.set("Output Information", verbose ? NOX::Utils::Error + NOX::Utils::Warning + NOX::Utils::OuterIteration +
                                                  NOX::Utils::InnerIteration
                                            : 0);  // failures are handled and recorded by the continuation
    // Some NOX solvers print failures unconditionally.
    if (!verbose) {
      const RCP<std::ostream> sink = Teuchos::rcp(new Teuchos::oblackholestream);
      print.set("Output Stream", sink);
      print.set("Error Stream", sink);
    }
    print.set("MyPID", model->assembler().dofs().comm()->getRank());
    print.set("Output Processor", 0);
    auto& dir = p.sublist("Direction");
    dir.set("Method", "Newton");
    auto& newton = dir.sublist("Newton");
    newton.set("Forcing Term Method", "Constant");
    newton.set("Rescue Bad Newton Solve", true);
    newton.sublist("Linear Solver").set("Tolerance", scene.solver.linear.tolerance);
  }

  void backtracking(ParameterList& p, LineSearch method) const {
    auto& ls = p.sublist("Line Search");
    if (method == LineSearch::full_step) {
      ls.set("Method", "Full Step");
      return;
    }
    const std::string nox_name = method == LineSearch::polynomial ? "Polynomial" : "Backtrack";
    ls.set("Method", nox_name);
    auto& bt = ls.sublist(nox_name);
    bt.set("Minimum Step", 1.0e-6);
    bt.set("Recovery Step", 0.0);  // a failed line search fails the step; the continuation cuts it
    bt.set("Max Iters", 40);
  }

  RCP<NOX::StatusTest::Generic> status_tests(const NOX::Abstract::Group& start, int max_iters,
                                             std::vector<double>& history,
                                             const RCP<IndefiniteTangent>& indefinite = Teuchos::null) const {
    auto converged = rcp(new NOX::StatusTest::Combo(NOX::StatusTest::Combo::OR));
    converged->addStatusTest(rcp(new NOX::StatusTest::NormF(tolerance, NOX::StatusTest::NormF::Unscaled)));
    converged->addStatusTest(
        rcp(new NOX::StatusTest::NormF(const_cast<NOX::Abstract::Group&>(start), scene.solver.newton.rel_tolerance,
                                       NOX::StatusTest::NormF::Unscaled)));
    auto all = rcp(new NOX::StatusTest::Combo(NOX::StatusTest::Combo::OR));
    all->addStatusTest(rcp(new ResidualHistory(history)));  // first: always evaluated
    all->addStatusTest(rcp(new StopPollTest));
    all->addStatusTest(rcp(new NOX::StatusTest::FiniteValue));
    all->addStatusTest(converged);
    all->addStatusTest(rcp(new NOX::StatusTest::MaxIters(max_iters)));
    if (!indefinite.is_null()) all->addStatusTest(indefinite);
    return all;
  }

  RCP<NOX::Thyra::Group> group(const Vector& u) const {
    auto x = Thyra::createVector(rcp(new Vector(u, Teuchos::Copy)), model->get_x_space());
    auto g = rcp(new NOX::Thyra::Group(NOX::Thyra::Vector(x), model));
    g->computeF();
    return g;
  }

  // Runs a NOX solver (the pseudo-transient one when `delta_end` is given: it receives the
  // pseudo-time step it ended at), copies its final iterate into u and adds its counts to `out`.
  bool run(const RCP<NOX::Thyra::Group>& g, const RCP<ParameterList>& params, int max_iters, Vector& u,
           StepOutcome& out, double* delta_end = nullptr,
           const RCP<IndefiniteTangent>& indefinite = Teuchos::null) const {
    out.residual_history.clear();  // of the last solve only
    const auto tests = status_tests(*g, max_iters, out.residual_history, indefinite);
    RCP<PseudoTransientSolver> ptc;
    RCP<NOX::Solver::Generic> solver;
    if (delta_end)
      solver = ptc = rcp(new PseudoTransientSolver(g, tests, params));
    else
      solver = NOX::Solver::buildSolver(g, tests, params);
    const NOX::StatusTest::StatusType status = solver->solve();
    const auto& final_group = solver->getSolutionGroup();
    const auto& x = dynamic_cast<const NOX::Thyra::Vector&>(final_group.getX());
    u.update(1.0, *SlabModelEvaluator::tpetra(x.getThyraVector()), 0.0);
    const auto stats = solver->getSolverStatistics();
    out.newton_iterations += solver->getNumIterations();
    out.linear_iterations += stats->linearSolve.allNonlinearSolves_NumLinearIterations;
    out.residual_norm = final_group.getNormF();
    if (delta_end) *delta_end = ptc->pseudo_time_step();
    return status == NOX::StatusTest::Converged;
  }

  // Line-search Newton. With `indefinite` (the direct route, a descent to fall back on): stops
  // as soon as a factored tangent is indefinite and says so there.
  bool newton(Vector& u, StepOutcome& out, bool* indefinite = nullptr) const {
    auto p = rcp(new ParameterList("NOX"));
    p->set("Nonlinear Solver", "Line Search Based");
    common_parameters(*p);
    backtracking(*p, scene.solver.newton.line_search);
    // On the graph of the contact pairs near each other at u; if it fails where the pairs have
    // changed since, once more on the graph of where it ended (the Jacobian it used lacked them).
    model->refresh_couplings(u);
    for (int attempt = 0;; ++attempt) {
      RCP<IndefiniteTangent> test;
      if (indefinite && !direct.is_null()) test = rcp(new IndefiniteTangent(direct->factorization()));
      if (run(group(u), p, scene.solver.newton.max_iterations, u, out, nullptr, test)) return true;
      if (!test.is_null() && test->getStatus() == NOX::StatusTest::Failed) {
        *indefinite = true;
        return false;
      }
      if (attempt == 1 || !std::isfinite(out.residual_norm) || !model->refresh_couplings(u)) return false;
    }
  }

  // Pseudo-transient continuation with the energy as merit function (see StepSolver.hpp).
  bool pseudo_transient_continuation(Vector& u, StepOutcome& out, int max_ptc) const {
    const double delta0 = Scales::of(scene).pseudo_time();  // shift M/delta ~ E_GM / T0^2
    auto p = rcp(new ParameterList("NOX"));
    p->set("Nonlinear Solver", "Pseudo-Transient");
    common_parameters(*p);
    backtracking(*p, LineSearch::backtrack);
    p->sublist("Solver Options").set<RCP<NOX::MeritFunction::Generic>>("User Defined Merit Function", merit);
    auto& ptc = p->sublist("Pseudo-Transient");
    const double delta_max = 1.0e6 * delta0, delta_min = 1.0e-3 * delta0;
    ptc.set("deltaMax", delta_max);
    ptc.set("deltaMin", delta_min);
    ptc.set("Use Transient Residual in Direction Computation", false);
    // The last chunk ends with Newton iterations (delta to infinity) as one PTC solve does.
    double delta = delta0;
    for (int done = 0;;) {
      const int chunk = std::min(kPseudoTransientChunk, max_ptc - done);
      const bool last = done + chunk >= max_ptc;
      ptc.set("deltaInit", delta);
      ptc.set("Maximum Number of Pseudo-Transient Iterations", chunk);
      const int before = out.newton_iterations;
      double delta_end = delta;
      const bool ok = run(group(u), p, chunk + (last ? scene.solver.newton.max_iterations : 0), u, out, &delta_end);
      const int used = out.newton_iterations - before;
      out.descent_iterations += used;
      done += std::max(used, 1);
      out.descent_ran_out = !ok && last && used >= chunk;
      if (ok || last || !std::isfinite(out.residual_norm)) return ok;
      if (used >= chunk) {
        delta = std::min(delta_max, kBoost * delta_end);
      } else {  // the line search failed at delta_end
        if (delta_end <= delta_min * (1.0 + 1e-12)) return false;
        delta = std::max(delta_min, delta_end / kBoost);
      }
      model->refresh_couplings(u);
    }
  }

  // The energy descent across a snap-through: the inertia-shifted Newton descent on the direct
  // route, the pseudo-transient continuation otherwise; on the graph of the contact pairs at u
  // (where it starts, not where a failed Newton ended).
  bool descent(Vector& u, StepOutcome& out, int budget_factor = 1) const {
    model->refresh_couplings(u);
    const int budget = budget_factor * scene.solver.newton.descent_max_iterations;
    if (direct.is_null()) return pseudo_transient_continuation(u, out, budget);
    const DescentOutcome d = inertia_descent(*model, direct->factorization(), scene, tolerance, budget, u);
    out.descent_ran_out = d.ran_out;
    out.newton_iterations += d.iterations;
    out.descent_iterations += d.iterations;
    out.residual_norm = d.residual_norm;
    out.residual_history = d.residual_history;
    return d.converged;
  }

  StepOutcome solve(Vector& u, bool allow_descent, int budget_factor) const {
    StepOutcome out;
    const RCP<Vector> start = rcp(new Vector(u, Teuchos::Copy));
    const bool may_descend = scene.solver.newton.descent;
    bool indefinite = false;
    out.converged = newton(u, out, may_descend ? &indefinite : nullptr);
    if (out.converged || !may_descend || !(allow_descent || indefinite)) return out;
    out.last_stage = SolveStage::descent;
    u.update(1.0, *start, 0.0);
    // Descend in energy; whatever its own status, finish with Newton from where it ended.
    if (descent(u, out, budget_factor)) {
      out.converged = true;
      out.converged_by_descent = true;
      return out;
    }
    if (!std::isfinite(out.residual_norm)) u.update(1.0, *start, 0.0);
    out.converged = newton(u, out);
    return out;
  }

  StepOutcome solve_by_newton(Vector& u) const {
    StepOutcome out;
    bool indefinite = false;
    out.converged = newton(u, out, &indefinite);
    return out;
  }

  StepOutcome descend(Vector& u) const {
    StepOutcome out;
    out.last_stage = SolveStage::descent;
    if (descent(u, out)) {
      out.converged = out.converged_by_descent = true;
      return out;
    }
    out.converged = newton(u, out);
    return out;
  }
};

StepSolver::StepSolver(Assembler& assembler, const Scene& scene) : impl_(std::make_unique<Impl>(assembler, scene)) {}

StepSolver::~StepSolver() = default;

double StepSolver::tolerance() const { return impl_->tolerance; }

StepOutcome StepSolver::solve(Vector& u, bool allow_descent, int descent_budget_factor) {
  const std::uint64_t before = impl_->last_serial();
  StepOutcome out = impl_->solve(u, allow_descent, descent_budget_factor);
  if (out.converged) out.negative_eigenvalues = impl_->converged_inertia(u, before);
  return out;
}

StepOutcome StepSolver::solve_by_newton(Vector& u) {
  const std::uint64_t before = impl_->last_serial();
  StepOutcome out = impl_->solve_by_newton(u);
  if (out.converged) out.negative_eigenvalues = impl_->converged_inertia(u, before);
  return out;
}

StepOutcome StepSolver::descend(Vector& u) {
  const std::uint64_t before = impl_->last_serial();
  StepOutcome out = impl_->descend(u);
  if (out.converged) out.negative_eigenvalues = impl_->converged_inertia(u, before);
  return out;
}

long long StepSolver::negative_eigenvalues(const Vector& u, double shift) {
  return impl_->negative_eigenvalues(u, shift);
}

bool StepSolver::direct() const { return !impl_->direct.is_null(); }

SymmetricFactorization* StepSolver::factorization() const {
  return impl_->direct.is_null() ? nullptr : &impl_->direct->factorization();
}

SlabModelEvaluator& StepSolver::model() { return *impl_->model; }

}  // namespace gyrify
