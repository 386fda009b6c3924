// The critical mode of a state just past the loss of positive definiteness of its tangent K (the
// upper end of the theta_bifurcation bracket, solvers/UnfoldedBranch.hpp): the eigenpair of
// K v = lambda M v (M the lumped reference area) whose eigenvalue has just crossed zero, i.e. the
// eigenvalue nearest zero there, negative.
//
//   * direct route: inverse iteration v <- K^-1 M v with the MUMPS L D L^T factorisation of K
//     (solvers/SymmetricFactorization.hpp); each iteration is one back-substitution, and as the
//     crossed eigenvalue is within a bracket's width of zero while the others are not, a few
//     iterations reach round-off;
//   * iterative route: Anasazi on the shift-inverted tangent (StiffnessEigenvalue::negative_mode).
//
// Both start from the counter-based random field keyed by the global DOF id that
// StiffnessEigenvalue uses (inverse iteration from M^-1/2 of it, so that both routes pick the
// same vector of a degenerate eigenspace), so the mode does not depend on the number of ranks.
// In a homogeneous periodic box the critical eigenvalue is double (the fold pattern may sit
// anywhere along x): the mode is then the eigenspace's component of that start field.
#pragma once

#include "engine/dofs/TpetraTypes.hpp"
#include "engine/scene/Scene.hpp"

namespace gyrify {

class StepSolver;

struct CriticalEigenpair {
  double eigenvalue = 0.0;  // the Rayleigh quotient v^T K v / v^T M v (E / cm^2), < 0
  double residual = 0.0;    // ||K v - lambda M v||_2 / (||M v||_2 E_GM / T0^2)
  int iterations = 0;       // inverse iterations (direct) or Krylov-Schur iterations
  RCP<Vector> mode;         // v, with v^T M v = 1 (its sign as found)
};

// Collective. K at u and the solver model's nominal growth. Throws std::runtime_error when
// no negative eigenvalue is found, the factorisation fails, or the iteration does not converge.
CriticalEigenpair critical_mode(StepSolver& solver, const Scene& scene, const Vector& u);

}  // namespace gyrify
