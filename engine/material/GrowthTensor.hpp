// Growth tensor of the gray matter (docs/physics.md, Material and growth): tangential growth along x,
//   F_g = diag(theta, 1) = theta I + (1 - theta) e_y (x) e_y,   J_g = det F_g = theta.
// In the white matter F_g = I (theta = 1). Knows nothing of meshes.
#pragma once

#include "engine/material/Tensor2.hpp"

namespace gyrify {

struct GrowthTensor {
  double theta = 1.0;  // tangential growth stretch

  double J() const { return theta; }
  Mat2 F_g() const { return {theta, 0.0, 0.0, 1.0}; }
  Mat2 inverse() const { return {1.0 / theta, 0.0, 0.0, 1.0}; }
  // H_e = F_e - I = F F_g^-1 - I from H = F - I, without adding I (exact at theta = 1):
  //   H_e = {(H_xx + 1 - theta) / theta, H_xy, H_yx / theta, H_yy}.
  Mat2 elastic_H(const Mat2& H) const {
    const double inv_theta = 1.0 / theta;
    return {(H[0] + (1.0 - theta)) * inv_theta, H[1], H[2] * inv_theta, H[3]};
  }
};

}  // namespace gyrify
