// The 1-D spectral element of degree p on [-1, 1]: Lagrange polynomials through the p + 1
// Gauss-Lobatto-Legendre (GLL) nodes, with their values and slopes at the p + 1 Gauss-Legendre
// points (which integrate products of two of them, degree 2p, exactly) and the GLL weights (the
// lumped mass: the quadrature at the nodes, exact to degree 2p - 1).
#pragma once

#include <vector>

namespace gyrify {

struct LobattoElement {
  int degree = 0;
  std::vector<double> nodes;          // p + 1 GLL nodes, ascending, nodes[0] = -1, nodes[p] = 1
  std::vector<double> node_weights;   // their GLL weights (sum 2)
  std::vector<double> gauss_points;   // p + 1 Gauss-Legendre points
  std::vector<double> gauss_weights;  // and weights (sum 2)
  std::vector<double> value;          // value[q (p + 1) + a] = phi_a(gauss_points[q])
  std::vector<double> slope;          // slope[q (p + 1) + a] = phi_a'(gauss_points[q]) (in the reference coordinate)
};

// Throws std::invalid_argument unless 1 <= degree <= 16.
LobattoElement lobatto_element(int degree);

// The p + 1 Lagrange polynomials through `nodes` at x.
std::vector<double> lagrange_values(const std::vector<double>& nodes, double x);

}  // namespace gyrify
