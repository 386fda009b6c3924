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
};

}  // namespace gyrify
