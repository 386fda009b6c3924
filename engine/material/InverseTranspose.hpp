// T = F^-T of F = I + H, from H and 1 / J (J = det F), without forming F: T_iJ = (F^-1)_Ji,
//   T = [[1 + H_yy, -H_yx], [-H_xy, 1 + H_xx]] / J.
// The laws' tangents and stresses share it (NeoHookean.cpp, MooneyRivlin.cpp).
#pragma once

#include "engine/material/Tensor2.hpp"

namespace gyrify {

inline Mat2 inverse_transpose(const Mat2& H, double inv_J) {
  return {(1.0 + H[3]) * inv_J, -H[2] * inv_J, -H[1] * inv_J, (1.0 + H[0]) * inv_J};
}

}  // namespace gyrify
