// The 1-D stiffness and mass of one Fourier mode of the bilayer (docs/bilayer_stability.md,
// The second variation). For du = (U(y) sin kx, V(y) cos kx) the second variation of the energy,
// averaged over x, is (1/2) q(U, V) with
//   q = int_0^H J_g [ C11 k^2 U^2 + 2 C12 k U V' + C22 V'^2 + C44 U'^2 + C55 k^2 V^2 - 2 C45 k U' V ] dy,
// the C's the incremental moduli of the pre-buckled state (bilayer_moduli) divided by the growth
// where the growth stretches x; and the mean square of du is (1/2) int (U^2 + V^2) dy. K and M
// are these two forms on the spectral-element mesh, unknowns (U_i, V_i) at the nodes above y = 0
// (U = V = 0 there), so K v = lambda M v gives the Rayleigh quotient of the 2-D body.
#pragma once

#include <vector>

#include "engine/plate/BandedCholesky.hpp"
#include "engine/plate/BilayerStability.hpp"
#include "engine/plate/LobattoBasis.hpp"

namespace gyrify {

// J_g times the coefficients of q in one layer (C11 ... C45 above, J_g included).
struct BilayerModuli {
  double c11, c12, c22, c44, c55, c45;
};

// At growth theta: the gray matter at F_e = diag(1/theta, s(theta)), F_g = diag(theta, 1),
// J_g = theta; the white matter (gray = false) at F_e = F_g = I.
BilayerModuli bilayer_moduli(const BilayerLayer& layer, bool gray, double theta);

// Element boundaries in y, ascending from 0 to H (the gray/white interface H - T among them);
// `first_gray` is the index of the first element above the interface.
struct BilayerMesh {
  std::vector<double> edges;
  int first_gray = 0;
};
BilayerMesh bilayer_mesh(const BilayerModel& m);

class BilayerOperator {
 public:
  explicit BilayerOperator(const BilayerModel& m);

  SymmetricBand stiffness(double k, double theta) const;         // K, half bandwidth 2p + 1
  const std::vector<double>& mass() const { return mass_; }      // diagonal of M, per unknown
  const std::vector<double>& node_y() const { return node_y_; }  // every node, y = 0 first
  int unknowns() const { return int(mass_.size()); }             // 2 (nodes - 1)

 private:
  BilayerModel model_;
  BilayerMesh mesh_;
  LobattoElement element_;
  std::vector<double> node_y_, mass_;
};

}  // namespace gyrify
