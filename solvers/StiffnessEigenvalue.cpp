#include "solvers/StiffnessEigenvalue.hpp"

#include <cmath>
#include <limits>

#include <AnasaziBasicEigenproblem.hpp>
#include <AnasaziBlockKrylovSchurSolMgr.hpp>
#include <AnasaziThyraAdapter.hpp>
#include <Thyra_DefaultDiagonalLinearOp.hpp>
#include <Thyra_DefaultInverseLinearOp.hpp>
#include <Thyra_DefaultMultipliedLinearOp.hpp>
#include <Thyra_LinearOpWithSolveFactoryHelpers.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_MultiVector.hpp>
#include <Tpetra_Vector.hpp>

#include "engine/assembly/CounterRandom.hpp"
#include "engine/scene/Scales.hpp"
#include "solvers/LinearSolverSetup.hpp"
#include "solvers/SlabModelEvaluator.hpp"
#include "solvers/StopRequest.hpp"

namespace gyrify {

using Node = Tpetra::Map<>::node_type;
using MV = Thyra::MultiVectorBase<double>;
using OP = Thyra::LinearOpBase<double>;

// The search for a negative eigenvalue: a basis of 20 vectors restarted twice (60 inner solves
// at most; without a negative eigenvalue the search ends there: K is positive semi-definite).
// A negative eigenvalue of T is exterior, but in a deep box the white matter's shear modes make
// the positive end of T's spectrum large (1 / lambda = 685 for the 25 cm box) and the negative
// one relatively close to the accumulation at 0+: with 15 vectors restarted once the search
// missed negative eigenvalues of -0.04 there and reported theta_bifurcation 0.05 too late.
constexpr int kSearchBlocks = 20;
constexpr int kSearchRestarts = 2;

// T = M^1/2 K(u)^-1 M^1/2 and a copy of the start vector.
struct ShiftInvert {
  RCP<const OP> op;
  RCP<MV> start;
};

struct StiffnessEigenvalue::Impl {
  const SlabModelEvaluator& model;
  RCP<Thyra::LinearOpWithSolveFactoryBase<double>> factory;
  RCP<const Thyra::VectorSpaceBase<double>> space;
  RCP<const OP> sqrt_mass;
  RCP<Vector> inv_sqrt_mass;
  RCP<MultiVector> start;
  int iterations = 0;
  double zero_tolerance = 0.0;

  Impl(const SlabModelEvaluator& evaluator, const Scene& scene)
      : model(evaluator), zero_tolerance(StiffnessEigenvalue::zero_tolerance(scene)) {
    Scene inner = scene;  // the inner solves must be accurate: the eigenvalue is only as good
    inner.solver.linear.method = LinearMethod::gmres;
    inner.solver.linear.tolerance = 1e-7;
    inner.solver.linear.max_iterations = std::max(inner.solver.linear.max_iterations, 1000);
    const Assembler& a = evaluator.assembler();
    factory = make_linear_solver(inner, a);
    space = Thyra::createVectorSpace<double, LO, GO, Node>(a.dofs().owned_map());
    RCP<Vector> m = a.lumped_area();
    {
      auto d = m->getDataNonConst(0);
      for (auto& x : d) x = std::sqrt(x);
    }
    sqrt_mass = Thyra::diagonal<double>(Thyra::createVector(m, space));
    inv_sqrt_mass = Teuchos::rcp(new Vector(*m, Teuchos::Copy));
    inv_sqrt_mass->reciprocal(*m);
    start = Teuchos::rcp(new MultiVector(a.dofs().owned_map(), 1));
    StiffnessEigenvalue::start_field(*start);
  }

