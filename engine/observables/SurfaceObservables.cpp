#include "engine/observables/SurfaceObservables.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

namespace gyrify {
namespace {

constexpr double kPi = 3.14159265358979323846;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

struct P2 {
  double x, y;
};

void validate(const SurfaceGeometry& g) {
  const std::size_t n = g.X.size();
  if (!(g.width > 0.0)) throw std::invalid_argument("measure_surface: width must be > 0");
  if (n < 3) throw std::invalid_argument("measure_surface: need at least 3 top-surface nodes");
  if (g.top.size() != 2 * n) throw std::invalid_argument("measure_surface: top must hold 2 values per node of X");
  if (g.top_uy.size() != n) throw std::invalid_argument("measure_surface: top_uy must hold 1 value per node of X");
  if (g.interface.size() < 4 || g.interface.size() % 2 != 0)
    throw std::invalid_argument("measure_surface: interface must hold >= 2 nodes (x, y)");
  for (std::size_t j = 1; j < n; ++j)
    if (!(g.X[j] > g.X[j - 1])) throw std::invalid_argument("measure_surface: X must be increasing");
  if (!(g.X[n - 1] < g.X[0] + g.width))
    throw std::invalid_argument("measure_surface: X must lie within one period, X[n-1] < X[0] + width");
}

// Node i of a periodic polyline stored as (x, y) pairs; i may be -1 or n (periodic images).
P2 node(const std::vector<double>& xy, long i, double width) {
  const long n = static_cast<long>(xy.size() / 2);
  double shift = 0.0;
  while (i < 0) {
    i += n;
    shift -= width;
  }
  while (i >= n) {
    i -= n;
    shift += width;
  }
  return {xy[2 * i] + shift, xy[2 * i + 1]};
}

// Top node i and its two neighbours (periodic images at the seam).
struct Corner {
  P2 prev, at, next;
};

Corner corner(const SurfaceGeometry& g, long i) {
  return {node(g.top, i - 1, g.width), node(g.top, i, g.width), node(g.top, i + 1, g.width)};
}

double seg_len(P2 a, P2 b) { return std::hypot(b.x - a.x, b.y - a.y); }

// Squared distance from p to the segment [a, b].
double point_segment_sq(P2 p, P2 a, P2 b) {
  const double ex = b.x - a.x, ey = b.y - a.y;
  const double wx = p.x - a.x, wy = p.y - a.y;
  const double ee = ex * ex + ey * ey;
  double t = ee > 0.0 ? (wx * ex + wy * ey) / ee : 0.0;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  const double dx = wx - t * ex, dy = wy - t * ey;
  return dx * dx + dy * dy;
}

// sum v_i w_i / sum w_i; NaN when there are no nodes.
double weighted_mean(const std::vector<double>& v, const std::vector<double>& w) {
  double s = 0.0, sw = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    s += v[i] * w[i];
    sw += w[i];
  }
  return sw > 0.0 ? s / sw : kNaN;
}

}  // namespace

// Signed Menger curvature k_i = 4 Area / (|a||b||c|) of the circle through p_{i-1}, p_i, p_{i+1},
// written as 2 cross(a, b) / (|a||b||c|) with a = p_i - p_{i-1}, b = p_{i+1} - p_i,
// c = p_{i+1} - p_{i-1}. The polyline runs in +x, so a left (counter-clockwise) turn, cross > 0,
// is a valley seen from above (a local minimum of y): sulci positive, gyral crests negative.
// Accuracy: on a smooth curve the error is O(h^2) when the two chords at a node have equal length
// up to O(h^2) (true for nodes uniform in X under a smooth deformation); with chords of unequal
// length at first order it degrades to O(h) (error ~ (|b| - |a|) kappa' / 3).
std::vector<double> surface_curvature(const SurfaceGeometry& g) {
  validate(g);
  const long n = static_cast<long>(g.X.size());
  std::vector<double> k(n, 0.0);
  for (long i = 0; i < n; ++i) {
    const auto [p0, p1, p2] = corner(g, i);
    const double ax = p1.x - p0.x, ay = p1.y - p0.y, bx = p2.x - p1.x, by = p2.y - p1.y;
    const double cross = ax * by - ay * bx;
    const double den = std::hypot(ax, ay) * std::hypot(bx, by) * std::hypot(p2.x - p0.x, p2.y - p0.y);
    k[i] = den > 0.0 ? 2.0 * cross / den : 0.0;
  }
  return k;
}

