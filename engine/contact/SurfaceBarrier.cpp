#include "engine/contact/SurfaceBarrier.hpp"

#include <algorithm>
#include <cmath>

#include <Sacado_Fad_SFad.hpp>

namespace gyrify {

namespace {

// s(q) on the branch fixed by the clamped projection parameter t of the value.
template <class T>
T squared_distance(const std::array<T, 6>& q, int branch) {
  const T ex = q[4] - q[2], ey = q[5] - q[3];
  const T px = q[0] - q[2], py = q[1] - q[3];
  if (branch == 0) return px * px + py * py;  // closest to a
  if (branch == 1) {                          // closest to b
    const T bx = q[0] - q[4], by = q[1] - q[5];
    return bx * bx + by * by;
  }
  const T cross = ex * py - ey * px;  // interior: squared distance to the line
  return cross * cross / (ex * ex + ey * ey);
}

int branch_of(const Coords6& q) {
  const double ex = q[4] - q[2], ey = q[5] - q[3];
  const double t = ((q[0] - q[2]) * ex + (q[1] - q[3]) * ey) / (ex * ex + ey * ey);
  return t <= 0.0 ? 0 : (t >= 1.0 ? 1 : 2);
}

}  // namespace

SquaredDistance point_segment_squared_distance(const Coords6& q, bool want_hessian) {
  using Fad1 = Sacado::Fad::SFad<double, 6>;
  using Fad2 = Sacado::Fad::SFad<Fad1, 6>;
  const int branch = branch_of(q);
  SquaredDistance out;
  out.interior = branch == 2;
  if (!want_hessian) {
    std::array<Fad1, 6> x;
    for (int i = 0; i < 6; ++i) x[i] = Fad1(6, i, q[i]);
    const Fad1 s = squared_distance(x, branch);
    out.s = s.val();
    for (int i = 0; i < 6; ++i) out.grad[i] = s.dx(i);
    return out;
  }
  std::array<Fad2, 6> x;
  for (int i = 0; i < 6; ++i) x[i] = Fad2(6, i, Fad1(6, i, q[i]));
  const Fad2 s = squared_distance(x, branch);
  out.s = s.val().val();
  for (int i = 0; i < 6; ++i) {
    out.grad[i] = s.dx(i).val();
    for (int j = 0; j < 6; ++j) out.hess[i * 6 + j] = s.dx(i).dx(j);
  }
  return out;
}

double side_of_segment(const Coords6& q) {
  const double ex = q[4] - q[2], ey = q[5] - q[3];
  return ex * (q[1] - q[3]) - ey * (q[0] - q[2]);
}

double Barrier::value(double s) const {
  if (s >= s_hat) return 0.0;
  const double d = s - s_hat;
  return -d * d * std::log(s / s_hat);
}

double Barrier::first(double s) const {
  if (s >= s_hat) return 0.0;
  const double d = s - s_hat;
  return -2.0 * d * std::log(s / s_hat) - d * d / s;
}

double Barrier::second(double s) const {
  if (s >= s_hat) return 0.0;
  const double d = s - s_hat;
  return -2.0 * std::log(s / s_hat) - 4.0 * d / s + d * d / (s * s);
}

}  // namespace gyrify
