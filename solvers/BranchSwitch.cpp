#include "solvers/BranchSwitch.hpp"

#include <cmath>
#include <limits>

#include <Tpetra_Vector.hpp>

#include "engine/scene/Scales.hpp"
#include "solvers/SlabModelEvaluator.hpp"
#include "solvers/StiffnessEigenvalue.hpp"

namespace gyrify {

constexpr int kStableTests = 3;

struct BranchSwitch::Impl {
  StepSolver& solver;
  StiffnessEigenvalue eigen;
  double amplitude;       // largest displacement of the push, in cm
  bool switched = false;  // at least once
  int stable_since = 0;   // consecutive positive-definite tests since the last switch
  bool done = false;

  Impl(StepSolver& s, const Scene& scene, double amp)
      : solver(s), eigen(s.model(), scene), amplitude(amp * Scales::of(scene).length) {}
};

BranchSwitch::BranchSwitch(StepSolver& solver, const Scene& scene, double amplitude)
    : impl_(std::make_unique<Impl>(solver, scene, amplitude)) {}

BranchSwitch::~BranchSwitch() = default;

bool BranchSwitch::done() const { return impl_->done; }

BranchSwitchRecord BranchSwitch::after_step(Vector& u) {
  Impl& m = *impl_;
  BranchSwitchRecord rec;
  if (m.done) return rec;
  rec.tested = true;
  Vector mode(u.getMap());
  // On the direct route the inertia tells at the cost of one factorisation whether there is a
  // mode to follow; the eigensolver is asked for it only then.
  if (m.solver.negative_eigenvalues(u, m.eigen.zero_tolerance()) == 0) {
    rec.eigenvalue = std::numeric_limits<double>::infinity();
  } else {
    rec.eigenvalue = m.eigen.negative_mode(u, mode);
    rec.eigen_iterations = m.eigen.last_iterations();
  }
  if (!(rec.eigenvalue < 0.0)) {
    // Near the bifurcation the folds are shallow and the next step's Newton may fall back to
    // the unstable symmetric state; stop testing once the state has stayed stable a while.
    if (m.switched && ++m.stable_since >= kStableTests) m.done = true;
    return rec;
  }

  const double scale = m.amplitude / mode.normInf();
  const double W0 = m.solver.model().energy(u);
  Vector best(u, Teuchos::Copy);
  double best_W = W0;
  // Either sign of the mode lowers the energy to second order; the cubic term picks one.
  for (double sign : {1.0, -1.0}) {
    Vector trial(u, Teuchos::Copy);
    trial.update(sign * scale, mode, 1.0);
    const StepOutcome out = m.solver.descend(trial);
    if (!out.converged) continue;
    const double W = m.solver.model().energy(trial);
    if (W < best_W) {
      best_W = W;
      best.update(1.0, trial, 0.0);
      rec.descent = out;
    }
  }
  if (best_W < W0) {
    u.update(1.0, best, 0.0);
    rec.switched = true;
    rec.energy_drop = W0 - best_W;
    m.switched = true;
    m.stable_since = 0;
  }
  return rec;
}

}  // namespace gyrify
