// Compressible Mooney-Rivlin law, plane strain. See MooneyRivlin.hpp for the formulas.
#include "engine/material/MooneyRivlin.hpp"

#include <cmath>
#include <stdexcept>

#include "engine/material/InverseTranspose.hpp"
#include "engine/material/LogSeries.hpp"

namespace gyrify {

MooneyRivlin::MooneyRivlin(double E, double nu, double beta) : base_(NeoHookean::from_E_nu(E, nu)) {
  if (!(beta >= 0.0) || !(beta <= largest_fraction(nu)))
    throw std::invalid_argument("MooneyRivlin: need 0 <= beta <= nu / (1 - 2 nu)");
  mu2_ = beta * base_.mu;
  base_.lambda -= 2.0 * mu2_;
}

// x = J - 1, J^2 - 1 = x (2 + x), J^2 - 1 - 2 ln J = 2 (x - ln(1 + x)) + x^2: free of cancellation.
LawPoint MooneyRivlin::at(const Mat2& H, unsigned parts) const {
  LawPoint p = base_.at(H, parts);
  const double x = H[0] + H[3] + (H[0] * H[3] - H[1] * H[2]);
  const double J2m1 = x * (2.0 + x);
  if (parts & kEnergy) p.energy += 0.5 * mu2_ * (2.0 * x_minus_log1p(x, std::log1p(x)) + x * x);
  if (parts & kOutOfPlaneStress) {
    const double trC2m2 = 2.0 * (H[0] + H[3]) + (H[0] * H[0] + H[1] * H[1] + H[2] * H[2] + H[3] * H[3]);
    p.stress_zz += mu2_ * trC2m2;
  }
  if (!(parts & (kStress | kTangent))) return p;
  const double invJ = 1.0 / (1.0 + x);
  const Mat2 T = inverse_transpose(H, invJ);
  if (parts & kStress)
    for (int m = 0; m < 4; ++m) p.stress[m] += mu2_ * J2m1 * T[m];
  if (parts & kTangent) {
    const double J2 = (1.0 + x) * (1.0 + x);
    for (int i = 0; i < 2; ++i)
      for (int J = 0; J < 2; ++J)
        for (int k = 0; k < 2; ++k)
          for (int L = 0; L < 2; ++L)
            p.tangent[(2 * i + J) * 4 + (2 * k + L)] +=
                mu2_ * (2.0 * J2 * T[2 * i + J] * T[2 * k + L] - J2m1 * T[2 * i + L] * T[2 * k + J]);
  }
  return p;
}

}  // namespace gyrify
