#include "jobs/Extrapolation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>

namespace gyrify {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Richardson {
  double value, order;
};

// v(h) = v_inf + C h^p through three points (h1 > h2 > h3), if they converge monotonically with
// an order in [kMinOrder, kMaxOrder]. The ratio (h1^p - h2^p) / (h2^p - h3^p) grows with p.
std::optional<Richardson> richardson(const double* h, const double* v) {
  const double d1 = v[1] - v[0], d2 = v[2] - v[1];
  if (!(d1 * d2 > 0.0)) return std::nullopt;  // not monotone; too slow a decrease fails the order's range
  const double target = d1 / d2;
  const auto ratio = [&](double p) {
    return (std::pow(h[0], p) - std::pow(h[1], p)) / (std::pow(h[1], p) - std::pow(h[2], p));
  };
  if (!(ratio(kMinOrder) <= target && target <= ratio(kMaxOrder))) return std::nullopt;
  double lo = kMinOrder, hi = kMaxOrder;
  for (int it = 0; it < 100; ++it) (ratio(0.5 * (lo + hi)) < target ? lo : hi) = 0.5 * (lo + hi);
  const double p = 0.5 * (lo + hi);
  const double h2p = std::pow(h[1], p), h3p = std::pow(h[2], p);
  return Richardson{v[2] + d2 * h3p / (h2p - h3p), p};
}

Extrapolated linear(const std::vector<double>& h, const std::vector<double>& v) {
  const double n = double(h.size());
  double sh = 0.0, sv = 0.0;
  for (std::size_t k = 0; k < h.size(); ++k) sh += h[k], sv += v[k];
  const double mh = sh / n, mv = sv / n;
  double shh = 0.0, shv = 0.0;
  for (std::size_t k = 0; k < h.size(); ++k) shh += (h[k] - mh) * (h[k] - mh), shv += (h[k] - mh) * (v[k] - mv);
  const double slope = shh > 0.0 ? shv / shh : 0.0;
  Extrapolated e;
  e.method = ExtrapolationMethod::linear;
  e.value = mv - slope * mh;
  e.order = kNaN;
  double standard_error = 0.0;
  if (h.size() > 2 && shh > 0.0) {
    double ss = 0.0;
    for (std::size_t k = 0; k < h.size(); ++k) ss += std::pow(v[k] - e.value - slope * h[k], 2);
    standard_error = std::sqrt(ss / (n - 2.0) * (1.0 / n + mh * mh / shh));
  }
  e.error = std::max(standard_error, std::abs(e.value - v.back()));
  return e;
}

}  // namespace

Extrapolated extrapolate(const std::vector<double>& h_all, const std::vector<double>& v_all) {
  if (h_all.size() != v_all.size()) throw std::invalid_argument("extrapolate: h and v differ in length");
  std::vector<std::pair<double, double>> points;  // (h, v), coarse to fine
  for (std::size_t k = 0; k < h_all.size(); ++k)
    if (std::isfinite(v_all[k]) && std::isfinite(h_all[k])) points.emplace_back(h_all[k], v_all[k]);
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<double> h, v;
  for (const auto& [hk, vk] : points) {
    if (!h.empty() && !(hk < h.back())) throw std::invalid_argument("extrapolate: two values at one cell size");
    h.push_back(hk), v.push_back(vk);
  }
  Extrapolated e;
  if (h.empty()) return {kNaN, kNaN, kNaN, ExtrapolationMethod::none};
  if (h.size() == 1) return {v[0], kNaN, kNaN, ExtrapolationMethod::none};
  const std::size_t n = h.size();
  if (n >= 3) {
    if (const auto fine = richardson(&h[n - 3], &v[n - 3])) {
      e.method = ExtrapolationMethod::richardson;
      e.value = fine->value;
      e.order = fine->order;
      const double correction = std::abs(e.value - v[n - 1]);
      e.error = correction;
      if (n >= 4)
        if (const auto coarse = richardson(&h[n - 4], &v[n - 4]))
          e.error = std::max(std::abs(e.value - coarse->value), 0.1 * correction);
      return e;
    }
  }
  return linear(h, v);
}

}  // namespace gyrify
