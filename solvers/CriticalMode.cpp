#include "solvers/CriticalMode.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Vector.hpp>

#include "engine/scene/Scales.hpp"
#include "solvers/SlabModelEvaluator.hpp"
#include "solvers/StepSolver.hpp"
#include "solvers/StiffnessEigenvalue.hpp"
#include "solvers/StopRequest.hpp"
#include "solvers/SymmetricFactorization.hpp"

namespace gyrify {

namespace {

constexpr int kMaxInverseIterations = 40;
constexpr double kConverged = 1e-10;  // residual at which inverse iteration stops
constexpr double kAccepted = 1e-6;    // residual a mode must reach to be written

// K(u), M and the residual measure of one eigenpair estimate.
struct Pencil {
  RCP<CrsMatrix> K;
  RCP<Vector> M;  // lumped reference area, one entry per DOF
  double scale;   // E_GM / T0^2

  Pencil(const SlabModelEvaluator& model, const Scene& scene, const Vector& u)
      : K(model.create_tangent()), M(model.assembler().lumped_area()), scale(Scales::of(scene).stiffness(1.0)) {
    model.tangent(u, *K);
  }

  // Scales v to v^T M v = 1, and sets the Rayleigh quotient and the residual in `pair`.
  void evaluate(Vector& v, CriticalEigenpair& pair) const {
    Vector Mv(v.getMap()), Kv(v.getMap());
    Mv.elementWiseMultiply(1.0, *M, v, 0.0);
    const double norm = std::sqrt(v.dot(Mv));
    if (!(norm > 0.0) || !std::isfinite(norm)) throw std::runtime_error("the mode vanished");
    v.scale(1.0 / norm);
    Mv.scale(1.0 / norm);
    K->apply(v, Kv);
    pair.eigenvalue = v.dot(Kv);
    Kv.update(-pair.eigenvalue, Mv, 1.0);
    pair.residual = Kv.norm2() / (Mv.norm2() * scale);
  }
};

// The start field of StiffnessEigenvalue (keyed by the global DOF id), times M^-1/2.
RCP<Vector> start_field(const Pencil& p) {
  RCP<Vector> v = Teuchos::rcp(new Vector(p.M->getMap()));
  StiffnessEigenvalue::start_field(*v);
  auto s = v->getDataNonConst(0);
  const auto m = p.M->getData(0);
  for (LO i = 0; i < LO(s.size()); ++i) s[i] /= std::sqrt(m[i]);
  return v;
}

CriticalEigenpair by_inverse_iteration(SymmetricFactorization& f, const Pencil& p) {
  if (!f.factor(*p.K)) throw std::runtime_error("the factorisation of K failed: " + f.error());
  if (f.negative_eigenvalues() == 0) throw std::runtime_error("K is positive definite");
  CriticalEigenpair pair;
  pair.mode = start_field(p);
  Vector& v = *pair.mode;
  Vector Mv(v.getMap());
  for (pair.iterations = 1; pair.iterations <= kMaxInverseIterations; ++pair.iterations) {
    stop_if_requested();
    Mv.elementWiseMultiply(1.0, *p.M, v, 0.0);
    f.solve(Mv, v);
    p.evaluate(v, pair);
    if (pair.residual < kConverged) break;
  }
  return pair;
}

CriticalEigenpair by_eigensolver(StepSolver& solver, const Scene& scene, const Pencil& p, const Vector& u) {
  StiffnessEigenvalue eigen(solver.model(), scene);
  CriticalEigenpair pair;
  pair.mode = Teuchos::rcp(new Vector(u.getMap()));
  const double lambda = eigen.negative_mode(u, *pair.mode);
  pair.iterations = eigen.last_iterations();
  if (!(lambda < 0.0)) throw std::runtime_error("the eigensolver found no negative eigenvalue");
  p.evaluate(*pair.mode, pair);
  return pair;
}

}  // namespace

CriticalEigenpair critical_mode(StepSolver& solver, const Scene& scene, const Vector& u) {
  const Pencil p(solver.model(), scene, u);
  SymmetricFactorization* f = solver.factorization();
  const CriticalEigenpair pair = f ? by_inverse_iteration(*f, p) : by_eigensolver(solver, scene, p, u);
  if (!(pair.residual < kAccepted))
    throw std::runtime_error("the critical mode did not converge (residual " + std::to_string(pair.residual) + ")");
  if (!(pair.eigenvalue < 0.0))
    throw std::runtime_error("the eigenvalue nearest zero is not negative (" + std::to_string(pair.eigenvalue) + ")");
  return pair;
}

}  // namespace gyrify
