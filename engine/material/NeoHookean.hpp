// Compressible neo-Hookean law of the elastic part of the deformation, plane strain
// (docs/physics.md, Material and growth). Symbols:
//   F_e   elastic deformation gradient (2x2; F_zz = 1), J_e = det F_e
//   psi   strain energy per unit grown volume
//         psi = mu/2 (tr(F_e^T F_e) - 2 - 2 ln J_e) + lambda/2 (ln J_e)^2
//   P_e   first Piola stress, P_e = dpsi/dF_e = mu (F_e - F_e^-T) + lambda ln(J_e) F_e^-T
//   A_e   tangent, A_e = dP_e/dF_e (index layout: Tensor2.hpp)
//   P_e_zz the out-of-plane stress that holds F_zz = 1: the same law in 3-D,
//         psi = mu/2 (tr(F_e^T F_e) - 3 - 2 ln J_e) + lambda/2 (ln J_e)^2 with F_e_zz = 1, gives
//         P_e_zz = mu (F_zz - 1/F_zz) + lambda ln(J_e) / F_zz = lambda ln J_e
// Everything is evaluated from H_e = F_e - I, without cancellation near F_e = I; the element
// kernel (engine/assembly/QuadElement.cpp) evaluates the law through `at`, the one place its
// formulas are written. Knows nothing of meshes, ranks or Trilinos.
#pragma once

#include <cmath>

#include "engine/material/LogSeries.hpp"
#include "engine/material/Tensor2.hpp"

namespace gyrify {

// The law at one point, what a kernel needs of it at once. With T = F_e^-T,
//   A_e_iJkL = mu d_ik d_JL + c1 T_iL T_kJ + lambda T_iJ T_kL,   c1 = mu - lambda ln J_e.
struct NeoHookeanPoint {
  double energy = 0.0;       // psi (when asked for)
  Mat2 stress{};             // P_e (when asked for)
  Mat2 inverse_transpose{};  // T = F_e^-T (when the tangent is asked for)
  double c1 = 0.0;           // mu - lambda ln J_e (when the tangent is asked for)
  double stress_zz = 0.0;    // P_e_zz (when the out-of-plane stress is asked for)
};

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

  enum Parts : unsigned { kEnergy = 1u, kStress = 2u, kTangent = 4u, kOutOfPlaneStress = 8u };
  // The parts asked for (a bitwise OR of Parts) at H_e = F_e - I; requires J_e > 0.
  inline NeoHookeanPoint at(const Mat2& H_e, unsigned parts) const;
};

inline NeoHookeanPoint NeoHookean::at(const Mat2& H, unsigned parts) const {
  // x = J - 1 = H_xx + H_yy + det H, ln J = log1p(x);
  // psi = mu/2 [(H_xx - H_yy)^2 + (H_xy + H_yx)^2] + mu (x - log1p x) + lambda/2 (ln J)^2
  //   (tr(F^T F) - 2 - 2 ln J = |H|^2 - 2 det H + 2 (x - ln(1 + x)); every term >= 0);
  // P = (mu M + lambda ln J cof F) / J with M = J (F - F^-T):
  //   M_xx = 2 H_xx + det H + x H_xx, M_xy = (1 + x) H_xy + H_yx, M_yx = (1 + x) H_yx + H_xy,
  //   M_yy = 2 H_yy + det H + x H_yy;  cof F = J F^-T = [[1 + H_yy, -H_yx], [-H_xy, 1 + H_xx]].
  const double exx = H[0], exy = H[1], eyx = H[2], eyy = H[3];
  const double dh = exx * eyy - exy * eyx;
  const double x = exx + eyy + dh;
  const double lnJ = std::log1p(x);
  NeoHookeanPoint p;
  if (parts & kEnergy) {
    const double dev = (exx - eyy) * (exx - eyy) + (exy + eyx) * (exy + eyx);
    p.energy = 0.5 * mu * dev + mu * x_minus_log1p(x, lnJ) + 0.5 * lambda * lnJ * lnJ;
  }
  if (parts & kOutOfPlaneStress) p.stress_zz = lambda * lnJ;
  if (!(parts & (kStress | kTangent))) return p;
  const double invJ = 1.0 / (1.0 + x);
  if (parts & kStress) {
    const double ll = lambda * lnJ;
    p.stress = {(mu * (2.0 * exx + dh + x * exx) + ll * (1.0 + eyy)) * invJ,
                (mu * ((1.0 + x) * exy + eyx) - ll * eyx) * invJ, (mu * ((1.0 + x) * eyx + exy) - ll * exy) * invJ,
                (mu * (2.0 * eyy + dh + x * eyy) + ll * (1.0 + exx)) * invJ};
  }
  if (parts & kTangent) {
    p.inverse_transpose = {(1.0 + eyy) * invJ, -eyx * invJ, -exy * invJ, (1.0 + exx) * invJ};
    p.c1 = mu - lambda * lnJ;
  }
  return p;
}

// ln(det F) for F = I + H, accurate when H is small: log1p(H_xx + H_yy + H_xx H_yy - H_xy H_yx).
double log_det(const Mat2& F);

}  // namespace gyrify
