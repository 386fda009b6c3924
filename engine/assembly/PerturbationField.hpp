// The perturbation's vertical nodal forces (docs/physics.md, Loading and boundary conditions), of
// one of two kinds (effects.noise.kind):
//   nodal:        f_y(n) = A_n xi_n E_GM / T0,  xi_n uniform in [-a, a), A_n the node's lumped
//                 gray area: the study's field, drawn per node, so a finer mesh is a rougher field.
//   band_limited: f_y(n) = integral over the gray matter of N_n(X) q(X_x) dA, with the force
//                 density (per reference area)
//                   q(x) = a E_GM / (sqrt(3) T0) sqrt(2 / M) sum_{m=1}^{M} cos(2 pi m x / L_b + phi_m),
//                 phi_m uniform in [0, 2 pi), M = band_modes(scene): the same physical field on
//                 every mesh, so its work on a displacement converges under refinement.
// Both have the same root-mean-square force density, a E_GM / (sqrt(3) T0). The random numbers come
// from a counter-based generator keyed by (seed, node id or mode m, stream), stream = the growth
// step with redraw_each_step and 0 otherwise: the same forces on any number of ranks.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/dofs/DofMap.hpp"

namespace gyrify {

// M: the modes with wavelength L_b / m at least min_wavelength x (T0 - A), the thinnest cortex.
int band_modes(const Scene& scene);

// q(x) of the band-limited kind at growth step `step` [force per reference area].
double band_limited_density(const Scene& scene, double x, int step);

struct NodalForce {
  std::int64_t node = 0;  // global mesh node id
  int lid_y = 0;          // owned-map LID of the node's y DOF
  double f_y = 0.0;       // the force on it
};

// The forces on the owned gray nodes at growth step `step`, of the scene's kind.
std::vector<NodalForce> perturbation_forces(const DofMap& dofs, const Scene& scene, int step);

}  // namespace gyrify
