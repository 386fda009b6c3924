#include "engine/plate/BilayerOperator.hpp"

#include <cmath>
#include <stdexcept>

namespace gyrify {

namespace {

// The white elements' heights from the interface down, graded by r from h0, scaled to fill `depth`.
std::vector<double> white_heights(double depth, double h0, double r) {
  const double count = r == 1.0 ? depth / h0 : std::log(1.0 + depth * (r - 1.0) / h0) / std::log(r);
  const int n = std::max(1, int(std::lround(count)));
  std::vector<double> h(static_cast<std::size_t>(n));
  double sum = 0.0;
  for (int j = 0; j < n; ++j) sum += h[j] = h0 * std::pow(r, j);
  for (double& v : h) v *= depth / sum;
  return h;
}

}  // namespace

BilayerModuli bilayer_moduli(const BilayerLayer& layer, bool gray, double theta) {
  const double mu = shear_modulus(layer), lambda = lame_lambda(layer);
  const double g = gray ? theta : 1.0;  // F_g = diag(g, 1), J_g = g
  const double a = 1.0 / g, b = gray ? prebuckled_stretch(layer, theta) : 1.0;
  const double L = std::log(a * b);  // ln J_e
  // d^2 psi / dF_e dF_e at F_e = diag(a, b): A[G] = mu G + (mu - lambda L) F^-T G^T F^-T + lambda tr(F^-1 G) F^-T.
  const double A1111 = mu + (mu + lambda - lambda * L) / (a * a);
  const double A2222 = mu + (mu + lambda - lambda * L) / (b * b);
  const double A1122 = lambda / (a * b), A1212 = mu, A2121 = mu;
  const double A1221 = (mu - lambda * L) / (a * b);
  // G = dF F_g^-1: G11 = dF11 / g, G21 = dF21 / g, G12 = dF12, G22 = dF22.
  return {g * A1111 / (g * g), g * A1122 / g, g * A2222, g * A1212, g * A2121 / (g * g), g * A1221 / g};
}

BilayerMesh bilayer_mesh(const BilayerModel& m) {
  validate(m);
  const double interface = m.height - m.thickness, h0 = m.thickness / m.mesh.gray_elements;
  const std::vector<double> white = white_heights(interface, h0, m.mesh.white_grading);
  std::vector<double> coarse{0.0};
  for (auto h = white.rbegin(); h != white.rend(); ++h) coarse.push_back(coarse.back() + *h);
  coarse.back() = interface;
  for (int i = 1; i <= m.mesh.gray_elements; ++i) coarse.push_back(interface + m.thickness * i / m.mesh.gray_elements);
  coarse.back() = m.height;
  BilayerMesh mesh;
  const int s = m.mesh.subdivisions;
  for (std::size_t e = 0; e + 1 < coarse.size(); ++e)
    for (int j = 0; j < s; ++j) mesh.edges.push_back(coarse[e] + (coarse[e + 1] - coarse[e]) * j / s);
  mesh.edges.push_back(m.height);
  mesh.first_gray = int(white.size()) * s;
  return mesh;
}

BilayerOperator::BilayerOperator(const BilayerModel& m)
    : model_(m), mesh_(bilayer_mesh(m)), element_(lobatto_element(m.mesh.degree)) {
  const int p = element_.degree, elements = int(mesh_.edges.size()) - 1;
  node_y_.assign(std::size_t(elements * p + 1), 0.0);
  mass_.assign(std::size_t(2 * elements * p), 0.0);
  for (int e = 0; e < elements; ++e) {
    const double y0 = mesh_.edges[e], h = mesh_.edges[e + 1] - y0;
    for (int a = 0; a <= p; ++a) {
      const int node = e * p + a;
      node_y_[node] = y0 + 0.5 * (element_.nodes[a] + 1.0) * h;
      if (node == 0) continue;
      mass_[2 * (node - 1)] += 0.5 * h * element_.node_weights[a];
      mass_[2 * (node - 1) + 1] += 0.5 * h * element_.node_weights[a];
    }
  }
  node_y_.back() = m.height;
}

SymmetricBand BilayerOperator::stiffness(double k, double theta) const {
  const int p = element_.degree, n = p + 1, elements = int(mesh_.edges.size()) - 1;
  SymmetricBand K(unknowns(), 2 * p + 1);
  const BilayerModuli white = bilayer_moduli(model_.white, false, theta);
  const BilayerModuli gray = bilayer_moduli(model_.gray, true, theta);
  std::vector<double> Ke(std::size_t(4 * n * n));
  for (int e = 0; e < elements; ++e) {
    const BilayerModuli& c = e >= mesh_.first_gray ? gray : white;
    const double h = mesh_.edges[e + 1] - mesh_.edges[e];
    std::fill(Ke.begin(), Ke.end(), 0.0);
    auto at = [&](int r, int col) -> double& { return Ke[std::size_t(r) * 2 * n + col]; };  // 2a = U_a, 2a+1 = V_a
    for (int q = 0; q < n; ++q) {
      const double w = element_.gauss_weights[q] * 0.5 * h;
      const double* phi = &element_.value[std::size_t(q * n)];
      const double* ref_slope = &element_.slope[std::size_t(q * n)];
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
          const double pa = phi[a], pb = phi[b], da = ref_slope[a] * 2.0 / h, db = ref_slope[b] * 2.0 / h;
          at(2 * a, 2 * b) += w * (c.c11 * k * k * pa * pb + c.c44 * da * db);
          at(2 * a + 1, 2 * b + 1) += w * (c.c22 * da * db + c.c55 * k * k * pa * pb);
          const double uv = w * k * (c.c12 * pa * db - c.c45 * da * pb);  // U_a V_b
          at(2 * a, 2 * b + 1) += uv;
          at(2 * b + 1, 2 * a) += uv;
        }
    }
    for (int r = 0; r < 2 * n; ++r)
      for (int col = 0; col <= r; ++col) {
        const int gr = 2 * (e * p + r / 2 - 1) + r % 2, gc = 2 * (e * p + col / 2 - 1) + col % 2;
        if (gr >= 0 && gc >= 0) K.at(gr, gc) += at(r, col);
      }
  }
  return K;
}

}  // namespace gyrify
