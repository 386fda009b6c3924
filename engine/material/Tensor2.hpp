// Small fixed-size tensors of plane strain, row-major: F = {F_xx, F_xy, F_yx, F_yy}.
// A fourth-order tangent dP_iJ/dF_kL is stored at index (2*i + J) * 4 + (2*k + L).
#pragma once

#include <array>

namespace gyrify {

using Mat2 = std::array<double, 4>;
using Tangent2 = std::array<double, 16>;

inline double det(const Mat2& A) { return A[0] * A[3] - A[1] * A[2]; }

}  // namespace gyrify