  ShiftInvert shift_invert(const Vector& u) {
    iterations = 0;
    const RCP<CrsMatrix> K = model.create_tangent();
    model.tangent(u, *K);
    const RCP<const OP> K_op =
        Thyra::createConstLinearOp<double, LO, GO, Node>(Teuchos::rcp_implicit_cast<const Tpetra::Operator<>>(K));
    const RCP<const Thyra::LinearOpWithSolveBase<double>> lows = Thyra::linearOpWithSolve<double>(*factory, K_op);
    const RCP<const OP> K_inv = Thyra::inverse<double>(lows, Teuchos::null, Thyra::IGNORE_SOLVE_FAILURE);
    const RCP<MultiVector> x0 = Teuchos::rcp(new MultiVector(*start, Teuchos::Copy));
    return {Thyra::multiply<double>(sqrt_mass, K_inv, sqrt_mass),
            Thyra::createMultiVector<double, LO, GO, Node>(x0, space)};
  }
};

StiffnessEigenvalue::StiffnessEigenvalue(const SlabModelEvaluator& model, const Scene& scene)
    : impl_(std::make_unique<Impl>(model, scene)) {}

StiffnessEigenvalue::~StiffnessEigenvalue() = default;

int StiffnessEigenvalue::last_iterations() const { return impl_->iterations; }

double StiffnessEigenvalue::zero_tolerance() const { return impl_->zero_tolerance; }

double StiffnessEigenvalue::zero_tolerance(const Scene& scene) { return Scales::of(scene).stiffness(1e-6); }

void StiffnessEigenvalue::start_field(MultiVector& start) {
  auto s = start.getDataNonConst(0);
  const auto map = start.getMap();
  for (LO i = 0; i < LO(s.size()); ++i)
    s[i] = counter_uniform(0x5eed, std::uint64_t(map->getGlobalElement(i)), 0) - 0.5;
}

namespace {

// Polls for a stop request at every Krylov-Schur iteration (throws StopRequested); never
// decides otherwise (Anasazi's debug test: its Failed means "go on").
class StopPollTest : public Anasazi::StatusTest<double, MV, OP> {
 public:
  Anasazi::TestStatus checkStatus(Anasazi::Eigensolver<double, MV, OP>*) override {
    stop_if_requested();
    return Anasazi::Failed;
  }
  Anasazi::TestStatus getStatus() const override { return Anasazi::Failed; }
  std::vector<int> whichVecs() const override { return {}; }
  int howMany() const override { return 0; }
  void reset() override {}
  void clearStatus() override {}
  std::ostream& print(std::ostream& os, int) const override { return os; }
};

// The extreme eigenvalue `which` ("SR" or "LR") of the symmetric operator `op`; NaN if not
// converged. Adds the Krylov-Schur iterations to `iterations`; its eigenvector in `vector`
// when asked.
double extreme_eigenvalue(const RCP<const OP>& op, const RCP<MV>& x0, const char* which, int blocks, int max_restarts,
                          int& iterations, RCP<MV>* vector = nullptr) {
  auto problem = Teuchos::rcp(new Anasazi::BasicEigenproblem<double, MV, OP>(op, x0));
  problem->setHermitian(true);
  problem->setNEV(1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!problem->setProblem()) return nan;
  Teuchos::ParameterList pl;
  pl.set("Which", which);
  pl.set("Block Size", 1);
  pl.set("Num Blocks", blocks);
  pl.set("Maximum Restarts", max_restarts);
  pl.set("Convergence Tolerance", 1e-5);
  pl.set("Verbosity", int(Anasazi::Errors));
  Anasazi::BlockKrylovSchurSolMgr<double, MV, OP> solver(problem, pl);
  solver.setDebugStatusTest(Teuchos::rcp(new StopPollTest));
  const Anasazi::ReturnType ret = solver.solve();
  iterations += solver.getNumIters();
  const auto& sol = problem->getSolution();
  if (ret != Anasazi::Converged || sol.numVecs < 1) return nan;
  if (vector) *vector = sol.Evecs;
  return sol.Evals[0].realpart;
}

}  // namespace

double StiffnessEigenvalue::negative_eigenvalue(const Vector& u) { return negative(u, nullptr); }

double StiffnessEigenvalue::negative_mode(const Vector& u, Vector& mode) { return negative(u, &mode); }

double StiffnessEigenvalue::negative(const Vector& u, Vector* mode) {
  const ShiftInvert t = impl_->shift_invert(u);
  RCP<MV> y;
  const double most_negative =
      extreme_eigenvalue(t.op, t.start, "SR", kSearchBlocks, kSearchRestarts, impl_->iterations, mode ? &y : nullptr);
  const double lambda = most_negative < 0.0 ? 1.0 / most_negative : 0.0;
  if (!(lambda < -impl_->zero_tolerance)) return std::numeric_limits<double>::infinity();
  if (mode) {  // T y = (1/lambda) y with y = M^1/2 v: v = M^-1/2 y.
    const RCP<const MultiVector> y_tpetra =
        Thyra::TpetraOperatorVectorExtraction<double, LO, GO, Node>::getConstTpetraMultiVector(y);
    mode->elementWiseMultiply(1.0, *impl_->inv_sqrt_mass, *y_tpetra->getVector(0), 0.0);
  }
  return lambda;
}

double StiffnessEigenvalue::lowest_positive(const Vector& u) {
  const ShiftInvert t = impl_->shift_invert(u);
  return 1.0 / extreme_eigenvalue(t.op, t.start, "LR", 20, 20, impl_->iterations);
}

}  // namespace gyrify
