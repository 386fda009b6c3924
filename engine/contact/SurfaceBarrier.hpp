// The contact barrier between a top-surface node p and a top-surface segment (a, b) that does
// not contain it (incremental-potential-contact style, Li et al. 2020; docs/physics.md,
// Self-contact):
//   s  = squared distance from p to the segment (closest point clamped to the segment)
//   b(s) = -(s - s_hat)^2 ln(s / s_hat)   for 0 < s < s_hat,   0 otherwise   (C2 at s_hat)
//   E  = kappa * b(s)
// b grows without bound as s -> 0, so an admissible state never has a node on the opposite wall;
// states with s <= 0 or with the node behind a nearby segment are outside the domain (energy
// +inf), which makes every line search step back before a penetration.
// Coordinates: q = (p_x, p_y, a_x, a_y, b_x, b_y) in the deformed configuration.
#pragma once

#include <array>

namespace gyrify {

using Coords6 = std::array<double, 6>;
using Hessian6 = std::array<double, 36>;

// Squared point-segment distance and its gradient and Hessian (by forward automatic
// differentiation, Sacado), on the branch (interior or end point) the closest point lies on.
struct SquaredDistance {
  double s = 0.0;
  bool interior = false;  // the closest point lies strictly inside the segment
  Coords6 grad{};
  Hessian6 hess{};
};
SquaredDistance point_segment_squared_distance(const Coords6& q, bool want_hessian);

// Signed side of p with respect to the directed segment a -> b: > 0 when p lies to the left
// (the outward side of the top surface, which runs in +x with the gray matter below it).
double side_of_segment(const Coords6& q);

struct Barrier {
  double kappa = 0.0;
  double s_hat = 0.0;
  double value(double s) const;   // b(s) (without kappa)
  double first(double s) const;   // b'(s)
  double second(double s) const;  // b''(s)
};

}  // namespace gyrify
