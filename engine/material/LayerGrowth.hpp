// The growth law of the study and its extensions (docs/physics.md, Material and growth).
// The local growth of the cortex,
//   theta(x) = 1 + (theta - 1) (1 + B sin(2 pi x / L_g))      (B = growth.field.amplitude,
//                                                              L_g = growth.field.period),
// grows the gray matter tangentially by theta(x) and across the layer by 1 + r (theta(x) - 1)
// (r = growth.across_ratio), and the white matter by the fraction w = growth.white_fraction of
// the same growth:
//   F_g = diag(g, 1 + r (g - 1)),  g = theta(x) in the gray matter, 1 + w (theta(x) - 1) in the white.
// The study's law is B = r = w = 0: F_g = diag(theta, 1) in the cortex, I below it.
#pragma once

#include "engine/material/GrowthLaw.hpp"

namespace gyrify {

struct LayerGrowthParameters {
  double across_ratio = 0.0;     // r
  double field_amplitude = 0.0;  // B, |B| < 1
  double field_period = 10.0;    // L_g [cm]
  double white_fraction = 0.0;   // w
};

class LayerGrowth : public GrowthLaw {
 public:
  explicit LayerGrowth(const LayerGrowthParameters& p = {}) : p_(p) {}
  std::string name() const override { return "layer"; }
  GrowthPoint at(double theta, double x, Layer layer) const override;
  bool uniform_along_slab() const override { return p_.field_amplitude == 0.0; }

 private:
  LayerGrowthParameters p_;
};

}  // namespace gyrify
