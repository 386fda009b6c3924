// Compressible neo-Hookean law, plane strain (docs/physics.md, Material and growth). See NeoHookean.hpp.
//
// Everything is evaluated from H = F_e - I (exact in floating point near I), in forms free of
// cancellation near F_e = I:
//   x        = J - 1 = H_xx + H_yy + det H,          ln J = log1p(x)
//   psi      = mu/2 [(H_xx - H_yy)^2 + (H_xy + H_yx)^2] + mu (x - log1p x) + lambda/2 (ln J)^2
//              (uses tr(F^T F) - 2 - 2 ln J = |H|^2 - 2 det H + 2 (x - ln(1 + x)); every term >= 0)
//   F - F^-T = M / J with M_xx = 2 H_xx + det H + x H_xx, M_xy = (1 + x) H_xy + H_yx,
//              M_yx = (1 + x) H_yx + H_xy, M_yy = 2 H_yy + det H + x H_yy
//   A_iJkL   = mu d_ik d_JL + (mu - lambda ln J) Finv_Jk Finv_Li + lambda Finv_Ji Finv_Lk
// The element kernel (engine/assembly/QuadElement.cpp) uses the same formulas inline.
#include "engine/material/NeoHookean.hpp"

#include "engine/material/LogSeries.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace gyrify {

namespace {}  // namespace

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

double NeoHookean::energy(const Mat2& F_e) const {
  const double hxx = F_e[0] - 1.0, hxy = F_e[1], hyx = F_e[2], hyy = F_e[3] - 1.0;
  const double x = hxx + hyy + (hxx * hyy - hxy * hyx);
  if (!(1.0 + x > 0.0)) return std::numeric_limits<double>::infinity();
  const double lnJ = std::log1p(x);
  const double dev = (hxx - hyy) * (hxx - hyy) + (hxy + hyx) * (hxy + hyx);
  return 0.5 * mu * dev + mu * x_minus_log1p(x, lnJ) + 0.5 * lambda * lnJ * lnJ;
}

Mat2 NeoHookean::stress(const Mat2& F_e) const {
  const double hxx = F_e[0] - 1.0, hxy = F_e[1], hyx = F_e[2], hyy = F_e[3] - 1.0;
  const double dh = hxx * hyy - hxy * hyx;
  const double x = hxx + hyy + dh;
  const double invJ = 1.0 / (1.0 + x);
  const double lnJ = std::log1p(x);
  const double ll = lambda * lnJ;
  // P = (mu M + lambda lnJ cof(F)) / J, cof(F) = J F^-T = [[F_yy, -F_yx], [-F_xy, F_xx]].
  return {(mu * (2.0 * hxx + dh + x * hxx) + ll * F_e[3]) * invJ, (mu * ((1.0 + x) * hxy + hyx) - ll * F_e[2]) * invJ,
          (mu * ((1.0 + x) * hyx + hxy) - ll * F_e[1]) * invJ, (mu * (2.0 * hyy + dh + x * hyy) + ll * F_e[0]) * invJ};
}

Tangent2 NeoHookean::tangent(const Mat2& F_e) const {
  const double lnJ = log_det(F_e);
  const double invJ = 1.0 / det(F_e);
  // Finv row-major: Finv[2*J + k] = (F^-1)_Jk.
  const double Finv[4] = {F_e[3] * invJ, -F_e[1] * invJ, -F_e[2] * invJ, F_e[0] * invJ};
  const double c1 = mu - lambda * lnJ;
  Tangent2 A{};
  for (int i = 0; i < 2; ++i)
    for (int J = 0; J < 2; ++J)
      for (int k = 0; k < 2; ++k)
        for (int L = 0; L < 2; ++L) {
          double a = c1 * Finv[2 * J + k] * Finv[2 * L + i] + lambda * Finv[2 * J + i] * Finv[2 * L + k];
          if (i == k && J == L) a += mu;
          A[(2 * i + J) * 4 + (2 * k + L)] = a;
        }
  return A;
}

}  // namespace gyrify
