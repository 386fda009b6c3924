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

#include "solvers/EnergyMerit.hpp"
#include "solvers/LinearSolverSetup.hpp"
#include "solvers/SlabModelEvaluator.hpp"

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
  Assembler& assembler;
  const Scene& scene;
  RCP<SlabModelEvaluator> model;
  RCP<EnergyMerit> merit;
  double tolerance;

  Impl(Assembler& a, const Scene& s)
      : assembler(a),
        scene(s),
        model(rcp(new SlabModelEvaluator(a, make_linear_solver(s, a)))),
        merit(rcp(new EnergyMerit(a))),
        tolerance(s.solver.newton.abs_tolerance * s.materials.gray.E * s.geometry.thickness.base) {}

  void common_parameters(ParameterList& p) const {
    auto& print = p.sublist("Printing");
    // Identical on every rank (STACK.md pitfall 2). GYRIFY_NOX_VERBOSE=1 prints every Newton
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
    print.set("MyPID", assembler.dofs().comm()->getRank());
    print.set("Output Processor", 0);
    auto& dir = p.sublist("Direction");
    dir.set("Method", "Newton");
    auto& newton = dir.sublist("Newton");
    newton.set("Forcing Term Method", "Constant");
    newton.set("Rescue Bad Newton Solve", true);
    newton.sublist("Linear Solver").set("Tolerance", scene.solver.linear.tolerance);
  }

  void backtracking(ParameterList& p, const std::string& method) const {
    auto& ls = p.sublist("Line Search");
    if (method == "full_step") {
      ls.set("Method", "Full Step");
      return;
    }
    const std::string nox_name = method == "polynomial" ? "Polynomial" : "Backtrack";
    ls.set("Method", nox_name);
    auto& bt = ls.sublist(nox_name);
    bt.set("Minimum Step", 1.0e-6);
    bt.set("Recovery Step", 0.0);  // a failed line search fails the step; the continuation cuts it
    bt.set("Max Iters", 40);
  }

  RCP<NOX::StatusTest::Generic> status_tests(const NOX::Abstract::Group& start, int max_iters,
                                             std::vector<double>& history) const {
    auto converged = rcp(new NOX::StatusTest::Combo(NOX::StatusTest::Combo::OR));
    converged->addStatusTest(rcp(new NOX::StatusTest::NormF(tolerance, NOX::StatusTest::NormF::Unscaled)));
    converged->addStatusTest(
        rcp(new NOX::StatusTest::NormF(const_cast<NOX::Abstract::Group&>(start), scene.solver.newton.rel_tolerance,
                                       NOX::StatusTest::NormF::Unscaled)));
    auto all = rcp(new NOX::StatusTest::Combo(NOX::StatusTest::Combo::OR));
    all->addStatusTest(rcp(new ResidualHistory(history)));  // first: always evaluated
    all->addStatusTest(rcp(new NOX::StatusTest::FiniteValue));
    all->addStatusTest(converged);
    all->addStatusTest(rcp(new NOX::StatusTest::MaxIters(max_iters)));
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
           StepOutcome& out, double* delta_end = nullptr) const {
    out.residual_history.clear();  // of the last solve only
    const auto tests = status_tests(*g, max_iters, out.residual_history);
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

  bool newton(Vector& u, StepOutcome& out) const {
    auto p = rcp(new ParameterList("NOX"));
    p->set("Nonlinear Solver", "Line Search Based");
    common_parameters(*p);
    backtracking(*p, scene.solver.newton.line_search);
    // If it fails where the contact pairs have changed since the graph was built, once more on
    // the graph of where it ended (the Jacobian it used lacked the new pairs).
    for (int attempt = 0;; ++attempt) {
      if (run(group(u), p, scene.solver.newton.max_iterations, u, out)) return true;
      if (attempt == 1 || !std::isfinite(out.residual_norm) || !assembler.update_couplings(u)) return false;
    }
  }

  // Pseudo-transient continuation with the energy as merit function (see StepSolver.hpp).
  bool pseudo_transient(Vector& u, StepOutcome& out) const {
    const int max_ptc = scene.solver.newton.pseudo_transient_max_iterations;
    const double T0 = scene.geometry.thickness.base;
    const double delta0 = T0 * T0 / scene.materials.gray.E;  // shift M/delta ~ E_GM / T0^2
    auto p = rcp(new ParameterList("NOX"));
    p->set("Nonlinear Solver", "Pseudo-Transient");
    common_parameters(*p);
    backtracking(*p, "backtrack");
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
      out.pseudo_transient_iterations += used;
      done += std::max(used, 1);
      if (ok || last || !std::isfinite(out.residual_norm)) return ok;
      if (used >= chunk) {
        delta = std::min(delta_max, kBoost * delta_end);
      } else {  // the line search failed at delta_end
        if (delta_end <= delta_min * (1.0 + 1e-12)) return false;
        delta = std::max(delta_min, delta_end / kBoost);
      }
      assembler.update_couplings(u);
    }
  }
};

StepSolver::StepSolver(Assembler& assembler, const Scene& scene) : impl_(std::make_unique<Impl>(assembler, scene)) {}

StepSolver::~StepSolver() = default;

double StepSolver::tolerance() const { return impl_->tolerance; }

StepOutcome StepSolver::solve(Vector& u, bool allow_pseudo_transient) {
  StepOutcome out;
  impl_->assembler.update_couplings(u);
  const RCP<Vector> start = rcp(new Vector(u, Teuchos::Copy));
  out.converged = impl_->newton(u, out);
  if (out.converged || !allow_pseudo_transient || !impl_->scene.solver.newton.pseudo_transient) return out;
  out.method = "pseudo-transient";
  u.update(1.0, *start, 0.0);
  // Descend in energy; whatever its own status, finish with Newton from where it ended.
  if (impl_->pseudo_transient(u, out)) {
    out.converged = true;
    out.converged_by_pseudo_transient = true;
    return out;
  }
  if (!std::isfinite(out.residual_norm)) u.update(1.0, *start, 0.0);
  impl_->assembler.update_couplings(u);
  out.converged = impl_->newton(u, out);
  return out;
}

StepOutcome StepSolver::descend(Vector& u) {
  StepOutcome out;
  out.method = "pseudo-transient";
  impl_->assembler.update_couplings(u);
  if (impl_->pseudo_transient(u, out)) {
    out.converged = out.converged_by_pseudo_transient = true;
    return out;
  }
  impl_->assembler.update_couplings(u);
  out.converged = impl_->newton(u, out);
  return out;
}

}  // namespace gyrify
