#include "engine/mesh/ColumnPositions.hpp"

#include <cmath>

#include "engine/mesh/ThicknessField.hpp"

namespace gyrify {

// With theta = 2 pi x / L_t, a = T0, b = A, c = sqrt(a^2 - b^2): for theta in [-pi, pi),
//   integral from 0 to theta of dphi / (a + b sin phi) = (2/c) [atan((a tan(theta/2) + b) / c) - atan(b / c)],
// and every period adds 2 pi / c.
double inverse_thickness_integral(const ThicknessSpec& t, double x) {
  const double a = t.base, b = t.amplitude, c = std::sqrt(a * a - b * b);
  if (b == 0.0) return x / a;
  const double k = 2.0 * M_PI / t.period, theta = k * x;
  const double periods = std::floor((theta + M_PI) / (2.0 * M_PI));
  const double r = theta - 2.0 * M_PI * periods;
  const double G = (2.0 / c) * (std::atan((a * std::tan(0.5 * r) + b) / c) - std::atan(b / c));
  return (periods * 2.0 * M_PI / c + G) / k;
}

bool follows_thickness(const Scene& scene) {
  return scene.mesh.columns == ColumnWidths::follow_thickness && scene.geometry.thickness.amplitude > 0.0;
}

double thickness_per_width(const Scene& scene, int nx) {
  const ThicknessSpec& t = scene.geometry.thickness;
  return nx * std::sqrt(t.base * t.base - t.amplitude * t.amplitude) / scene.geometry.width;
}

namespace {

// The x in [lo, hi] with F(x) = target: Newton steps (F' = 1/T > 0) kept inside a bracket that
// each step shrinks, bisection where Newton would leave it.
double solve_position(const ThicknessSpec& t, double target, double lo, double hi) {
  const ThicknessField T(t);
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < 100 && hi - lo > 1e-15 * (1.0 + std::abs(x)); ++it) {
    const double f = inverse_thickness_integral(t, x) - target;
    if (f == 0.0) return x;
    (f > 0.0 ? hi : lo) = x;
    const double next = x - f * T(x);
    if (next == x) return x;  // converged to rounding
    x = next > lo && next < hi ? next : 0.5 * (lo + hi);
  }
  return x;
}

}  // namespace

std::vector<double> column_positions(const Scene& scene, int nx) {
  const double L = scene.geometry.width;
  std::vector<double> x(std::size_t(nx) + 1);
  for (int i = 0; i <= nx; ++i) x[i] = L * i / nx;
  if (!follows_thickness(scene)) return x;
  const ThicknessSpec& t = scene.geometry.thickness;
  const double total = inverse_thickness_integral(t, L);
  for (int i = 1; i < nx; ++i) x[i] = solve_position(t, total * i / nx, x[i - 1], L);
  return x;
}

}  // namespace gyrify
