// Compressible neo-Hookean law, plane strain (docs/physics.md, Material laws): the study's law.
//   psi = mu/2 (tr(F_e^T F_e) - 2 - 2 ln J_e) + lambda/2 (ln J_e)^2
//   P_e = mu (F_e - F_e^-T) + lambda ln(J_e) F_e^-T
//   A_e_iJkL = mu d_ik d_JL + c1 T_iL T_kJ + lambda T_iJ T_kL,  T = F_e^-T, c1 = mu - lambda ln J_e
//   P_e_zz = lambda ln J_e: the same law in 3-D, psi = mu/2 (tr(F_e^T F_e) - 3 - 2 ln J_e)
//         + lambda/2 (ln J_e)^2 with F_e_zz = 1, gives P_e_zz = mu (F_zz - 1/F_zz) + lambda ln(J_e) / F_zz.
// mu and lambda are its small-strain Lame parameters. The formulas are written once, in `at`.
#pragma once

#include "engine/material/MaterialLaw.hpp"

namespace gyrify {

class NeoHookean : public MaterialLaw {
 public:
  NeoHookean() = default;
  NeoHookean(double mu_, double lambda_) : mu(mu_), lambda(lambda_) {}
  // Lame parameters from Young's modulus E and Poisson ratio nu (0 <= nu < 0.5).
  static NeoHookean from_E_nu(double E, double nu);

  std::string name() const override { return "neo_hookean"; }
  LawPoint at(const Mat2& H_e, unsigned parts) const override;
  double shear_modulus() const override { return mu; }
  double lame_lambda() const override { return lambda; }

  double mu = 0.0;
  double lambda = 0.0;
};

// ln(det F) for F = I + H, accurate when H is small: log1p(H_xx + H_yy + H_xx H_yy - H_xy H_yx).
double log_det(const Mat2& F);

}  // namespace gyrify
