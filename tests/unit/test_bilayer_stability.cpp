// The bilayer's 1-D linear stability (engine/plate/BilayerStability.hpp, docs/bilayer_stability.md):
// the pre-buckled stretch s(theta); the banded Cholesky against LAPACK; the 1-D stiffness against
// the second difference of the 2-D energy (its own neo-Hookean energy, quadrature in x and y); the
// exact k -> 0 shear eigenvalue of a uniform layer; positive definiteness below theta_b and the
// eigenvalue crossing zero there; the order of convergence of the discretisation; and the
// film-on-substrate (Allen) limit as the stiffness ratio grows.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include <Teuchos_LAPACK.hpp>

#include "engine/plate/BandedCholesky.hpp"
#include "engine/plate/BilayerOperator.hpp"
#include "engine/plate/BilayerStability.hpp"
#include "engine/plate/LobattoBasis.hpp"

using namespace gyrify;

namespace {

constexpr double kPi = 3.14159265358979323846;

BilayerModel small_bilayer() {
  BilayerModel m;
  m.width = 2.0;
  m.height = 1.0;
  m.thickness = 0.25;
  m.mesh.degree = 3;
  m.mesh.gray_elements = 2;
  m.mesh.white_grading = 1.5;
  return m;
}

// J_g psi(F F_g^-1), plane strain, written out independently of the library.
double energy_density(const BilayerLayer& l, double g, const double F[4]) {
  const double mu = l.E / (2.0 * (1.0 + l.nu)), lambda = l.E * l.nu / ((1.0 + l.nu) * (1.0 - 2.0 * l.nu));
  const double Fe[4] = {F[0] / g, F[1], F[2] / g, F[3]};  // row-major, F_g^-1 = diag(1/g, 1)
  const double J = Fe[0] * Fe[3] - Fe[1] * Fe[2], I1 = Fe[0] * Fe[0] + Fe[1] * Fe[1] + Fe[2] * Fe[2] + Fe[3] * Fe[3];
  return g * (0.5 * mu * (I1 - 2.0 - 2.0 * std::log(J)) + 0.5 * lambda * std::log(J) * std::log(J));
}

// The body's energy per unit length of x at u = u0 + eps (U sin kx, V cos kx), U, V interpolated
// from the nodal vector v on the operator's elements (Gauss points in y, a uniform rule in x).
double energy(const BilayerModel& m, const BilayerOperator& op, double k, double theta, const std::vector<double>& v,
              double eps) {
  const int p = m.mesh.degree, elements = (int(op.node_y().size()) - 1) / p;
  const LobattoElement ref = lobatto_element(p + 2);
  const double s = prebuckled_stretch(m.gray, theta), interface = m.height - m.thickness;
  double W = 0.0;
  for (int e = 0; e < elements; ++e) {
    const std::vector<double> y(op.node_y().begin() + e * p, op.node_y().begin() + e * p + p + 1);
    const bool gray = 0.5 * (y.front() + y.back()) > interface;
    const double h = y.back() - y.front();
    for (std::size_t q = 0; q < ref.gauss_points.size(); ++q) {
      const double yq = y.front() + 0.5 * (ref.gauss_points[q] + 1.0) * h, dy = 1e-6 * h;
      auto field = [&](double at, int component) {
        const std::vector<double> phi = lagrange_values(y, at);
        double f = 0.0;
        for (int a = 0; a <= p; ++a)
          if (e * p + a > 0) f += phi[a] * v[2 * (e * p + a - 1) + component];
        return f;
      };
      const double U = field(yq, 0), V = field(yq, 1);
      const double dU = (field(yq + dy, 0) - field(yq - dy, 0)) / (2 * dy),
                   dV = (field(yq + dy, 1) - field(yq - dy, 1)) / (2 * dy);
      const int X = 16;
      for (int i = 0; i < X; ++i) {
        const double kx = 2.0 * kPi * i / X, c = std::cos(kx), sn = std::sin(kx);
        const double F[4] = {1.0 + eps * k * U * c, eps * dU * sn, -eps * k * V * sn, (gray ? s : 1.0) + eps * dV * c};
        W += energy_density(gray ? m.gray : m.white, gray ? theta : 1.0, F) * ref.gauss_weights[q] * 0.5 * h / X;
      }
    }
  }
  return W;
}

std::vector<double> dense(const SymmetricBand& K) {
  std::vector<double> A(std::size_t(K.n) * K.n, 0.0);
  for (int i = 0; i < K.n; ++i)
    for (int j = std::max(0, i - K.kd); j <= std::min(K.n - 1, i + K.kd); ++j) A[std::size_t(j) * K.n + i] = K.at(i, j);
  return A;
}

// The eigenvalues of K v = lambda M v (M diagonal), by LAPACK dsyev on M^-1/2 K M^-1/2.
std::vector<double> generalized_eigenvalues(const SymmetricBand& K, const std::vector<double>& M) {
  std::vector<double> A = dense(K), w(std::size_t(K.n)), work(std::size_t(8 * K.n));
  for (int i = 0; i < K.n; ++i)
    for (int j = 0; j < K.n; ++j) A[std::size_t(j) * K.n + i] /= std::sqrt(M[i] * M[j]);
  int info = 0;
  Teuchos::LAPACK<int, double>().SYEV('N', 'U', K.n, A.data(), K.n, w.data(), work.data(), int(work.size()), &info);
  EXPECT_EQ(info, 0);
  return w;
}

}  // namespace

