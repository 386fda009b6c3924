// Compressible neo-Hookean law, plane strain (docs/physics.md, Material laws). See NeoHookean.hpp.
#include "engine/material/NeoHookean.hpp"

#include <cmath>
#include <stdexcept>

#include "engine/material/InverseTranspose.hpp"
#include "engine/material/LogSeries.hpp"

namespace gyrify {

NeoHookean NeoHookean::from_E_nu(double E, double nu) {
  if (!(E > 0.0) || !(nu >= 0.0) || !(nu < 0.5)) {
    throw std::invalid_argument("NeoHookean::from_E_nu: need E > 0 and 0 <= nu < 0.5");
  }
  return {E / (2.0 * (1.0 + nu)), E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu))};
}

double log_det(const Mat2& F) {
  const double hxx = F[0] - 1.0, hxy = F[1], hyx = F[2], hyy = F[3] - 1.0;
  return std::log1p(hxx + hyy + hxx * hyy - hxy * hyx);
}

// With H = H_e, x = J - 1 = H_xx + H_yy + det H and ln J = log1p(x):
//   psi = mu/2 [(H_xx - H_yy)^2 + (H_xy + H_yx)^2] + mu (x - log1p x) + lambda/2 (ln J)^2
//     (tr(F^T F) - 2 - 2 ln J = |H|^2 - 2 det H + 2 (x - ln(1 + x)); every term >= 0);
//   P = (mu M + lambda ln J cof F) / J with M = J (F - F^-T):
//     M_xx = 2 H_xx + det H + x H_xx, M_xy = (1 + x) H_xy + H_yx, M_yx = (1 + x) H_yx + H_xy,
//     M_yy = 2 H_yy + det H + x H_yy;  cof F = J F^-T = [[1 + H_yy, -H_yx], [-H_xy, 1 + H_xx]].
LawPoint NeoHookean::at(const Mat2& H, unsigned parts) const {
  const double exx = H[0], exy = H[1], eyx = H[2], eyy = H[3];
  const double dh = exx * eyy - exy * eyx;
  const double x = exx + eyy + dh;
  const double lnJ = std::log1p(x);
  LawPoint p;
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
    const Mat2 T = inverse_transpose(H, invJ);
    const double c1 = mu - lambda * lnJ;
    for (int i = 0; i < 2; ++i)
      for (int J = 0; J < 2; ++J)
        for (int k = 0; k < 2; ++k)
          for (int L = 0; L < 2; ++L) {
            double a = c1 * T[2 * i + L] * T[2 * k + J] + lambda * T[2 * i + J] * T[2 * k + L];
            if (i == k && J == L) a += mu;
            p.tangent[(2 * i + J) * 4 + (2 * k + L)] = a;
          }
  }
  return p;
}

}  // namespace gyrify
