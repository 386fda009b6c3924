// The lowest eigenvalue of the tangent stiffness K(u) = dR/du measured against the lumped
// reference area M (the generalised problem K v = lambda M v, so that lambda does not scale
// with the mesh: units E / cm^2); it changes sign where the state loses stability (the
// bifurcation of the unfolded branch).
//
// Computed by Anasazi's block Krylov-Schur on the shift-and-invert operator
// T = M^1/2 K^-1 M^1/2 (symmetric, eigenvalues 1 / lambda), whose solves are Belos GMRES +
// MueLu from the scene's solver settings at relative tolerance 1e-7. Two extreme eigenvalues of T:
//   * the most negative ("SR"): if it is < 0, K is indefinite and lambda = 1 / it is the
//     negative eigenvalue nearest zero (the one that just crossed). A negative eigenvalue of T
//     is exterior and separated from the positive ones, which accumulate at 0+, so a few
//     restarts find it; without one, "SR" hunts in that accumulation and is cut short;
//   * the largest ("LR"): lambda = 1 / it is the lowest eigenvalue of K when K is positive
//     definite.
// The eigenvalue nearest zero alone would not do: once a fold mode has crossed, its eigenvalue
// runs negative fast, and soft modes of the white matter (its shear modes over the depth,
// about mu_WM (pi / 2H)^2) are nearer zero.
#pragma once

#include <memory>

#include "engine/dofs/TpetraTypes.hpp"
#include "engine/scene/Scene.hpp"

namespace gyrify {

class SlabModelEvaluator;

// K(u) at the model's nominal growth.
class StiffnessEigenvalue {
 public:
  StiffnessEigenvalue(const SlabModelEvaluator& model, const Scene& scene);
  ~StiffnessEigenvalue();

  // Collective. NaN if Anasazi does not converge. The start vector is a counter-based random
  // field keyed by the global DOF id, so the result does not depend on the number of ranks.
  // The negative eigenvalue of (K(u), M) nearest zero; +infinity when none is found (K is
  // positive semi-definite). Eigenvalues above -zero_tolerance() count as zero: a folded
  // homogeneous slab has a neutral mode (it may slide along x), found at about -1e-12.
  double negative_eigenvalue(const Vector& u);
  // The same, and its eigenvector v (K v = lambda M v) in `mode` when there is one.
  double negative_mode(const Vector& u, Vector& mode);
  // The lowest eigenvalue of (K(u), M), for K positive definite (else meaningless).
  double lowest_positive(const Vector& u);
  int last_iterations() const;    // Krylov-Schur iterations of the last call (one solve each)
  double zero_tolerance() const;  // 1e-6 E_GM / T0^2
  static double zero_tolerance(const Scene& scene);
  // Fills the first column of `start` with the start field of the eigensolves: a counter-based
  // random field in [-1/2, 1/2) keyed by the global DOF id, the same on any number of ranks.
  static void start_field(MultiVector& start);

 private:
  double negative(const Vector& u, Vector* mode);  // both of the above
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gyrify
