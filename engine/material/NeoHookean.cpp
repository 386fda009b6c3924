// Compressible neo-Hookean law, plane strain (docs/physics.md, Material and growth). See NeoHookean.hpp;
// the formulas are in NeoHookean::at.
#include "engine/material/NeoHookean.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace gyrify {

NeoHookean NeoHookean::from_E_nu(double E, double nu) {
  if (!(E > 0.0) || !(nu >= 0.0) || !(nu < 0.5)) {
    throw std::invalid_argument("NeoHookean::from_E_nu: need E > 0 and 0 <= nu < 0.5");
  }
  NeoHookean law;
  law.mu = E / (2.0 * (1.0 + nu));
  law.lambda = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
  return law;
}

double log_det(const Mat2& F) {
  const double hxx = F[0] - 1.0, hxy = F[1], hyx = F[2], hyy = F[3] - 1.0;
  return std::log1p(hxx + hyy + hxx * hyy - hxy * hyx);
}

namespace {
Mat2 minus_identity(const Mat2& F) { return {F[0] - 1.0, F[1], F[2], F[3] - 1.0}; }
}  // namespace

double NeoHookean::energy(const Mat2& F_e) const {
  const Mat2 H = minus_identity(F_e);
  if (!(1.0 + (H[0] + H[3] + (H[0] * H[3] - H[1] * H[2])) > 0.0)) return std::numeric_limits<double>::infinity();
  return at(H, kEnergy).energy;
}

Mat2 NeoHookean::stress(const Mat2& F_e) const { return at(minus_identity(F_e), kStress).stress; }

Tangent2 NeoHookean::tangent(const Mat2& F_e) const {
  const NeoHookeanPoint p = at(minus_identity(F_e), kTangent);
  const Mat2& T = p.inverse_transpose;  // T_iJ = (F^-1)_Ji
  Tangent2 A{};
  for (int i = 0; i < 2; ++i)
    for (int J = 0; J < 2; ++J)
      for (int k = 0; k < 2; ++k)
        for (int L = 0; L < 2; ++L) {
          double a = p.c1 * T[2 * i + L] * T[2 * k + J] + lambda * T[2 * i + J] * T[2 * k + L];
          if (i == k && J == L) a += mu;
          A[(2 * i + J) * 4 + (2 * k + L)] = a;
        }
  return A;
}

}  // namespace gyrify
