// A small two-layer slab and smooth states on it, for the tests of the assembly and of the model
// evaluator (12 x 3 + white cells; both layers; the same on any number of ranks).
#pragma once

#include <cmath>

#include <Tpetra_Map.hpp>
#include <Tpetra_Vector.hpp>

#include "engine/dofs/DofMap.hpp"

namespace gyrify::small_slab {

inline Scene small_scene(bool noise) {
  Scene s;
  s.geometry.width = 2.0;
  s.geometry.height = 1.0;
  s.geometry.thickness = {0.2, 0.08, 1.0};
  s.mesh.cells_x = 12;
  s.mesh.gray_cells = 3;
  s.effects.noise.enabled = noise;
  s.effects.contact.enabled = false;  // tests/unit/test_contact.cpp covers contact
  return s;
}

// A smooth random-ish displacement, the same on any number of ranks (a function of position).
inline void smooth_state(const DofMap& dofs, Vector& u, double scale, int seed) {
  const Map& map = *u.getMap();
  for (LO k = 0; k < LO(map.getNodeNumElements()); ++k) {
    const GO g = map.getGlobalElement(k);
    const auto p = dofs.mesh().node_position(g / 2 + dofs.mesh().node_columns());
    const double x = 2.0 * M_PI * p[0] / dofs.mesh().width();
    const double v = g % 2 == 0 ? std::sin(x + seed) * p[1] : std::cos(2 * x + 0.3 * seed) * p[1] * p[1];
    u.replaceLocalValue(k, scale * v);
  }
}

}  // namespace gyrify::small_slab
