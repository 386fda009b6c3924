// The plate stability model (docs/physics.md, The analytic model, engine/plate/PlateStability.hpp): the
// homogeneous threshold against its closed form, the Hessian's symmetry and its quadratic form
// against the energy by direct quadrature in x for random smooth deflections, convergence in the
// truncation, and the localisation of the critical mode at the rigidity minimum.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "engine/plate/PlateStability.hpp"

using namespace gyrify;

namespace {

constexpr double kPi = 3.14159265358979323846;

// E(h) by the trapezoidal rule on P points (exact for trigonometric polynomials of degree < P),
// with h, h', h'' and |d|h evaluated pointwise from the coefficients.
double energy_by_quadrature(const PlateModel& m, const std::vector<double>& c, int P) {
  double E = 0.0;
  for (int p = 0; p < P; ++p) {
    const double x = m.length * p / P;
    double h = 0, h1 = 0, h2 = 0, dh = 0;
    for (int n = 1; n <= m.modes; ++n) {
      const double k = 2.0 * kPi * n / m.length, a = c[2 * (n - 1)], b = c[2 * (n - 1) + 1];
      const double co = std::cos(k * x), si = std::sin(k * x);
      h += a * co + b * si;
      h1 += k * (-a * si + b * co);
      h2 += -k * k * (a * co + b * si);
      dh += k * (a * co + b * si);  // |d| h
    }
    const double kappa = m.kappa0 + m.kappa1 * std::sin(2.0 * kPi * x / m.length);
    E += 0.5 * (kappa * h2 * h2 + m.gamma * h1 * h1 + m.E_hat * h * dh);
  }
  return E * m.length / P;
}

double quadratic_form(const PlateModel& m, const std::vector<double>& c) {
  const std::vector<double> H = plate_hessian(m);
  const std::size_t n = c.size();
  double q = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) q += c[i] * H[j * n + i] * c[j];
  return 0.5 * q;
}

// The critical eigenvalue is exactly double (docs/plate_stability.md): among the deflections of
// the critical pair (coefficients c0, c1), the largest fraction of int h^2 that lies within a
// quarter period centred on the rigidity minimum x = 3L/4 (a 2 x 2 generalised eigenproblem).
double fraction_near_minimum(const PlateModel& m, const std::vector<double>& c0, const std::vector<double>& c1) {
  const int P = 4000;
  std::vector<double> x(P);
  for (int p = 0; p < P; ++p) x[p] = m.length * (p + 0.5) / P;
  const std::vector<double> h0 = plate_profile(m, c0, x), h1 = plate_profile(m, c1, x);
  double A[2][2] = {{0, 0}, {0, 0}}, B[2][2] = {{0, 0}, {0, 0}};
  for (int p = 0; p < P; ++p) {
    const double h[2] = {h0[p], h1[p]};
    const bool near = std::abs(x[p] - 0.75 * m.length) < 0.125 * m.length;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        B[i][j] += h[i] * h[j];
        if (near) A[i][j] += h[i] * h[j];
      }
  }
  // Largest root of det(A - f B) = 0.
  const double a = B[0][0] * B[1][1] - B[0][1] * B[1][0];
  const double b = -(A[0][0] * B[1][1] + A[1][1] * B[0][0] - A[0][1] * B[1][0] - A[1][0] * B[0][1]);
  const double c = A[0][0] * A[1][1] - A[0][1] * A[1][0];
  return (-b + std::sqrt(std::max(0.0, b * b - 4 * a * c))) / (2 * a);
}

}  // namespace

TEST(PlateStability, HomogeneousThresholdIsTheClosedForm) {
  for (double E_hat : {2000.0, 50.0, 1.0e5}) {
    PlateModel m;
    m.E_hat = E_hat;
    m.modes = 48;
    const double closed = homogeneous_threshold(m);
    EXPECT_NEAR(buckling_threshold(m, 1e-13), closed, 1e-10 * std::abs(closed)) << "E_hat " << E_hat;
  }
  // E_hat = 2000: k_n = 2 pi n; n = 2 gives the largest -(k^2 + 2000 / k).
  PlateModel m;
  const double k = 4.0 * kPi;
  EXPECT_NEAR(homogeneous_threshold(m), -(k * k + 2000.0 / k), 1e-12);
}

