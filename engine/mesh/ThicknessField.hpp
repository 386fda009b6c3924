// Cortical thickness along the slab (docs/physics.md, The body):
//   T(X_x) = T0 + A sin(2 pi X_x / L_t)
// The gray matter occupies X_y > H - T(X_x).
#pragma once

#include <cmath>

#include "engine/scene/Scene.hpp"

namespace gyrify {

class ThicknessField {
 public:
  explicit ThicknessField(const ThicknessSpec& spec) : spec_(spec) {}

  double operator()(double x) const { return spec_.base + spec_.amplitude * std::sin(2.0 * M_PI * x / spec_.period); }
  double min() const { return spec_.base - spec_.amplitude; }
  double max() const { return spec_.base + spec_.amplitude; }
  double base() const { return spec_.base; }

 private:
  ThicknessSpec spec_;
};

}  // namespace gyrify
