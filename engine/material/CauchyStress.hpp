// The Cauchy (true) stress of the elastic part of the deformation at a point, plane strain
// (docs/observables.md, Stress fields). Symbols as in MaterialLaw.hpp:
//   sigma     = (1/J_e) P_e F_e^T, symmetric for the isotropic law (in-plane 2x2 block)
//   sigma_zz  = (1/J_e) P_e_zz F_e_zz with F_e_zz = 1: the stress across the plane that holds the
//               plane strain (lambda ln J_e / J_e for the neo-Hookean law)
//   p         = -(sigma_xx + sigma_yy + sigma_zz) / 3, pressure (positive in compression)
//   sigma_vM  = sqrt(3/2 s : s), von Mises stress of the 3-D deviator s = sigma + p I
// Units: those of the moduli mu and lambda (the scene's E). P_e comes from the law
// (MaterialLaw::at), its formulas written there only; H_e = F_e - I is given, so that nothing
// cancels near F_e = I. Knows nothing of meshes, ranks or Trilinos.
#pragma once

#include "engine/material/MaterialLaw.hpp"
#include "engine/material/Tensor2.hpp"

namespace gyrify {

struct CauchyStress {
  Mat2 sigma{};           // in-plane components, row-major {xx, xy, yx, yy}
  double sigma_zz = 0.0;  // out of plane
  double J_e = 1.0;       // det F_e

  double pressure() const;
  double von_mises() const;
};

// sigma of the law at H_e = F_e - I; requires J_e > 0.
CauchyStress cauchy_stress(const MaterialLaw& law, const Mat2& H_e);

}  // namespace gyrify
