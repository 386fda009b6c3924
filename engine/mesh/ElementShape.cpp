#include "engine/mesh/ElementShape.hpp"

#include <stdexcept>
#include <string>

namespace gyrify {

namespace {

// The 1-D Lagrange polynomial of node `k` of the nodes x[0..n-1], and its derivative, at t.
double lagrange(const double* x, int n, int k, double t) {
  double v = 1.0;
  for (int m = 0; m < n; ++m)
    if (m != k) v *= (t - x[m]) / (x[k] - x[m]);
  return v;
}

double lagrange_slope(const double* x, int n, int k, double t) {
  double s = 0.0;
  for (int d = 0; d < n; ++d) {
    if (d == k) continue;
    double v = 1.0 / (x[k] - x[d]);
    for (int m = 0; m < n; ++m)
      if (m != k && m != d) v *= (t - x[m]) / (x[k] - x[m]);
    s += v;
  }
  return s;
}

constexpr double kGauss2 = 0.57735026918962576451;  // 1/sqrt(3)
constexpr double kGauss3 = 0.77459666924148337704;  // sqrt(3/5)

// Lattice offsets of the nodes: corners counter-clockwise, then mid-edges (bottom, right, top,
// left) and the centre.
constexpr int kQ1Lattice[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
constexpr int kQ2Lattice[9][2] = {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 0}, {2, 1}, {1, 2}, {0, 1}, {1, 1}};

ElementShape make_shape(int order) {
  ElementShape s;
  s.order = order;
  const int n1 = order + 1;
  s.nodes = s.points = n1 * n1;
  double nodes_1d[3], gauss[3], gauss_w[3];
  for (int k = 0; k < n1; ++k) nodes_1d[k] = -1.0 + 2.0 * k / order;
  if (order == 1) {
    gauss[0] = -kGauss2, gauss[1] = kGauss2;
    gauss_w[0] = gauss_w[1] = 1.0;
  } else {
    gauss[0] = -kGauss3, gauss[1] = 0.0, gauss[2] = kGauss3;
    gauss_w[0] = gauss_w[2] = 5.0 / 9.0, gauss_w[1] = 8.0 / 9.0;
  }
  const int(*lattice)[2] = order == 1 ? kQ1Lattice : kQ2Lattice;
  const double share_1d[3] = {order == 1 ? 0.5 : 1.0 / 6.0, order == 1 ? 0.5 : 2.0 / 3.0, 1.0 / 6.0};
  for (int a = 0; a < s.nodes; ++a) {
    for (int d = 0; d < 2; ++d) {
      s.lattice[a][d] = lattice[a][d];
      s.node_xi[a][d] = nodes_1d[lattice[a][d]];
    }
    s.lumped[a] = share_1d[lattice[a][0]] * share_1d[lattice[a][1]];
  }
  const auto fill = [&](double xi, double eta, double* N, double(*dN)[2]) {
    for (int a = 0; a < s.nodes; ++a) {
      const int i = lattice[a][0], j = lattice[a][1];
      const double lx = lagrange(nodes_1d, n1, i, xi), ly = lagrange(nodes_1d, n1, j, eta);
      N[a] = lx * ly;
      dN[a][0] = lagrange_slope(nodes_1d, n1, i, xi) * ly;
      dN[a][1] = lx * lagrange_slope(nodes_1d, n1, j, eta);
    }
  };
  for (int q = 0; q < s.points; ++q) {  // the points in the order of the nodes
    const int qx = lattice[q][0], qy = lattice[q][1];
    s.weight[q] = gauss_w[qx] * gauss_w[qy];
    fill(gauss[qx], gauss[qy], s.N[q], s.dN[q]);
  }
  fill(0.0, 0.0, s.centre_N, s.centre_dN);
  return s;
}

}  // namespace

const ElementShape& element_shape(int order) {
  static const ElementShape q1 = make_shape(1), q2 = make_shape(2);
  if (order == 1) return q1;
  if (order == 2) return q2;
  throw std::invalid_argument("element order " + std::to_string(order) + " (mesh.order is 1 or 2)");
}

}  // namespace gyrify
