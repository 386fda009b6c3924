// The convenience forms of a material law in F_e (MaterialLaw.hpp).
#include "engine/material/MaterialLaw.hpp"

#include <limits>

namespace gyrify {

namespace {
Mat2 minus_identity(const Mat2& F) { return {F[0] - 1.0, F[1], F[2], F[3] - 1.0}; }
}  // namespace

double MaterialLaw::energy(const Mat2& F_e) const {
  const Mat2 H = minus_identity(F_e);
  if (!(1.0 + (H[0] + H[3] + (H[0] * H[3] - H[1] * H[2])) > 0.0)) return std::numeric_limits<double>::infinity();
  return at(H, kEnergy).energy;
}

Mat2 MaterialLaw::stress(const Mat2& F_e) const { return at(minus_identity(F_e), kStress).stress; }

Tangent2 MaterialLaw::tangent(const Mat2& F_e) const { return at(minus_identity(F_e), kTangent).tangent; }

}  // namespace gyrify
