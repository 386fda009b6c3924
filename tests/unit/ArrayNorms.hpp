// Euclidean norm and norm-wise relative error of fixed-size arrays, for the finite-difference
// checks of the material and element tests.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

namespace gyrify_test {

template <std::size_t N>
double norm(const std::array<double, N>& a) {
  double s = 0.0;
  for (double v : a) s += v * v;
  return std::sqrt(s);
}

template <std::size_t N>
double rel_err(const std::array<double, N>& a, const std::array<double, N>& ref) {
  std::array<double, N> d{};
  for (std::size_t i = 0; i < N; ++i) d[i] = a[i] - ref[i];
  return norm(d) / norm(ref);
}

}  // namespace gyrify_test
