#include "engine/plate/LobattoBasis.hpp"

#include <cmath>
#include <stdexcept>

namespace gyrify {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Legendre {
  double p, dp;  // P_n(x), P_n'(x)
};

// By the three-term recurrence; the slope from (1 - x^2) P_n' = n (P_{n-1} - x P_n) (|x| < 1).
Legendre legendre(int n, double x) {
  double p0 = 1.0, p1 = x;
  if (n == 0) return {1.0, 0.0};
  for (int m = 2; m <= n; ++m) {
    const double p2 = ((2.0 * m - 1.0) * x * p1 - (m - 1.0) * p0) / m;
    p0 = p1;
    p1 = p2;
  }
  return {p1, n * (p0 - x * p1) / (1.0 - x * x)};
}

// Newton's method on f from x, f returning (value, slope).
template <class F>
double newton_root(F f, double x) {
  for (int it = 0; it < 100; ++it) {
    const auto [v, s] = f(x);
    const double dx = v / s;
    x -= dx;
    if (std::abs(dx) < 1e-16) break;
  }
  return x;
}

void gauss_legendre(int m, std::vector<double>& x, std::vector<double>& w) {
  x.assign(std::size_t(m), 0.0);
  w.assign(std::size_t(m), 0.0);
  for (int i = 0; i < m; ++i) {
    const double guess = -std::cos(kPi * (i + 0.75) / (m + 0.5));
    x[i] = newton_root(
        [m](double t) {
          const Legendre l = legendre(m, t);
          return std::pair{l.p, l.dp};
        },
        guess);
    const double dp = legendre(m, x[i]).dp;
    w[i] = 2.0 / ((1.0 - x[i] * x[i]) * dp * dp);
  }
}

// GLL: the ends and the roots of P_p'; P_p'' from Legendre's equation.
void gauss_lobatto(int p, std::vector<double>& x, std::vector<double>& w) {
  x.assign(std::size_t(p + 1), 0.0);
  w.assign(std::size_t(p + 1), 0.0);
  x[0] = -1.0;
  x[p] = 1.0;
  for (int i = 1; i < p; ++i) {
    auto f = [p](double t) {
      const Legendre l = legendre(p, t);
      return std::pair{l.dp, (2.0 * t * l.dp - p * (p + 1.0) * l.p) / (1.0 - t * t)};
    };
    x[i] = newton_root(f, -std::cos(kPi * i / p));
  }
  for (int i = 0; i <= p; ++i) {
    const double pp = std::abs(x[i]) == 1.0 ? 1.0 : legendre(p, x[i]).p;  // |P_p(+-1)| = 1
    w[i] = 2.0 / (p * (p + 1.0) * pp * pp);
  }
}

double lagrange_slope(const std::vector<double>& nodes, std::size_t a, double x) {
  double sum = 0.0;
  for (std::size_t m = 0; m < nodes.size(); ++m) {
    if (m == a) continue;
    double term = 1.0 / (nodes[a] - nodes[m]);
    for (std::size_t b = 0; b < nodes.size(); ++b)
      if (b != a && b != m) term *= (x - nodes[b]) / (nodes[a] - nodes[b]);
    sum += term;
  }
  return sum;
}

}  // namespace

std::vector<double> lagrange_values(const std::vector<double>& nodes, double x) {
  std::vector<double> phi(nodes.size(), 1.0);
  for (std::size_t a = 0; a < nodes.size(); ++a)
    for (std::size_t b = 0; b < nodes.size(); ++b)
      if (b != a) phi[a] *= (x - nodes[b]) / (nodes[a] - nodes[b]);
  return phi;
}

LobattoElement lobatto_element(int degree) {
  if (degree < 1 || degree > 16) throw std::invalid_argument("lobatto_element: degree must be in [1, 16]");
  LobattoElement e;
  e.degree = degree;
  gauss_lobatto(degree, e.nodes, e.node_weights);
  gauss_legendre(degree + 1, e.gauss_points, e.gauss_weights);
  const std::size_t n = std::size_t(degree + 1);
  for (double g : e.gauss_points) {
    const std::vector<double> phi = lagrange_values(e.nodes, g);
    e.value.insert(e.value.end(), phi.begin(), phi.end());
    for (std::size_t a = 0; a < n; ++a) e.slope.push_back(lagrange_slope(e.nodes, a, g));
  }
  return e;
}

}  // namespace gyrify
