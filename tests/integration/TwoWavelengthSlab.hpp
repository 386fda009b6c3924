// The homogeneous T = 0.25 slab two film-on-substrate wavelengths wide (3 cm ~ 2 x 5.96 T, 24
// columns, 4 gray cells), contact off: the small slab of the bifurcation and stop-request tests.
#pragma once

#include "engine/scene/Scene.hpp"

namespace gyrify_test {

inline gyrify::Scene two_wavelength_slab() {
  gyrify::Scene s;
  s.geometry.width = 3.0;
  s.geometry.height = 3.0;
  s.geometry.thickness = {0.25, 0.0, 3.0};
  s.mesh.cells_x = 24;
  s.mesh.gray_cells = 4;
  s.effects.contact.enabled = false;
  return s;
}

}  // namespace gyrify_test
