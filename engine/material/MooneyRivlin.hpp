// Compressible Mooney-Rivlin law, plane strain (docs/physics.md, Material laws):
//   psi = mu1/2 (I1 - 3 - 2 ln J) + mu2/2 (I2 - 3 - 4 ln J) + lambda/2 (ln J)^2
// with the 3-D invariants of C = F^T F at F_zz = 1: I1 = tr C2 + 1, I2 = tr C2 + J^2 (C2 the
// in-plane block). In plane strain the second invariant's term splits into a neo-Hookean part and
// a volumetric one,
//   psi = psi_NH(mu, lambda) + mu2/2 (J^2 - 1 - 2 ln J),   mu = mu1 + mu2,
// so the law is the neo-Hookean law (NeoHookean.hpp) plus
//   P_extra = mu2 (J^2 - 1) T,  A_extra_iJkL = mu2 [2 J^2 T_iJ T_kL - (J^2 - 1) T_iL T_kJ],
//   P_zz extra = mu2 (tr C2 - 2)    (T = F^-T; from dI2/dF_zz = 2 tr C2 at F_zz = 1).
// Linearised at F = I it is isotropic elasticity with shear modulus mu and Lame lambda + 2 mu2.
// Parameters: the small-strain E and nu of the layer, and the fraction beta = mu2 / mu of the
// shear modulus carried by the second invariant (Budday et al. 2017 fit brain tissue with
// beta near 1); mu2 = beta mu, lambda = lambda(E, nu) - 2 mu2 >= 0. beta = 0 is the neo-Hookean
// law exactly (every extra term is a product with mu2 = 0).
#pragma once

#include "engine/material/NeoHookean.hpp"

namespace gyrify {

class MooneyRivlin : public MaterialLaw {
 public:
  // From the small-strain E, nu and beta; lambda(E, nu) - 2 beta mu must not be negative.
  MooneyRivlin(double E, double nu, double beta);
  // The largest beta for nu: lambda(E, nu) / (2 mu) = nu / (1 - 2 nu).
  static double largest_fraction(double nu) { return nu / (1.0 - 2.0 * nu); }

  std::string name() const override { return "mooney_rivlin"; }
  LawPoint at(const Mat2& H_e, unsigned parts) const override;
  double shear_modulus() const override { return base_.mu; }
  double lame_lambda() const override { return base_.lambda + 2.0 * mu2_; }

 private:
  NeoHookean base_;  // mu = mu1 + mu2, lambda
  double mu2_ = 0.0;
};

}  // namespace gyrify