TEST(PlateStability, HessianIsSymmetricAndDiagonalWhenHomogeneous) {
  PlateModel m;
  m.modes = 20;
  m.kappa1 = 0.6;
  m.gamma = -150.0;
  const std::vector<double> H = plate_hessian(m);
  const std::size_t n = 40;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) EXPECT_EQ(H[j * n + i], H[i * n + j]);
  m.kappa1 = 0.0;
  const std::vector<double> D = plate_hessian(m);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (i != j) {
        EXPECT_EQ(D[j * n + i], 0.0);
      }
}

TEST(PlateStability, QuadraticFormIsTheEnergyByQuadrature) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (double ratio : {0.0, 0.3, 0.9}) {
    PlateModel m;
    m.modes = 24;
    m.kappa1 = ratio;
    m.gamma = -200.0;
    m.length = 1.7;
    std::vector<double> c(48);
    for (int n = 1; n <= m.modes; ++n)  // smooth: coefficients decay like n^-2
      for (int s = 0; s < 2; ++s) c[2 * (n - 1) + s] = normal(rng) / (n * n);
    const double q = quadratic_form(m, c), e = energy_by_quadrature(m, c, 256);
    EXPECT_NEAR(q, e, 1e-10 * std::abs(e)) << "kappa1 / kappa0 = " << ratio;
  }
}

TEST(PlateStability, ThresholdConvergesInTheTruncation) {
  // The strongest modulation converges slowest (the critical mode is the most localised).
  PlateModel m;
  m.kappa1 = 0.9;
  std::vector<double> g;
  for (int n : {8, 16, 32, 64, 128}) {
    m.modes = n;
    g.push_back(buckling_threshold(m, 1e-13));
  }
  for (std::size_t i = 2; i < g.size(); ++i)
    EXPECT_LE(std::abs(g[i] - g[i - 1]), std::abs(g[i - 1] - g[i - 2]) + 1e-12 * std::abs(g[i]));
  EXPECT_NEAR(g[3], g[4], 1e-10 * std::abs(g[4]));          // N = 64 (the default) is converged
  EXPECT_GT(std::abs(g[0] - g[4]), 1e-6 * std::abs(g[4]));  // and N = 8 is not
}

TEST(PlateStability, CriticalModeLocalisesAtTheRigidityMinimum) {
  double previous = 0.0;
  for (double ratio : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    PlateModel m;
    m.kappa1 = ratio;
    m.gamma = buckling_threshold(m, 1e-12);
    const PlateModes critical = lowest_plate_modes(m, 3);
    // The critical eigenvalue is zero and double; the next is far above.
    EXPECT_NEAR(critical.eigenvalues[0], 0.0, 1e-6 * std::abs(m.gamma));
    EXPECT_NEAR(critical.eigenvalues[1], 0.0, 1e-6 * std::abs(m.gamma));
    EXPECT_GT(critical.eigenvalues[2], 100.0);
    const std::size_t n = critical.coefficients.size() / 3;
    const std::vector<double> c0(critical.coefficients.begin(), critical.coefficients.begin() + n),
        c1(critical.coefficients.begin() + n, critical.coefficients.begin() + 2 * n);
    const double f = fraction_near_minimum(m, c0, c1);
    std::printf("kappa1/kappa0 = %.1f: gamma_c = %.6f, fraction of h^2 near the minimum %.4f\n", ratio, m.gamma, f);
    EXPECT_GT(f, previous) << "kappa1 / kappa0 = " << ratio;
    previous = f;
  }
  EXPECT_GT(previous, 0.5);  // at 0.9 most of the mode sits in a quarter of the period
}
