// Compressible neo-Hookean law of the elastic part of the deformation, plane strain
// (docs/physics.md, Material and growth). Symbols:
//   F_e   elastic deformation gradient (2x2; F_zz = 1), J_e = det F_e
//   psi   strain energy per unit grown volume
//         psi = mu/2 (tr(F_e^T F_e) - 2 - 2 ln J_e) + lambda/2 (ln J_e)^2
//   P_e   first Piola stress, P_e = dpsi/dF_e = mu (F_e - F_e^-T) + lambda ln(J_e) F_e^-T
//   A_e   tangent, A_e = dP_e/dF_e (index layout: Tensor2.hpp)
// ln J_e is computed without cancellation near F_e = I.
// Knows nothing of meshes, ranks or Trilinos.
#pragma once

#include "engine/material/Tensor2.hpp"

namespace gyrify {

struct NeoHookean {
  double mu = 0.0;
  double lambda = 0.0;

  // Lame parameters from Young's modulus E and Poisson ratio nu (0 <= nu < 0.5).
  static NeoHookean from_E_nu(double E, double nu);

  // psi(F_e); +infinity when J_e <= 0.
  double energy(const Mat2& F_e) const;
  // P_e(F_e); requires J_e > 0.
  Mat2 stress(const Mat2& F_e) const;
  // A_e(F_e) = dP_e/dF_e; requires J_e > 0.
  Tangent2 tangent(const Mat2& F_e) const;
};

// ln(det F) for F = I + H, accurate when H is small: log1p(H_xx + H_yy + H_xx H_yy - H_xy H_yx).
double log_det(const Mat2& F);

}  // namespace gyrify
