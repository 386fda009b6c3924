#include "engine/plate/BilayerStability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "engine/plate/BilayerOperator.hpp"

namespace gyrify {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kThetaTolerance = 1e-10;

bool positive_definite(SymmetricBand K) { return cholesky(K); }

// K - sigma M.
SymmetricBand shifted(SymmetricBand K, const std::vector<double>& M, double sigma) {
  for (int i = 0; i < K.n; ++i) K.at(i, i) -= sigma * M[i];
  return K;
}

double dot(const std::vector<double>& a, const std::vector<double>& b, const std::vector<double>* w = nullptr) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i] * (w ? (*w)[i] : 1.0);
  return s;
}

// Golden section for the minimum of f over [a, b] to a width `tol`.
template <class F>
double golden_minimum(F f, double a, double b, double tol) {
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - r * (b - a), d = a + r * (b - a), fc = f(c), fd = f(d);
  while (b - a > tol) {
    if (fc < fd) {
      b = d, d = c, fd = fc, c = b - r * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd, d = a + r * (b - a), fd = f(d);
    }
  }
  return 0.5 * (a + b);
}

// The largest sigma (to a relative 1e-9 of `scale`) with K - sigma M positive definite.
double definite_shift(const SymmetricBand& K, const std::vector<double>& M, double scale) {
  double lo = 0.0;
  for (int i = 0; !positive_definite(shifted(K, M, lo)); ++i) {
    if (i > 200) throw std::runtime_error("bilayer: no shift makes the stiffness positive definite");
    lo = lo == 0.0 ? -scale : 2.0 * lo;
  }
  const std::vector<double> ones(M.size(), 1.0);
  double hi = dot(ones, multiply(K, ones)) / dot(ones, ones, &M);  // a Rayleigh quotient >= lambda_min
  while (hi - lo > 1e-9 * scale) {
    const double mid = 0.5 * (lo + hi);
    (positive_definite(shifted(K, M, mid)) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

void validate(const BilayerModel& m) {
  const auto layer_ok = [](const BilayerLayer& l) { return l.E > 0.0 && l.nu > -1.0 && l.nu < 0.5; };
  if (!(m.width > 0.0) || !(m.height > 0.0) || !(m.thickness > 0.0 && m.thickness < m.height))
    throw std::invalid_argument("bilayer model: need L_b > 0, H > 0 and 0 < T < H");
  if (!layer_ok(m.gray) || !layer_ok(m.white))
    throw std::invalid_argument("bilayer model: need E > 0 and -1 < nu < 1/2 in both layers");
  const BilayerDiscretisation& d = m.mesh;
  if (d.degree < 1 || d.degree > 16 || d.gray_elements < 1 || d.subdivisions < 1 || !(d.white_grading >= 1.0))
    throw std::invalid_argument(
        "bilayer model: need degree in [1, 16], gray_elements >= 1, subdivisions >= 1, white_grading >= 1");
}

double shear_modulus(const BilayerLayer& l) { return l.E / (2.0 * (1.0 + l.nu)); }
double lame_lambda(const BilayerLayer& l) { return l.E * l.nu / ((1.0 + l.nu) * (1.0 - 2.0 * l.nu)); }

double prebuckled_stretch(const BilayerLayer& gray, double theta) {
  if (!(theta > 0.0)) throw std::invalid_argument("prebuckled_stretch: need theta > 0");
  const double mu = shear_modulus(gray), lambda = lame_lambda(gray);
  double s = 1.0;  // f(s) = mu (s^2 - 1) + lambda ln(s / theta) rises with s: one root
  for (int it = 0; it < 100; ++it) {
    const double ds = (mu * (s * s - 1.0) + lambda * std::log(s / theta)) / (2.0 * mu * s + lambda / s);
    s = std::max(0.5 * s, s - ds);
    if (std::abs(ds) < 1e-15 * s) break;
  }
  return s;
}

double bilayer_theta_b(const BilayerModel& m, double k) {
  if (!(k > 0.0)) throw std::invalid_argument("bilayer theta_b: need k > 0");
  const BilayerOperator op(m);
  if (!positive_definite(op.stiffness(k, 1.0)))
    throw std::runtime_error("bilayer theta_b: the stiffness of the ungrown slab is not positive definite");
  double lo = 1.0, step = 1e-3;
  while (positive_definite(op.stiffness(k, lo + step))) {
    lo += step;
    step *= 2.0;
    if (lo >= kMaxBilayerGrowth) return std::numeric_limits<double>::infinity();
  }
  double hi = lo + step;
  while (hi - lo > kThetaTolerance) {
    const double mid = 0.5 * (lo + hi);
    (positive_definite(op.stiffness(k, mid)) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double CriticalWave::wavelength() const { return 2.0 * kPi / k; }

CriticalWave bilayer_critical_wave(const BilayerModel& m) {
  const int points = 49;
  const double q0 = std::log(0.02), q1 = std::log(20.0);
  auto theta_at = [&](double log_kT) { return bilayer_theta_b(m, std::exp(log_kT) / m.thickness); };
  int best = 0;
  double best_theta = std::numeric_limits<double>::infinity();
  for (int i = 0; i < points; ++i) {
    const double t = theta_at(q0 + (q1 - q0) * i / (points - 1));
    if (t < best_theta) best = i, best_theta = t;
  }
  if (!std::isfinite(best_theta)) throw std::runtime_error("bilayer: no wavenumber is unstable below theta = 10");
  const double dq = (q1 - q0) / (points - 1);
  const double q = golden_minimum(theta_at, q0 + dq * (best - 1), q0 + dq * (best + 1), 1e-7);
  CriticalWave c;
  c.k = std::exp(q) / m.thickness;
  c.theta_b = bilayer_theta_b(m, c.k);
  return c;
}

std::vector<AdmittedMode> bilayer_admitted_modes(const BilayerModel& m, const CriticalWave& critical, int count) {
  if (count < 1) throw std::invalid_argument("bilayer admitted modes: need count >= 1");
  const double n_c = critical.k * m.width / (2.0 * kPi);
  std::vector<AdmittedMode> modes;
  for (int n = std::max(1, int(std::floor(n_c)) - count + 1); n <= int(std::ceil(n_c)) + count - 1; ++n) {
    const double k = 2.0 * kPi * n / m.width;
    modes.push_back({n, k, m.width / n, bilayer_theta_b(m, k)});
  }
  std::sort(modes.begin(), modes.end(), [](const AdmittedMode& a, const AdmittedMode& b) {
    return a.theta_b < b.theta_b || (a.theta_b == b.theta_b && a.n < b.n);
  });
  modes.resize(std::min(modes.size(), std::size_t(count)));
  return modes;
}

BilayerMode bilayer_lowest_mode(const BilayerModel& m, double k, double theta) {
  const BilayerOperator op(m);
  const SymmetricBand K = op.stiffness(k, theta);
  const std::vector<double>& M = op.mass();
  const double scale = m.gray.E / (m.thickness * m.thickness);
  SymmetricBand L = shifted(K, M, definite_shift(K, M, scale));
  cholesky(L);
  std::vector<double> x(M.size(), 1.0);
  double rayleigh = 0.0;
  for (int it = 0; it < 50; ++it) {  // inverse iteration: x <- (K - sigma M)^-1 M x
    for (std::size_t i = 0; i < x.size(); ++i) x[i] *= M[i];
    cholesky_solve(L, x);
    const double norm = std::sqrt(dot(x, x, &M));
    for (double& v : x) v /= norm;
    const double next = dot(x, multiply(K, x));
    if (it > 2 && std::abs(next - rayleigh) <= 1e-14 * scale) break;
    rayleigh = next;
  }
  BilayerMode mode{k, theta, dot(x, multiply(K, x)), op.node_y(), {0.0}, {0.0}};
  for (std::size_t i = 0; i + 1 < x.size(); i += 2) mode.U.push_back(x[i]), mode.V.push_back(x[i + 1]);
  double peak = 0.0;
  for (std::size_t i = 0; i < mode.U.size(); ++i) peak = std::max({peak, std::abs(mode.U[i]), std::abs(mode.V[i])});
  const double top = std::abs(mode.V.back()) >= std::abs(mode.U.back()) ? mode.V.back() : mode.U.back();
  const double sign = top < 0.0 ? -1.0 : 1.0;
  for (std::size_t i = 0; i < mode.U.size(); ++i) mode.U[i] *= sign / peak, mode.V[i] *= sign / peak;
  return mode;
}

FilmOnSubstrate film_on_substrate(const BilayerModel& m, bool bonded) {
  const double Ef = m.gray.E / (1.0 - m.gray.nu * m.gray.nu);
  const double nu = m.white.nu;
  const double Es = m.white.E / (1.0 - nu * nu) * (bonded ? 4.0 * (1.0 - nu) * (1.0 - nu) / (3.0 - 4.0 * nu) : 1.0);
  return {0.25 * std::pow(3.0 * Es / Ef, 2.0 / 3.0), 2.0 * kPi * m.thickness * std::cbrt(Ef / (3.0 * Es))};
}

double study_wavelength_estimate(const BilayerModel& m) {
  return kPi * m.thickness * std::cbrt(2.0 * m.gray.E / ((1.0 - m.gray.nu * m.gray.nu) * m.white.E));
}

}  // namespace gyrify
