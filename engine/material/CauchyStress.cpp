// The Cauchy stress of the elastic part (CauchyStress.hpp).
//   J_e sigma_ij = sum_K P_e_iK F_e_jK = P_e_ij + sum_K P_e_iK H_e_jK   (F_e = I + H_e)
// is formed from P_e and H_e, both free of cancellation near F_e = I.
#include "engine/material/CauchyStress.hpp"

#include <cmath>

namespace gyrify {

CauchyStress cauchy_stress(const MaterialLaw& law, const Mat2& H) {
  const LawPoint m = law.at(H, MaterialLaw::kStress | MaterialLaw::kOutOfPlaneStress);
  const Mat2& P = m.stress;
  CauchyStress s;
  s.J_e = 1.0 + (H[0] + H[3] + det(H));
  const double inv_J = 1.0 / s.J_e;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      s.sigma[2 * i + j] = (P[2 * i + j] + P[2 * i] * H[2 * j] + P[2 * i + 1] * H[2 * j + 1]) * inv_J;
  s.sigma_zz = m.stress_zz * inv_J;
  return s;
}

double CauchyStress::pressure() const { return -(sigma[0] + sigma[3] + sigma_zz) / 3.0; }

// 3/2 s : s = 1/2 [(s_xx - s_yy)^2 + (s_yy - s_zz)^2 + (s_zz - s_xx)^2] + 3 s_xy^2 (no shear
// out of the plane; sigma_xy and sigma_yx averaged, equal to rounding).
double CauchyStress::von_mises() const {
  const double xx = sigma[0], yy = sigma[3], zz = sigma_zz, xy = 0.5 * (sigma[1] + sigma[2]);
  return std::sqrt(0.5 * ((xx - yy) * (xx - yy) + (yy - zz) * (yy - zz) + (zz - xx) * (zz - xx)) + 3.0 * xy * xy);
}

}  // namespace gyrify
