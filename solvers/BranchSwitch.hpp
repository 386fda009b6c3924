// Branch switching at a perfect bifurcation. Without a perturbation a symmetric state (the flat
// homogeneous slab) stays an equilibrium past the bifurcation, and Newton converges to it: the
// run follows an unstable branch. After each accepted step BranchSwitch tests the tangent
// stiffness for a negative eigenvalue (StiffnessEigenvalue); when there is one it adds the
// unstable mode v to u, scaled so that its largest displacement is `amplitude` x T0 and with
// the sign that lowers the energy, and descends the energy from there (StepSolver::descend):
// the state slides onto the stable, folded branch. The switch is kept only if the energy fell.
// Near the bifurcation the new folds are shallow and Newton's next step may fall back onto the
// symmetric state, so the tests go on after a switch and stop once three in a row have found
// the state stable (docs/stability.md).
#pragma once

#include <memory>
#include <string>

#include "solvers/StepSolver.hpp"

namespace gyrify {

struct BranchSwitchRecord {
  bool tested = false;       // this step's state was tested
  bool switched = false;     // and moved to another branch
  double eigenvalue = 0.0;   // the negative eigenvalue found (E / cm^2); +inf if none
  double energy_drop = 0.0;  // W(before) - W(after) of a switch
  int eigen_iterations = 0;
  StepOutcome descent;  // the solve that found the new equilibrium
};

class BranchSwitch {
 public:
  BranchSwitch(StepSolver& solver, const Scene& scene, double amplitude = 0.05);
  ~BranchSwitch();

  // Collective. Tests the converged state u of the current growth and switches it if unstable.
  BranchSwitchRecord after_step(Vector& u);
  bool done() const;  // switched, and stable since: no more tests

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gyrify
