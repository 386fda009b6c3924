// The reference quadrilateral of each element order (mesh.order), as tables the kernel reads:
//   order 1: bilinear (Q1), 4 nodes, 2 x 2 Gauss points;
//   order 2: biquadratic (Q2), 9 nodes, 3 x 3 Gauss points.
// N_a(xi, eta) = l_a(xi) l_a(eta) with the 1-D Lagrange polynomials through the nodes' reference
// coordinates (-1, 1 for order 1; -1, 0, 1 for order 2). Node order inside a cell: the corners
// counter-clockwise from (-1, -1), then (order 2) the mid-edge nodes of the bottom, right, top and
// left edges and the centre (the order of VTK_BIQUADRATIC_QUAD and XDMF Quadrilateral_9).
// Gauss rules: the order-1 rule integrates the bilinear element's stiffness of a parallelogram
// exactly; the order-2 rule (exact to degree 5 in each direction) does the same for Q2.
#pragma once

namespace gyrify {

constexpr int kMaxCellNodes = 9;
constexpr int kMaxCellDofs = 2 * kMaxCellNodes;
constexpr int kMaxCellPoints = 9;

struct ElementShape {
  int order = 1;
  int nodes = 4;                                     // (order + 1)^2
  int points = 4;                                    // Gauss points, (order + 1)^2
  double node_xi[kMaxCellNodes][2] = {};             // reference coordinates of the nodes
  double weight[kMaxCellPoints] = {};                // Gauss weights (sum 4)
  double N[kMaxCellPoints][kMaxCellNodes] = {};      // N_a at the Gauss points
  double dN[kMaxCellPoints][kMaxCellNodes][2] = {};  // dN_a/dxi, dN_a/deta at the Gauss points
  // The lumped share of each node: the integral of N_a over the reference square / 4, so that a
  // parallelogram of area A lumps A lumped[a] on node a (1/4 each for order 1; the products of
  // Simpson's 1/6, 2/3, 1/6 for order 2, all positive).
  double lumped[kMaxCellNodes] = {};
  double centre_N[kMaxCellNodes] = {};  // at xi = eta = 0
  double centre_dN[kMaxCellNodes][2] = {};
  // Offsets of each node in the mesh's node lattice, in units of one lattice step (0..order).
  int lattice[kMaxCellNodes][2] = {};
};

// The table of mesh.order 1 or 2; throws std::invalid_argument for another order.
const ElementShape& element_shape(int order);

}  // namespace gyrify
