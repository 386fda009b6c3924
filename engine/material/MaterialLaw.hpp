// The interface of a hyperelastic law of the elastic part of the deformation, plane strain
// (docs/physics.md, Material laws). Symbols:
//   F_e   elastic deformation gradient (2x2; F_zz = 1), J_e = det F_e, H_e = F_e - I
//   psi   strain energy per unit grown volume
//   P_e   first Piola stress, dpsi/dF_e
//   A_e   tangent, dP_e/dF_e, A_e[(2i + J) * 4 + (2k + L)] = dP_e_iJ / dF_e_kL (Tensor2.hpp)
//   P_e_zz the out-of-plane stress that holds F_zz = 1 (for the Cauchy stress, CauchyStress.hpp)
// A law is evaluated from H_e, so that nothing cancels near F_e = I, and knows nothing of
// meshes, ranks or Trilinos. The element kernel (engine/assembly/QuadElement.cpp) contracts P_e
// and A_e with the shape gradients and contains no law-specific algebra; a new law is one class
// deriving from MaterialLaw and one entry in the registry (MaterialLaws.hpp).
//
// State: the laws here are elastic (psi depends on F_e alone). A history-dependent law would
// carry a per-quadrature-point state (`LawState`) that `at` reads and an `update` commits once a
// growth step is accepted; the kernel passes none today.
#pragma once

#include <string>

#include "engine/material/Tensor2.hpp"

namespace gyrify {

// What a kernel needs of a law at one point; only the parts asked for are set (the arrays are
// left uninitialised otherwise: the kernel asks for the tangent at a fraction of its calls).
struct LawPoint {
  double energy = 0.0;     // psi
  Mat2 stress;             // P_e
  Tangent2 tangent;        // A_e
  double stress_zz = 0.0;  // P_e_zz
};

class MaterialLaw {
 public:
  enum Parts : unsigned { kEnergy = 1u, kStress = 2u, kTangent = 4u, kOutOfPlaneStress = 8u };

  virtual ~MaterialLaw() = default;
  // The registry's name of the law (MaterialLaws.hpp).
  virtual std::string name() const = 0;
  // The parts asked for (a bitwise OR of Parts) at H_e = F_e - I; requires J_e > 0.
  virtual LawPoint at(const Mat2& H_e, unsigned parts) const = 0;
  // The small-strain moduli at F_e = I (the law linearised is isotropic elasticity with them).
  virtual double shear_modulus() const = 0;
  virtual double lame_lambda() const = 0;

  // Convenience forms in F_e (tests, the 1-D solutions): psi (+infinity when J_e <= 0), P_e, A_e.
  double energy(const Mat2& F_e) const;
  Mat2 stress(const Mat2& F_e) const;
  Tangent2 tangent(const Mat2& F_e) const;
};

}  // namespace gyrify