TEST(BilayerStability, PrebuckledStretchSolvesTheFreeTop) {
  const BilayerLayer gray{3.0, 0.35};
  const double mu = shear_modulus(gray), lambda = lame_lambda(gray);
  EXPECT_NEAR(mu, 3.0 / 2.7, 1e-15);
  EXPECT_NEAR(lambda, 3.0 * 0.35 / (1.35 * 0.3), 1e-14);
  EXPECT_EQ(prebuckled_stretch(gray, 1.0), 1.0);
  for (double theta : {0.8, 1.1, 1.3355, 2.5, 10.0}) {
    const double s = prebuckled_stretch(gray, theta);
    EXPECT_NEAR(mu * (s * s - 1.0) + lambda * std::log(s / theta), 0.0, 1e-14) << theta;
    EXPECT_GT(s, 1.0 - (theta < 1.0)) << theta;  // a growing layer thickens
  }
  // Linearised: 2 mu (s - 1) + lambda ((s - 1) - (theta - 1)) = 0.
  const double h = 1e-5;
  const double slope = (prebuckled_stretch(gray, 1.0 + h) - prebuckled_stretch(gray, 1.0 - h)) / (2 * h);
  EXPECT_NEAR(slope, lambda / (2.0 * mu + lambda), 1e-9);
  EXPECT_EQ(prebuckled_stretch({1.0, 0.0}, 1.7), 1.0);  // lambda = 0: no Poisson thickening
}

TEST(BilayerStability, BandedCholeskyAgreesWithLapack) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  const int n = 40, kd = 5;
  SymmetricBand A(n, kd);
  for (int j = 0; j < n; ++j)
    for (int i = j; i <= std::min(n - 1, j + kd); ++i) A.at(i, j) = i == j ? 2.0 * kd + 1.0 + r(rng) : r(rng);
  std::vector<double> b(n), full = dense(A);
  for (double& v : b) v = r(rng);
  std::vector<double> x = b;
  SymmetricBand L = A;
  ASSERT_TRUE(cholesky(L));
  cholesky_solve(L, x);
  int info = 0;
  Teuchos::LAPACK<int, double> lapack;
  lapack.POTRF('L', n, full.data(), n, &info);
  ASSERT_EQ(info, 0);
  std::vector<double> y = b;
  lapack.POTRS('L', n, 1, full.data(), n, y.data(), n, &info);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(x[i], y[i], 1e-13);
  const std::vector<double> Ax = multiply(A, x);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(Ax[i], b[i], 1e-13);
  A.at(7, 7) = -1.0;  // no longer positive definite
  EXPECT_FALSE(cholesky(A));
}

TEST(BilayerStability, StiffnessIsTheSecondVariationOfTheEnergy) {
  const BilayerModel m = small_bilayer();
  const BilayerOperator op(m);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  for (const auto& [k, theta] : std::vector<std::pair<double, double>>{{3.0, 1.0}, {3.0, 1.2}, {11.0, 1.4}}) {
    std::vector<double> v(std::size_t(op.unknowns()));
    for (double& x : v) x = r(rng);
    const SymmetricBand K = op.stiffness(k, theta);
    double q = 0.0;
    const std::vector<double> Kv = multiply(K, v);
    for (std::size_t i = 0; i < v.size(); ++i) q += v[i] * Kv[i];
    const double eps = 1e-4;
    const double W0 = energy(m, op, k, theta, v, 0.0);
    const double second = (energy(m, op, k, theta, v, eps) - 2.0 * W0 + energy(m, op, k, theta, v, -eps)) / (eps * eps);
    EXPECT_NEAR(second, 0.5 * q, 1e-5 * q) << "k = " << k << ", theta = " << theta;
  }
}

