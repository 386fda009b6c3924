#include "engine/plate/BandedCholesky.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace gyrify {

SymmetricBand::SymmetricBand(int order, int half_bandwidth)
    : n(order), kd(half_bandwidth), ab(std::size_t(order) * std::size_t(half_bandwidth + 1), 0.0) {
  if (order < 1 || half_bandwidth < 0) throw std::invalid_argument("SymmetricBand: need n >= 1 and kd >= 0");
}

double& SymmetricBand::at(int i, int j) {
  if (i < j) std::swap(i, j);
  return ab[std::size_t(j) * std::size_t(kd + 1) + std::size_t(i - j)];
}

double SymmetricBand::at(int i, int j) const { return const_cast<SymmetricBand&>(*this).at(i, j); }

bool cholesky(SymmetricBand& a) {
  for (int j = 0; j < a.n; ++j) {
    double pivot = a.at(j, j);
    for (int k = std::max(0, j - a.kd); k < j; ++k) pivot -= a.at(j, k) * a.at(j, k);
    if (!(pivot > 0.0)) return false;
    const double d = std::sqrt(pivot);
    a.at(j, j) = d;
    for (int i = j + 1; i <= std::min(a.n - 1, j + a.kd); ++i) {
      double v = a.at(i, j);
      for (int k = std::max(0, i - a.kd); k < j; ++k) v -= a.at(i, k) * a.at(j, k);
      a.at(i, j) = v / d;
    }
  }
  return true;
}

void cholesky_solve(const SymmetricBand& l, std::vector<double>& b) {
  if (b.size() != std::size_t(l.n)) throw std::invalid_argument("cholesky_solve: right-hand side of the wrong size");
  for (int i = 0; i < l.n; ++i) {  // L y = b
    for (int k = std::max(0, i - l.kd); k < i; ++k) b[i] -= l.at(i, k) * b[k];
    b[i] /= l.at(i, i);
  }
  for (int i = l.n - 1; i >= 0; --i) {  // L^T x = y
    for (int k = i + 1; k <= std::min(l.n - 1, i + l.kd); ++k) b[i] -= l.at(k, i) * b[k];
    b[i] /= l.at(i, i);
  }
}

std::vector<double> multiply(const SymmetricBand& a, const std::vector<double>& x) {
  if (x.size() != std::size_t(a.n)) throw std::invalid_argument("multiply: vector of the wrong size");
  std::vector<double> y(x.size(), 0.0);
  for (int i = 0; i < a.n; ++i)
    for (int j = std::max(0, i - a.kd); j <= std::min(a.n - 1, i + a.kd); ++j) y[i] += a.at(i, j) * x[j];
  return y;
}

}  // namespace gyrify