std::vector<double> surface_node_weights(const SurfaceGeometry& g) {
  validate(g);
  const long n = static_cast<long>(g.X.size());
  std::vector<double> w(n, 0.0);
  for (long i = 0; i < n; ++i) {
    const auto [p0, p1, p2] = corner(g, i);
    w[i] = 0.5 * (seg_len(p0, p1) + seg_len(p1, p2));
  }
  return w;
}

// Full search over every interface segment (O(n m)), each taken at the periodic image whose
// midpoint is nearest the top point in x and at the images one period either side.
std::vector<double> surface_thickness(const SurfaceGeometry& g, const SurfaceShare& share) {
  validate(g);
  const long n = static_cast<long>(g.X.size());
  const long m = static_cast<long>(g.interface.size() / 2);
  std::vector<double> t(n, 0.0);
  for (long i = static_cast<long>(share.part); i < n; i += static_cast<long>(share.parts)) {
    const P2 p = node(g.top, i, g.width);
    double best = std::numeric_limits<double>::infinity();
    for (long j = 0; j < m; ++j) {
      const P2 a = node(g.interface, j, g.width), b = node(g.interface, j + 1, g.width);
      const double k0 = std::round((p.x - 0.5 * (a.x + b.x)) / g.width);
      for (int d = -1; d <= 1; ++d) {
        const double s = (k0 + d) * g.width;
        const double q = point_segment_sq(p, {a.x + s, a.y}, {b.x + s, b.y});
        if (q < best) best = q;
      }
    }
    t[i] = std::sqrt(best);
  }
  return t;
}

namespace {

// u_y on N uniformly spaced points X_0 + i L_b / N: the nodes themselves when they are uniform,
// otherwise the periodic piecewise-linear interpolant at N = L_b / (the smallest node spacing),
// so that the finest part of the surface is not undersampled (a DFT straight on nonuniform
// nodes aliases the short folds of the fine part into every mode).
std::vector<double> uniform_samples(const SurfaceGeometry& g) {
  const std::size_t n = g.X.size();
  double smallest = g.X[0] + g.width - g.X[n - 1];
  bool uniform = true;
  for (std::size_t j = 0; j < n; ++j) {
    const double dx = (j + 1 < n ? g.X[j + 1] : g.X[0] + g.width) - g.X[j];
    smallest = std::min(smallest, dx);
    uniform = uniform && std::abs(dx - g.width / double(n)) <= 1e-9 * g.width;
  }
  if (uniform) return g.top_uy;
  const std::size_t N = std::size_t(std::ceil(g.width / smallest - 1e-6));
  std::vector<double> u(N);
  std::size_t j = 0;
  for (std::size_t i = 0; i < N; ++i) {
    const double x = g.X[0] + g.width * double(i) / double(N);
    while (j + 1 < n && g.X[j + 1] <= x) ++j;
    const double x1 = j + 1 < n ? g.X[j + 1] : g.X[0] + g.width;
    const double u1 = g.top_uy[(j + 1) % n], t = (x - g.X[j]) / (x1 - g.X[j]);
    u[i] = g.top_uy[j] + t * (u1 - g.top_uy[j]);
  }
  return u;
}

// The spectrum of u_y along the top surface, <k> and <lambda_F>, into o (with a share: the
// modes m = part (mod parts) here, the rest summed in).
void measure_spectrum(const SurfaceGeometry& g, const SurfaceShare& share, SurfaceObservables& o) {
  const std::vector<double> u = uniform_samples(g);
  const std::size_t n = u.size();

  // Plain O(n^2) DFT, h_m = (1/n) sum_j u_j exp(-2 pi i m j / n), with exact twiddle indices
  // (m j mod n) into a table of cos/sin(2 pi r / n). The phase of X[0] does not change |h_m|.
  std::vector<double> c(n), s(n);
  for (std::size_t r = 0; r < n; ++r) {
    c[r] = std::cos(2.0 * kPi * static_cast<double>(r) / static_cast<double>(n));
    s[r] = std::sin(2.0 * kPi * static_cast<double>(r) / static_cast<double>(n));
  }
  const std::size_t modes = n / 2;
  o.spectrum.assign(modes, 0.0);
  for (std::size_t mode = 1 + share.part; mode <= modes; mode += share.parts) {
    double re = 0.0, im = 0.0;
    std::size_t r = 0;
    for (std::size_t j = 0; j < n; ++j) {
      re += u[j] * c[r];
      im -= u[j] * s[r];
      r += mode;
      if (r >= n) r -= n;
    }
    re /= static_cast<double>(n);
    im /= static_cast<double>(n);
    o.spectrum[mode - 1] = re * re + im * im;
  }
  if (share.parts > 1) share.sum(o.spectrum);
  double num = 0.0, den = 0.0;
  for (std::size_t mode = 1; mode <= modes; ++mode) {
    num += 2.0 * kPi * static_cast<double>(mode) / g.width * o.spectrum[mode - 1];
    den += o.spectrum[mode - 1];
  }
  if (den > 0.0) {
    o.mean_wavenumber = num / den;
    o.mean_wavelength = 2.0 * kPi / o.mean_wavenumber;
  }
}

}  // namespace

