#include "engine/plate/PlateStability.hpp"

#include <cmath>
#include <stdexcept>

#include <Teuchos_LAPACK.hpp>

namespace gyrify {

namespace {

constexpr double kPi = 3.14159265358979323846;

double wavenumber(const PlateModel& m, int n) { return 2.0 * kPi * n / m.length; }

void validate(const PlateModel& m) {
  if (!(m.length > 0.0) || !(m.kappa0 > 0.0) || !(std::abs(m.kappa1) < m.kappa0) || !(m.E_hat >= 0.0) || m.modes < 1)
    throw std::invalid_argument(
        "plate model: need L > 0, kappa0 > 0, |kappa1| < kappa0 (kappa > 0), E_hat >= 0, modes >= 1");
}

// All eigenvalues (ascending) and, if asked, eigenvectors (column-major) of a symmetric matrix.
std::vector<double> symmetric_eigen(std::vector<double> a, int n, bool vectors, std::vector<double>* out) {
  std::vector<double> w(std::size_t(n), 0.0), work(std::size_t(std::max(1, 8 * n)));
  int info = 0;
  Teuchos::LAPACK<int, double>().SYEV(vectors ? 'V' : 'N', 'U', n, a.data(), n, w.data(), work.data(), int(work.size()),
                                      &info);
  if (info != 0) throw std::runtime_error("plate model: LAPACK dsyev failed (info " + std::to_string(info) + ")");
  if (out) *out = std::move(a);
  return w;
}

double lowest_eigenvalue(const PlateModel& m) {
  return symmetric_eigen(plate_hessian(m), 2 * m.modes, false, nullptr).front();
}

}  // namespace

std::vector<double> plate_hessian(const PlateModel& m) {
  validate(m);
  const int n = 2 * m.modes;
  std::vector<double> H(std::size_t(n) * n, 0.0);
  auto at = [&](int row, int col) -> double& { return H[std::size_t(col) * n + row]; };
  const double L = m.length;
  for (int i = 1; i <= m.modes; ++i) {
    const double k = wavenumber(m, i);
    const double diag = 0.5 * L * (m.kappa0 * k * k * k * k + m.gamma * k * k + m.E_hat * k);
    at(2 * (i - 1), 2 * (i - 1)) = diag;          // a_i
    at(2 * (i - 1) + 1, 2 * (i - 1) + 1) = diag;  // b_i
  }
  // int_0^L sin(k_1 x) cos(k_m x) sin(k_n x) dx = (L/4) (delta(n, m+1) - delta(m, n+1)).
  for (int mi = 1; mi <= m.modes; ++mi)
    for (int ni : {mi - 1, mi + 1}) {
      if (ni < 1 || ni > m.modes) continue;
      const double km = wavenumber(m, mi), kn = wavenumber(m, ni);
      const double sign = ni == mi + 1 ? 1.0 : -1.0;
      const double v = m.kappa1 * km * km * kn * kn * 0.25 * L * sign;
      at(2 * (mi - 1), 2 * (ni - 1) + 1) = v;  // a_m, b_n
      at(2 * (ni - 1) + 1, 2 * (mi - 1)) = v;
    }
  return H;
}

PlateModes lowest_plate_modes(const PlateModel& m, int count) {
  const int n = 2 * m.modes;
  if (count < 1 || count > n) throw std::invalid_argument("lowest_plate_modes: count must be in [1, 2N]");
  std::vector<double> vectors;
  const std::vector<double> w = symmetric_eigen(plate_hessian(m), n, true, &vectors);
  PlateModes out;
  out.eigenvalues.assign(w.begin(), w.begin() + count);
  out.coefficients.assign(vectors.begin(), vectors.begin() + std::size_t(count) * n);
  return out;
}

std::vector<double> plate_profile(const PlateModel& m, const std::vector<double>& c, const std::vector<double>& x) {
  if (c.size() != std::size_t(2 * m.modes)) throw std::invalid_argument("plate_profile: need 2N coefficients");
  std::vector<double> h(x.size(), 0.0);
  for (std::size_t p = 0; p < x.size(); ++p)
    for (int i = 1; i <= m.modes; ++i) {
      const double kx = wavenumber(m, i) * x[p];
      h[p] += c[2 * (i - 1)] * std::cos(kx) + c[2 * (i - 1) + 1] * std::sin(kx);
    }
  return h;
}

double buckling_threshold(PlateModel m, double rel_tol) {
  validate(m);
  // At gamma = 0 every term is positive definite (kappa > 0, E_hat >= 0): stable. Going down in
  // gamma the lowest eigenvalue falls (d/dgamma H = diag(L k^2 / 2) > 0); bracket its zero.
  double hi = 0.0, lo = -1.0;
  m.gamma = hi;
  if (!(lowest_eigenvalue(m) > 0.0)) throw std::runtime_error("plate model: not stable at gamma = 0");
  for (;;) {
    m.gamma = lo;
    if (lowest_eigenvalue(m) <= 0.0) break;
    hi = lo;
    lo *= 2.0;
    if (lo < -1e300) throw std::runtime_error("plate model: no buckling threshold found");
  }
  while (hi - lo > rel_tol * std::abs(lo)) {
    const double mid = 0.5 * (lo + hi);
    m.gamma = mid;
    (lowest_eigenvalue(m) > 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

double homogeneous_threshold(const PlateModel& m) {
  validate(m);
  double best = -1e300;
  for (int i = 1; i <= m.modes; ++i) {
    const double k = wavenumber(m, i);
    best = std::max(best, -(m.kappa0 * k * k + m.E_hat / k));
  }
  return best;
}

}  // namespace gyrify
