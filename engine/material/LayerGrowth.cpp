// The study's growth law and its extensions. See LayerGrowth.hpp.
#include "engine/material/LayerGrowth.hpp"

#include <cmath>

namespace gyrify {

GrowthPoint LayerGrowth::at(double theta, double x, Layer layer) const {
  constexpr double kTwoPi = 6.283185307179586476925;
  double excess = theta - 1.0;  // g - 1, kept apart so that F_g^-1 - I = -excess / g is exact near 1
  if (p_.field_amplitude != 0.0) excess *= 1.0 + p_.field_amplitude * std::sin(kTwoPi * x / p_.field_period);
  if (layer == Layer::white) excess *= p_.white_fraction;
  const double across = p_.across_ratio * excess;
  GrowthPoint g;
  const double tx = 1.0 + excess, ty = 1.0 + across;
  g.inverse = {1.0 / tx, 0.0, 0.0, 1.0 / ty};
  g.inverse_minus_identity = {-excess / tx, 0.0, 0.0, -across / ty};
  g.J = tx * ty;
  return g;
}

}  // namespace gyrify
