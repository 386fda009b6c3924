// The units of a scene's problem: the cortex's stiffness E_GM (stress) and its base thickness T0
// (length). Every tolerance, shift and load the solvers and terms derive from the scene is one of
// these multiples, written here once (docs/physics.md, Solving a growth step):
//   force      c E_GM T0       norms of the residual (plane strain: per unit depth)
//   stiffness  c E_GM / T0^2   eigenvalues of (K, M), shifts of M (M: lumped reference area)
//   load       E_GM / T0       the perturbation's force per reference area
//   pseudo_time T0^2 / E_GM    the pseudo-time step at which M / delta is the cortex's stiffness
#pragma once

#include "engine/scene/Scene.hpp"

namespace gyrify {

struct Scales {
  double stress = 1.0;  // E_GM
  double length = 1.0;  // T0

  static Scales of(const Scene& s) { return {s.materials.gray.E, s.geometry.thickness.base}; }

  double force(double c) const { return c * stress * length; }
  double stiffness(double c) const { return c * stress / (length * length); }
  double load() const { return stress / length; }
  double pseudo_time() const { return length * length / stress; }
};

}  // namespace gyrify