// One material, theta = 1, k -> 0: U decouples, -mu U'' = lambda U with U(0) = 0, U'(H) = 0, whose
// lowest eigenvalue is mu (pi / 2H)^2 (the next, (2 mu + lambda)(pi / 2H)^2, belongs to V).
TEST(BilayerStability, LongWaveEigenvalueOfAUniformLayerIsExact) {
  BilayerModel m = small_bilayer();
  m.gray = m.white = {2.0, 0.3};
  m.height = 3.0;
  m.mesh.degree = 6;
  const BilayerMode mode = bilayer_lowest_mode(m, 1e-7, 1.0);
  const double exact = shear_modulus(m.white) * std::pow(kPi / (2.0 * m.height), 2);
  EXPECT_NEAR(mode.eigenvalue, exact, 1e-9 * exact);
  for (std::size_t i = 0; i < mode.y.size(); ++i) {  // U = sin(pi y / 2H), V = 0
    EXPECT_NEAR(mode.U[i], std::sin(kPi * mode.y[i] / (2.0 * m.height)), 1e-6);
    EXPECT_NEAR(mode.V[i], 0.0, 1e-6);
  }
}

TEST(BilayerStability, PositiveDefiniteBelowThetaB) {
  const BilayerModel m;  // the bilayer box's slab, k of its n = 4 mode
  const double k = 2.0 * kPi * 4.0 / m.width, theta_b = bilayer_theta_b(m, k);
  const BilayerOperator op(m);
  for (double theta : {1.0, 1.2, theta_b - 1e-6}) {
    const std::vector<double> w = generalized_eigenvalues(op.stiffness(k, theta), op.mass());
    EXPECT_GT(w.front(), 0.0) << theta;
    EXPECT_NEAR(bilayer_lowest_mode(m, k, theta).eigenvalue, w.front(), 1e-9 * std::abs(w.back())) << theta;
  }
  const std::vector<double> above = generalized_eigenvalues(op.stiffness(k, theta_b + 1e-6), op.mass());
  EXPECT_LT(above[0], 0.0);
  EXPECT_GT(above[1], 0.0);  // one unstable mode just above theta_b
  EXPECT_NEAR(bilayer_lowest_mode(m, k, theta_b).eigenvalue, 0.0, 1e-7);
}

// Degree 2: the error of theta_b falls like h^(2p) = h^4 (a conforming Ritz method: from above).
TEST(BilayerStability, DiscretisationConvergesAtOrderTwiceTheDegree) {
  BilayerModel m;
  const double k = 2.0 * kPi * 4.0 / m.width;
  BilayerModel fine = m;
  fine.mesh.degree = 8;
  fine.mesh.subdivisions = 2;
  const double reference = bilayer_theta_b(fine, k);
  EXPECT_NEAR(bilayer_theta_b(m, k), reference, 2e-10);  // the default discretisation
  m.mesh.degree = 2;
  std::vector<double> error;
  for (int s : {1, 2, 4}) {
    m.mesh.subdivisions = s;
    error.push_back(bilayer_theta_b(m, k) - reference);
    EXPECT_GT(error.back(), 0.0);
  }
  for (std::size_t i = 0; i + 1 < error.size(); ++i) {
    const double order = std::log2(error[i] / error[i + 1]);
    EXPECT_GT(order, 3.5) << i;
    EXPECT_LT(order, 4.6) << i;
  }
}

// E_GM / E_WM -> infinity on a deep slab: theta_b - 1 and the critical wavelength tend to the
// film-on-substrate values with the bonded substrate's modulus, the error falling like
// (E_WM / E_GM)^(1/3) (as k T does).
TEST(BilayerStability, FilmOnSubstrateLimit) {
  std::vector<double> strain_error, wavelength_error;
  for (double ratio : {1e2, 1e3, 1e4}) {
    BilayerModel m;
    m.thickness = 1.0;
    m.gray = {ratio, 0.35};
    m.white = {1.0, 0.35};
    const FilmOnSubstrate limit = film_on_substrate(m, true);
    m.height = m.width = 40.0 * limit.wavelength;
    const CriticalWave c = bilayer_critical_wave(m);
    strain_error.push_back((c.theta_b - 1.0) / limit.strain - 1.0);
    wavelength_error.push_back(c.wavelength() / limit.wavelength - 1.0);
  }
  for (std::size_t i = 0; i + 1 < strain_error.size(); ++i) {
    const double shrink = strain_error[i] / strain_error[i + 1];
    EXPECT_GT(shrink, 1.8) << i;  // 10^(1/3) = 2.15
    EXPECT_LT(shrink, 2.8) << i;
  }
  EXPECT_LT(std::abs(strain_error.back()), 0.015);
  EXPECT_LT(std::abs(wavelength_error[1]), 2e-3);
  EXPECT_LT(std::abs(wavelength_error[2]), 2e-3);
  EXPECT_GT(std::abs(wavelength_error[0]), std::abs(wavelength_error[1]));
}