SurfaceObservables measure_surface(const SurfaceGeometry& g, const SurfaceSelection& what, const SurfaceShare& share) {
  if (share.parts == 0 || share.part >= share.parts || (share.parts > 1 && !share.sum))
    throw std::invalid_argument("measure_surface: need part < parts, and a sum for parts > 1");
  auto combine = [&](std::vector<double>& v) {
    if (share.parts > 1) share.sum(v);
  };
  validate(g);
  const std::size_t n = g.X.size();
  SurfaceObservables o;
  o.contour_length = o.mean_sq_curvature = o.mean_thickness = kNaN;
  o.sulcal_thickness = o.gyral_thickness = o.mean_wavenumber = o.mean_wavelength = kNaN;

  if (what.contour_length) {
    o.contour_length = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      o.contour_length +=
          seg_len(node(g.top, static_cast<long>(i), g.width), node(g.top, static_cast<long>(i) + 1, g.width));
  }

  if (what.curvature || what.thickness) {
    const std::vector<double> k = surface_curvature(g);
    const std::vector<double> w = surface_node_weights(g);
    if (what.curvature) {
      double sk = 0.0, sw = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        sk += k[i] * k[i] * w[i];
        sw += w[i];
      }
      o.mean_sq_curvature = sw > 0.0 ? sk / sw : kNaN;
    }
    if (what.thickness) {
      std::vector<double> t = surface_thickness(g, share);
      combine(t);
      o.mean_thickness = weighted_mean(t, w);
      std::vector<double> ts, ws, tg, wg;
      for (std::size_t i = 0; i < n; ++i) {
        if (k[i] > 0.0) {
          ts.push_back(t[i]);
          ws.push_back(w[i]);
        }
        if (k[i] < 0.0) {
          tg.push_back(t[i]);
          wg.push_back(w[i]);
        }
      }
      o.sulcal_thickness = weighted_mean(ts, ws);
      o.gyral_thickness = weighted_mean(tg, wg);
    }
  }
  if (what.spectrum) measure_spectrum(g, share, o);
  o.folds = what.folds ? double(count_folds(g)) : kNaN;
  return o;
}

// From the highest crest once around the period: a minimum counts once the height has risen
// delta above it, after which the next one may start only once the height has
// fallen as much below the crest in between (hysteresis: ripples smaller than that are no folds).
int count_folds(const SurfaceGeometry& g) {
  validate(g);
  const std::size_t n = g.X.size();
  std::size_t top = 0;
  double lo = g.top[1], hi = g.top[1];
  for (std::size_t k = 0; k < n; ++k) {
    const double y = g.top[2 * k + 1];
    if (y > hi) hi = y, top = k;
    lo = std::min(lo, y);
  }
  const double delta = std::max(0.1 * (hi - lo), g.fold_depth);
  if (!(delta > 0.0)) return 0;
  int folds = 0;
  bool descending = true;  // looking for the next minimum
  double extreme = hi;
  for (std::size_t step = 1; step <= n; ++step) {
    const double y = g.top[2 * ((top + step) % n) + 1];
    if (descending) {
      extreme = std::min(extreme, y);
      if (y >= extreme + delta) ++folds, descending = false, extreme = y;
    } else {
      extreme = std::max(extreme, y);
      if (y <= extreme - delta) descending = true, extreme = y;
    }
  }
  return folds;
}

double first_crossing(const std::vector<double>& theta, const std::vector<double>& series, double threshold,
                      bool geometric) {
  if (theta.size() != series.size()) throw std::invalid_argument("first_crossing: theta and series differ in size");
  for (std::size_t i = 0; i < series.size(); ++i) {
    if (!reaches_threshold(series[i], threshold)) continue;  // also skips NaN
    if (i == 0 || series[i] == threshold || !std::isfinite(series[i - 1])) return theta[i];
    const bool logs = geometric && series[i - 1] > 0.0 && std::isfinite(series[i]);
    const double f = logs ? std::log(threshold / series[i - 1]) / std::log(series[i] / series[i - 1])
                          : (threshold - series[i - 1]) / (series[i] - series[i - 1]);
    return theta[i - 1] + f * (theta[i] - theta[i - 1]);
  }
  return kNaN;
}

}  // namespace gyrify
