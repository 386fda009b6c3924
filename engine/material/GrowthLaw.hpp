// The interface of a growth law (docs/physics.md, Material and growth): the growth tensor F_g of
// a point, as a function of the model's growth parameter theta (p(0) of the continuation), the
// position along the slab x and the layer. F = F_e F_g; the element kernel
// (engine/assembly/QuadElement.cpp) needs F_g^-1, F_g^-1 - I (so that H_e = F_e - I is formed
// without cancellation near F_g = I) and J_g = det F_g, and nothing else of the law.
// Knows nothing of meshes, ranks or Trilinos.
#pragma once

#include <string>

#include "engine/material/Tensor2.hpp"

namespace gyrify {

enum class Layer { gray, white };

struct GrowthPoint {
  Mat2 inverse{1.0, 0.0, 0.0, 1.0};  // F_g^-1
  Mat2 inverse_minus_identity{};     // F_g^-1 - I
  double J = 1.0;                    // det F_g

  // H_e = F F_g^-1 - I = H F_g^-1 + (F_g^-1 - I) from H = F - I.
  Mat2 elastic_H(const Mat2& H) const {
    const Mat2& G = inverse;
    const Mat2& D = inverse_minus_identity;
    return {H[0] * G[0] + H[1] * G[2] + D[0], H[0] * G[1] + H[1] * G[3] + D[1], H[2] * G[0] + H[3] * G[2] + D[2],
            H[2] * G[1] + H[3] * G[3] + D[3]};
  }
};

class GrowthLaw {
 public:
  virtual ~GrowthLaw() = default;
  virtual std::string name() const = 0;
  // F_g at growth parameter theta, position x [cm] along the slab, in the layer.
  virtual GrowthPoint at(double theta, double x, Layer layer) const = 0;
  // True when F_g does not depend on x (the kernel then evaluates it once per cell).
  virtual bool uniform_along_slab() const = 0;
};

}  // namespace gyrify
