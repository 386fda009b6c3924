// x - log1p(x) for x > -1 with full relative accuracy at small |x| (the value is ~x^2/2), used by
// the neo-Hookean energy near F_e = I. lnJ = log1p(x) is passed in since callers have it.
// log1p(x) = 2 atanh(u), u = x / (2 + x), |u| <= 0.0527 for |x| <= 0.1; x - 2u = x u.
#pragma once

#include <cmath>

namespace gyrify {

inline double x_minus_log1p(double x, double lnJ) {
  if (std::fabs(x) > 0.1) return x - lnJ;
  const double u = x / (2.0 + x);
  const double u2 = u * u;
  const double series = 1.0 / 3 + u2 * (1.0 / 5 + u2 * (1.0 / 7 + u2 * (1.0 / 9 + u2 * (1.0 / 11 + u2 * (1.0 / 13)))));
  return x * u - 2.0 * u * u2 * series;
}

}  // namespace gyrify
