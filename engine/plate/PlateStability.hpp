// Linear stability of a thin plate of varying bending rigidity on an elastic half-space under a
// uniform surface tension (docs/physics.md, The analytic model; docs/plate_stability.md). On the period [0, L),
// deflection h(x) = sum_n a_n cos(k_n x) + b_n sin(k_n x), k_n = 2 pi n / L, n = 1 .. N (the
// mean mode dropped), the energy
//   E(h) = 1/2 int_0^L kappa(x) h''^2 dx + gamma/2 int_0^L h'^2 dx + 1/2 E_hat int_0^L h |d|h dx,
// kappa(x) = kappa0 + kappa1 sin(2 pi x / L), with |d| the Fourier multiplier |k| (so a mode
// a cos(k x) has substrate energy 1/2 E_hat |k| a^2 L / 2: "1/2 E_hat |k| |h_k|^2" with |h_k|^2
// its mean square times L). E = 1/2 c^T H c in the coefficients c = (a_1, b_1, a_2, b_2, ...):
//   H[a_m, a_m] = H[b_m, b_m] = (L/2) (kappa0 k_m^4 + gamma k_m^2 + E_hat k_m)
//   H[a_m, b_n] = H[b_n, a_m] = kappa1 k_m^2 k_n^2 (L/4) (delta(n, m+1) - delta(m, n+1))
// (kappa1 couples k_m only with k_m +- 2 pi / L; every other entry is 0). Pure C++ plus LAPACK
// (through Teuchos).
#pragma once

#include <vector>

namespace gyrify {

struct PlateModel {
  double length = 1.0;  // L
  double kappa0 = 1.0;
  double kappa1 = 0.0;    // |kappa1| < kappa0 so that kappa > 0
  double E_hat = 2000.0;  // substrate modulus (E_hat |k| per mode)
  double gamma = 0.0;     // surface tension, negative = compression
  int modes = 64;         // N: wavenumbers 2 pi n / L, n = 1 .. N (2N unknowns)
};

// The Hessian, dense, column-major, 2N x 2N, unknowns ordered a_1, b_1, a_2, b_2, ...
std::vector<double> plate_hessian(const PlateModel& m);

struct PlateModes {
  std::vector<double> eigenvalues;   // the lowest `count`, ascending
  std::vector<double> coefficients;  // their eigenvectors, 2N each (unit Euclidean norm)
};

// The lowest `count` eigenvalues and eigenvectors of plate_hessian(m) (LAPACK dsyev).
PlateModes lowest_plate_modes(const PlateModel& m, int count);

// Deflection profile of coefficient vector c at the points x.
std::vector<double> plate_profile(const PlateModel& m, const std::vector<double>& c, const std::vector<double>& x);

// gamma_c: the largest gamma at which the lowest eigenvalue of the Hessian is zero (the plate is
// stable above it), found by bracketing from gamma = 0 downwards and bisection to `rel_tol`
// relative. Throws std::invalid_argument if kappa(x) is not positive.
double buckling_threshold(PlateModel m, double rel_tol = 1e-8);

// The closed form for a homogeneous plate (kappa1 = 0): the Hessian is diagonal and mode n is
// unstable where kappa0 k^4 + gamma k^2 + E_hat k < 0, i.e. gamma < -(kappa0 k^2 + E_hat / k);
// gamma_c = max over n = 1 .. N of -(kappa0 k_n^2 + E_hat / k_n).
double homogeneous_threshold(const PlateModel& m);

}  // namespace gyrify
