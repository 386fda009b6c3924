// Surface observables (docs/physics.md, What is measured) on surfaces with known answers: a flat slab; a pure
// sinusoid (arc length and mean squared curvature against fine quadrature, second-order
// convergence, the spectrum of a pure mode); zigzags with exact curvature and thickness; a rigid
// translation across the periodic seam; theta_c by first_crossing; the observable selection;
// self-intersection counts of polylines whose crossings are known by construction.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "engine/observables/SelfIntersection.hpp"
#include "engine/observables/SurfaceObservables.hpp"

using namespace gyrify;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Top at y = H + uy(X) with u_x = 0, flat interface at y = H - T, n nodes X_j = j L / n.
template <class F>
SurfaceGeometry graph_surface(int n, double L, double H, double T, F uy) {
  SurfaceGeometry g;
  g.width = L;
  for (int j = 0; j < n; ++j) {
    const double X = j * L / n;
    const double u = uy(X, j);
    g.X.push_back(X);
    g.top.push_back(X);
    g.top.push_back(H + u);
    g.interface.push_back(X);
    g.interface.push_back(H - T);
    g.top_uy.push_back(u);
  }
  return g;
}

SurfaceGeometry sinusoid(int n, double L = 10.0, int m = 4, double a = 0.05) {
  const double q = 2.0 * kPi * m / L;
  return graph_surface(n, L, 10.0, 0.3, [&](double X, int) { return a * std::sin(q * X); });
}

// Exact arc length and length-weighted <kappa^2> of y = a sin(q x) over [0, L) by the trapezoidal
// rule on a periodic integrand (spectrally accurate) with many points.
void sinusoid_exact(double L, int m, double a, double& length, double& msc) {
  const int N = 200000;
  const double q = 2.0 * kPi * m / L, dx = L / N;
  double s = 0.0, k2s = 0.0;
  for (int i = 0; i < N; ++i) {
    const double x = i * dx;
    const double yp = a * q * std::cos(q * x), ypp = -a * q * q * std::sin(q * x);
    const double ds = std::sqrt(1.0 + yp * yp);
    const double kappa = ypp / std::pow(1.0 + yp * yp, 1.5);
    s += ds * dx;
    k2s += kappa * kappa * ds * dx;
  }
  length = s;
  msc = k2s / s;
}

}  // namespace

TEST(SurfaceObservables, FlatSlab) {
  const double L = 10.0, H = 10.0, T = 0.25;
  const SurfaceGeometry g = graph_surface(64, L, H, T, [](double, int) { return 0.0; });
  const SurfaceObservables o = measure_surface(g);
  EXPECT_NEAR(o.contour_length, L, 1e-12);
  EXPECT_EQ(o.mean_sq_curvature, 0.0);
  EXPECT_NEAR(o.mean_thickness, T, 1e-12);
  for (double t : surface_thickness(g)) EXPECT_NEAR(t, T, 1e-12);
  for (double k : surface_curvature(g)) EXPECT_EQ(k, 0.0);
  // No node is curved either way, so the sulcal and gyral means are undefined.
  EXPECT_TRUE(std::isnan(o.sulcal_thickness));
  EXPECT_TRUE(std::isnan(o.gyral_thickness));
  ASSERT_EQ(o.spectrum.size(), 32u);
  for (double p : o.spectrum) EXPECT_EQ(p, 0.0);
  // An all-zero spectrum has no mean wavenumber: NaN by definition.
  EXPECT_TRUE(std::isnan(o.mean_wavenumber));
  EXPECT_TRUE(std::isnan(o.mean_wavelength));
}

TEST(SurfaceObservables, SinusoidContourLengthSecondOrder) {
  double exact_len = 0.0, exact_msc = 0.0;
  sinusoid_exact(10.0, 4, 0.05, exact_len, exact_msc);
  std::vector<double> err;
  for (int n : {128, 256, 512}) err.push_back(std::abs(measure_surface(sinusoid(n)).contour_length - exact_len));
  EXPECT_LT(err[2] / exact_len, 1e-6);
  EXPECT_NEAR(err[0] / err[1], 4.0, 0.1);
  EXPECT_NEAR(err[1] / err[2], 4.0, 0.1);
}

TEST(SurfaceObservables, SinusoidMeanSquaredCurvatureSecondOrder) {
  double exact_len = 0.0, exact_msc = 0.0;
  sinusoid_exact(10.0, 4, 0.05, exact_len, exact_msc);
  std::vector<double> err;
  for (int n : {128, 256, 512}) err.push_back(measure_surface(sinusoid(n)).mean_sq_curvature - exact_msc);
  EXPECT_LT(std::abs(err[2]) / exact_msc, 1e-3);
  EXPECT_NEAR(err[0] / err[1], 4.0, 0.2);
  EXPECT_NEAR(err[1] / err[2], 4.0, 0.2);
}

TEST(SurfaceObservables, SinusoidPureModeSpectrum) {
  const int n = 256, m = 4;
  const double L = 10.0, a = 0.05;
  const SurfaceObservables o = measure_surface(sinusoid(n, L, m, a));
  ASSERT_EQ(o.spectrum.size(), static_cast<std::size_t>(n / 2));
  const double peak = o.spectrum[m - 1];
  EXPECT_NEAR(peak, a * a / 4.0, 1e-15);  // h_m = -i a / 2
  for (int k = 1; k <= n / 2; ++k)
    if (k != m) {
      EXPECT_LT(o.spectrum[k - 1], 1e-20 * peak) << "mode " << k;
    }
  EXPECT_NEAR(o.mean_wavenumber, 2.0 * kPi * m / L, 1e-12);
  EXPECT_NEAR(o.mean_wavelength, L / m, 1e-12);
}

// Columns that follow the cortex (mesh.columns: follow_thickness) put the nodes closer where it is
// thin: X_j = s_j + e L / (2 pi) sin(2 pi s_j / L), s_j = j L / n. The spectrum is then the
// trapezoidal rule on those nodes, second order in 1/n: a pure mode stays a pure mode to O(n^-2).
TEST(SurfaceObservables, PureModeSpectrumOnGradedNodes) {
  const double L = 10.0, a = 0.05, e = 0.6;
  const int m = 4;
  std::vector<double> err;
  for (int n : {128, 256, 512}) {
    SurfaceGeometry g = sinusoid(n, L, m, a);
    for (int j = 0; j < n; ++j) {
      const double s = j * L / n, X = s + e * L / (2 * kPi) * std::sin(2 * kPi * s / L);
      const double u = a * std::sin(2 * kPi * m * X / L);
      g.X[j] = g.top[2 * j] = g.interface[2 * j] = X;
      g.top[2 * j + 1] = 10.0 + u;
      g.top_uy[j] = u;
    }
    const SurfaceObservables o = measure_surface(g);
    EXPECT_NEAR(o.spectrum[m - 1], a * a / 4.0, 1e-2 * a * a) << n;
    err.push_back(std::abs(o.mean_wavelength - L / m));
  }
  EXPECT_LT(err[2], 1e-3 * L / m);
  EXPECT_GT(err[0] / err[1], 3.0);
  EXPECT_GT(err[1] / err[2], 3.0);
}

// Short folds where the nodes are dense (a wave packet of 40 periods per L_b around the densest
// node spacing) beside long ones: the spectrum has no power far above the packet's wavenumber
// (a DFT straight on the nonuniform nodes would alias the packet into every mode), and the mean
// wavelength is that of the uniformly sampled surface to 1 %.
TEST(SurfaceObservables, GradedNodesDoNotAliasShortFolds) {
  const double L = 10.0, e = 0.9;
  const int n = 400;
  const auto surface = [&](double X) {
    const double packet = std::exp(-std::pow((X - 0.5 * L) / 0.6, 2));
    return 0.05 * std::sin(2 * kPi * 3 * X / L) + 0.01 * packet * std::sin(2 * kPi * 40 * X / L);
  };
  SurfaceGeometry g = sinusoid(n, L, 1, 0.0);
  for (int j = 0; j < n; ++j) {
    const double s = j * L / n, X = s - e * L / (2 * kPi) * std::sin(2 * kPi * s / L);  // densest at L / 2
    g.X[j] = g.top[2 * j] = g.interface[2 * j] = X;
    g.top_uy[j] = surface(X);
    g.top[2 * j + 1] = 10.0 + g.top_uy[j];
  }
  const SurfaceObservables o = measure_surface(g);
  double high = 0.0, total = 0.0;
  for (std::size_t m = 1; m <= o.spectrum.size(); ++m) {
    total += o.spectrum[m - 1];
    if (m > 80) high += o.spectrum[m - 1];
  }
  EXPECT_LT(high, 1e-3 * total);
  const SurfaceObservables fine =
      measure_surface(graph_surface(4000, L, 10.0, 0.3, [&](double X, int) { return surface(X); }));
  EXPECT_NEAR(o.mean_wavelength, fine.mean_wavelength, 1e-2 * fine.mean_wavelength);
}

TEST(SurfaceObservables, TwoModeMeanWavenumber) {
  const int n = 200;  // not a power of two
  const double L = 7.0, a1 = 0.03, a2 = 0.01;
  const int m1 = 3, m2 = 11;
  const SurfaceGeometry g = graph_surface(n, L, 5.0, 0.4, [&](double X, int) {
    return a1 * std::sin(2 * kPi * m1 * X / L) + a2 * std::cos(2 * kPi * m2 * X / L);
  });
  const SurfaceObservables o = measure_surface(g);
  const double k1 = 2 * kPi * m1 / L, k2 = 2 * kPi * m2 / L;
  const double expect = (k1 * a1 * a1 + k2 * a2 * a2) / (a1 * a1 + a2 * a2);
  EXPECT_NEAR(o.mean_wavenumber, expect, 1e-12);
  EXPECT_NEAR(o.mean_wavelength, 2 * kPi / expect, 1e-12);
}

TEST(SurfaceObservables, CurvatureSignValleyPositiveCrestNegative) {
  // y = H + a sin(q X), L = 10, m = 4, n = 256: crest at X = 0.625 (j = 16), valley at
  // X = 1.875 (j = 48). Exact kappa = y'' / (1 + y'^2)^(3/2) = -/+ a q^2 there (y' = 0).
  const int n = 256;
  const double L = 10.0, a = 0.05, q = 2 * kPi * 4 / L;
  const std::vector<double> k = surface_curvature(sinusoid(n, L, 4, a));
  EXPECT_LT(k[16], 0.0);
  EXPECT_GT(k[48], 0.0);
  EXPECT_NEAR(k[16], -a * q * q, 1e-3 * a * q * q);
  EXPECT_NEAR(k[48], a * q * q, 1e-3 * a * q * q);
}

TEST(SurfaceObservables, ZigzagExactCurvatureAndParallelInterfaceThickness) {
  // Top: nodes alternate y = H (crests) and y = H - d (valleys), spacing h, slope s = d / h; the
  // interface is the same zigzag shifted down by T. Every node lies on the circle of radius
  // (h^2 + d^2) / (2 d) through its neighbours. Thickness: below a crest the interface bends away,
  // so the closest point is the interface vertex straight below (distance T); in a valley the
  // interface arms rise towards the node and the distance is the normal distance to them,
  // T cos(alpha) = T / sqrt(1 + s^2) (foot point at x offset T s / (1 + s^2) = 0.195 < h).
  const int n = 16;
  const double L = 10.0, H = 10.0, d = 0.3, T = 0.5, h = L / n;
  SurfaceGeometry g = graph_surface(n, L, H, T, [&](double, int j) { return j % 2 ? -d : 0.0; });
  for (int j = 0; j < n; ++j) g.interface[2 * j + 1] = g.top[2 * j + 1] - T;
  const std::vector<double> k = surface_curvature(g);
  const double kk = 2 * d / (h * h + d * d);
  for (int j = 0; j < n; ++j) EXPECT_NEAR(k[j], j % 2 ? kk : -kk, 1e-12) << j;
  const double tn = T / std::sqrt(1 + (d / h) * (d / h));
  const std::vector<double> t = surface_thickness(g);
  for (int j = 0; j < n; ++j) EXPECT_NEAR(t[j], j % 2 ? tn : T, 1e-12) << j;
  const SurfaceObservables o = measure_surface(g);
  EXPECT_NEAR(o.mean_sq_curvature, kk * kk, 1e-12);
  EXPECT_NEAR(o.contour_length, n * std::hypot(h, d), 1e-12);
  EXPECT_NEAR(o.mean_thickness, 0.5 * (T + tn), 1e-12);  // equal node weights
  EXPECT_NEAR(o.sulcal_thickness, tn, 1e-12);
  EXPECT_NEAR(o.gyral_thickness, T, 1e-12);
}

TEST(SurfaceObservables, SulcalThinnerThanGyralOverFlatInterface) {
  // Zigzag top over a flat interface at H - T: crests (gyri) are T above it, valleys (sulci)
  // T - d; all node weights are equal, so the mean is T - d / 2.
  const int n = 20;
  const double L = 10.0, H = 10.0, d = 0.1, T = 0.4;
  const SurfaceGeometry g = graph_surface(n, L, H, T, [&](double, int j) { return j % 2 ? -d : 0.0; });
  const SurfaceObservables o = measure_surface(g);
  EXPECT_NEAR(o.sulcal_thickness, T - d, 1e-12);
  EXPECT_NEAR(o.gyral_thickness, T, 1e-12);
  EXPECT_NEAR(o.mean_thickness, T - d / 2, 1e-12);
}

TEST(SurfaceObservables, RigidTranslationAcrossTheSeamChangesNothing) {
  // Shift every deformed point by c in x (nodes cross x = L_b): the periodic polylines are the
  // same curves, so every observable must be unchanged. The interface carries a different
  // sinusoid so that thickness varies along the surface.
  const int n = 128;
  const double L = 10.0, q = 2 * kPi * 3 / L;
  // Phase 0.3 keeps every node off an inflection point, where the sign of k is round-off.
  SurfaceGeometry g = graph_surface(n, L, 10.0, 0.3, [&](double X, int) { return 0.2 * std::sin(q * X + 0.3); });
  for (int j = 0; j < n; ++j) g.interface[2 * j + 1] += 0.1 * std::cos(q * g.X[j]);
  const SurfaceObservables o0 = measure_surface(g);
  for (double c : {0.37 * L, -0.81 * L, 1.5 * L}) {
    SurfaceGeometry s = g;
    for (int j = 0; j < n; ++j) {
      s.top[2 * j] += c;
      s.interface[2 * j] += c;
    }
    const SurfaceObservables o = measure_surface(s);
    EXPECT_NEAR(o.contour_length, o0.contour_length, 1e-11);
    EXPECT_NEAR(o.mean_sq_curvature, o0.mean_sq_curvature, 1e-9 * o0.mean_sq_curvature);
    EXPECT_NEAR(o.mean_thickness, o0.mean_thickness, 1e-12);
    EXPECT_NEAR(o.sulcal_thickness, o0.sulcal_thickness, 1e-12);
    EXPECT_NEAR(o.gyral_thickness, o0.gyral_thickness, 1e-12);
  }
  EXPECT_LT(o0.sulcal_thickness, o0.gyral_thickness);  // interface is higher under the valleys
}

TEST(SurfaceObservables, RejectsInconsistentInput) {
  SurfaceGeometry g = sinusoid(16);
  SurfaceGeometry bad = g;
  bad.top.pop_back();
  EXPECT_THROW(measure_surface(bad), std::invalid_argument);
  bad = g;
  bad.top_uy.pop_back();
  EXPECT_THROW(measure_surface(bad), std::invalid_argument);
  bad = g;
  bad.X[5] = bad.X[4];  // not increasing
  EXPECT_THROW(measure_surface(bad), std::invalid_argument);
  bad = g;
  bad.X.back() = g.X[0] + g.width;  // beyond one period
  EXPECT_THROW(measure_surface(bad), std::invalid_argument);
  bad = g;
  bad.width = 0.0;
  EXPECT_THROW(measure_surface(bad), std::invalid_argument);
}

TEST(FirstCrossing, InterpolatesLinearlyBetweenSteps) {
  const std::vector<double> theta{1.0, 1.25, 1.5, 1.75, 2.0};
  const std::vector<double> c2{0.0, 0.5, 1.0, 3.0, 5.0};
  EXPECT_DOUBLE_EQ(first_crossing(theta, c2, 2.0), 1.625);  // halfway from 1.0 to 3.0
  EXPECT_DOUBLE_EQ(first_crossing(theta, c2, 1.5), 1.5625);
}

// Geometric interpolation is exact where <C^2> grows exponentially between the steps, as it does on
// the way to an onset; linear interpolation puts the crossing early there, by a fraction of the
// step that does not shrink relative to it (first order in the step).
TEST(FirstCrossing, GeometricIsExactForExponentialGrowth) {
  const double rate = 40.0, exact = 1.2 + std::log(2.0 / 0.1) / rate;  // 0.1 exp(40 (theta - 1.2))
  for (const double step : {0.02, 0.01, 0.005}) {
    std::vector<double> theta, c2;
    for (double t = 1.0; t < 1.4; t += step) {
      theta.push_back(t);
      c2.push_back(0.1 * std::exp(rate * (t - 1.2)));
    }
    EXPECT_NEAR(first_crossing(theta, c2, 2.0, true), exact, 1e-12) << step;
    const double early = exact - first_crossing(theta, c2, 2.0);
    EXPECT_GT(early, 0.0) << step;
    EXPECT_LT(early, step) << step;
  }
  // Where a sample is not positive it falls back to the linear rule.
  EXPECT_DOUBLE_EQ(first_crossing({1.0, 1.5}, {0.0, 4.0}, 2.0, true), 1.25);
}

TEST(FirstCrossing, ExactlyAtASample) {
  const std::vector<double> theta{1.0, 1.01, 1.02, 1.03};
  const std::vector<double> c2{0.1, 0.7, 2.0, 4.0};
  EXPECT_EQ(first_crossing(theta, c2, 2.0), 1.02);
}

TEST(FirstCrossing, NeverCrossingIsNaN) {
  const std::vector<double> theta{1.0, 1.5, 2.0};
  EXPECT_TRUE(std::isnan(first_crossing(theta, {0.1, 1.9, 1.99}, 2.0)));
  EXPECT_TRUE(std::isnan(first_crossing({}, {}, 2.0)));
}

TEST(FirstCrossing, AlreadyAboveAtFirstStep) { EXPECT_EQ(first_crossing({1.3, 1.4}, {2.5, 3.0}, 2.0), 1.3); }

TEST(FirstCrossing, FirstOfSeveralCrossingsAndSizeMismatch) {
  const std::vector<double> theta{1.0, 2.0, 3.0, 4.0, 5.0};
  const std::vector<double> s{0.0, 4.0, 0.0, 4.0, 0.0};
  EXPECT_DOUBLE_EQ(first_crossing(theta, s, 1.0), 1.25);
  EXPECT_THROW(first_crossing({1.0, 2.0}, {1.0}, 0.5), std::invalid_argument);
}

// Folds: a pure mode of m periods has m sulci; ripples below a tenth of the height range do not
// count, whatever their number; a flat surface has none; deep and shallow folds both count when
// the shallow ones are deeper than the threshold.
TEST(SurfaceObservables, FoldsCountTheSulciDeeperThanATenthOfTheRange) {
  EXPECT_EQ(count_folds(sinusoid(256, 10.0, 7, 0.05)), 7);
  EXPECT_EQ(count_folds(sinusoid(256, 10.0, 1, 0.05)), 1);
  EXPECT_EQ(count_folds(sinusoid(64, 10.0, 4, 0.0)), 0);
  const auto mix = [](double small) {
    return graph_surface(1024, 10.0, 10.0, 0.3, [=](double X, int) {
      return 0.5 * std::sin(2 * kPi * 3 * X / 10.0) + small * std::sin(2 * kPi * 40 * X / 10.0);
    });
  };
  EXPECT_EQ(count_folds(mix(0.02)), 3);  // ripples of 4 % of the range: 3 folds
  EXPECT_EQ(count_folds(mix(0.2)), 40);  // ripples of 29 %: every ripple is a sulcus
  EXPECT_EQ(measure_surface(sinusoid(256, 10.0, 7, 0.05)).folds, 7.0);
}

TEST(SurfaceObservables, OnlyTheSelectedGroupsAreComputed) {
  const SurfaceGeometry g = sinusoid(64);
  SurfaceSelection what;
  what.contour_length = what.thickness = what.spectrum = what.folds = false;
  const SurfaceObservables o = measure_surface(g, what);
  EXPECT_TRUE(std::isnan(o.folds));
  EXPECT_GT(o.mean_sq_curvature, 0.0);
  EXPECT_TRUE(std::isnan(o.contour_length));
  EXPECT_TRUE(std::isnan(o.mean_thickness) && std::isnan(o.sulcal_thickness) && std::isnan(o.gyral_thickness));
  EXPECT_TRUE(std::isnan(o.mean_wavelength) && std::isnan(o.mean_wavenumber));
  EXPECT_TRUE(o.spectrum.empty());
  // The selected values equal those of a full measurement.
  EXPECT_EQ(o.mean_sq_curvature, measure_surface(g).mean_sq_curvature);
  what = SurfaceSelection{};
  what.curvature = false;
  const SurfaceObservables t = measure_surface(g, what);
  EXPECT_TRUE(std::isnan(t.mean_sq_curvature));
  EXPECT_EQ(t.sulcal_thickness, measure_surface(g).sulcal_thickness);  // the sign is still known
}

namespace {

// (x, y) pairs of a polyline.
std::vector<double> polyline(std::initializer_list<std::pair<double, double>> pts) {
  std::vector<double> xy;
  for (const auto& p : pts) xy.insert(xy.end(), {p.first, p.second});
  return xy;
}

}  // namespace

TEST(SelfIntersection, SmoothAndFoldedButOpenSurfacesHaveNone) {
  // A sinusoid of large amplitude (steep walls, still a graph) and a flat line.
  EXPECT_EQ(count_self_intersections(sinusoid(200, 10.0, 4, 2.0).top, 10.0), 0);
  EXPECT_EQ(count_self_intersections(sinusoid(8, 10.0, 1, 0.0).top, 10.0), 0);
  // An overhanging fold that does not close: x goes back, the walls stay apart.
  const auto fold = polyline({{0, 0}, {2, 0}, {3, -1}, {2.5, -2}, {3.5, -2}, {4, -1}, {5, 0}, {8, 0}});
  EXPECT_EQ(count_self_intersections(fold, 10.0), 0);
}

TEST(SelfIntersection, ClosedFoldWhoseWallsCrossCountsEachCrossingOnce) {
  // The walls of the sulcus cross: segment (2,0)-(4,-2) crosses segment (2,-2)-(4,0) once.
  const auto crossed = polyline({{0, 0}, {2, 0}, {4, -2}, {2, -2}, {4, 0}, {8, 0}});
  EXPECT_EQ(count_self_intersections(crossed, 10.0), 1);
  // A zigzag whose two vertical segments x = 3 and x = 2 cross the first segment (y = 0).
  const auto twice = polyline({{0, 0}, {4, 0}, {4, 1}, {3, 1}, {3, -1}, {2, -1}, {2, 1}, {1, 1}, {1, 2}, {6, 2}});
  EXPECT_EQ(count_self_intersections(twice, 10.0), 2);
  // Touching counts: node (2.5, -1) lies on the wall (2, 0)-(3, -2), so both segments that meet
  // at that node touch it.
  const auto touching = polyline({{0, 0}, {2, 0}, {3, -2}, {2, -2}, {2.5, -1}, {1, -1}, {1, -3}, {8, -3}});
  EXPECT_EQ(count_self_intersections(touching, 10.0), 2);
}

TEST(SelfIntersection, CrossingAcrossThePeriodicSeam) {
  // The last segments reach past x = width and cross the first segment's periodic image.
  const auto seam = polyline({{0.5, 0}, {2, 0}, {5, 0}, {9, 0}, {11, -1}, {10.2, 1}});
  // last segment: (10.2, 1) -> node 0 image (10.5, 0); segment (9,0)-(11,-1) and (11,-1)-(10.2,1)
  // against the image of (0.5,0)-(2,0) at (10.5,0)-(12,0): (11,-1)-(10.2,1) crosses y = 0 at
  // x = 10.6, inside [10.5, 12]: one crossing (the adjacent last segment is excluded).
  EXPECT_EQ(count_self_intersections(seam, 10.0), 1);
  // The same surface shifted by a whole period counts the same.
  auto shifted = seam;
  for (std::size_t i = 0; i < shifted.size(); i += 2) shifted[i] -= 10.0;
  EXPECT_EQ(count_self_intersections(shifted, 10.0), 1);
}

TEST(SelfIntersection, RejectsTooFewNodes) {
  EXPECT_THROW(count_self_intersections(polyline({{0, 0}, {1, 0}, {2, 0}}), 3.0), std::invalid_argument);
  EXPECT_THROW(count_self_intersections(polyline({{0, 0}, {1, 0}, {2, 0}, {3, 0}}), 0.0), std::invalid_argument);
}

TEST(SurfaceObservables, SharedOverPartsGivesTheSameObservables) {
  // Three parts, each seeing the partial vectors of all three (as an all-reduce would give).
  const SurfaceGeometry g = sinusoid(60, 10.0, 3, 0.4);
  const SurfaceObservables whole = measure_surface(g);
  constexpr std::size_t parts = 3;
  // Pass 1: each part's own contributions, collected in call order (thickness, then spectrum).
  std::vector<std::vector<std::vector<double>>> pieces(parts);
  for (std::size_t p = 0; p < parts; ++p) {
    SurfaceShare share{p, parts, [&, p](std::vector<double>& v) { pieces[p].push_back(v); }};
    measure_surface(g, {}, share);
  }
  // Pass 2: the sum handed back is the sum over parts of the same call.
  for (std::size_t p = 0; p < parts; ++p) {
    std::size_t call = 0;
    SurfaceShare share{p, parts, [&](std::vector<double>& v) {
                         std::vector<double> total(v.size(), 0.0);
                         for (std::size_t q = 0; q < parts; ++q)
                           for (std::size_t i = 0; i < v.size(); ++i) total[i] += pieces[q][call][i];
                         ++call;
                         v = total;
                       }};
    const SurfaceObservables o = measure_surface(g, {}, share);
    EXPECT_EQ(call, 2u);
    EXPECT_NEAR(o.mean_thickness, whole.mean_thickness, 1e-14);
    EXPECT_NEAR(o.sulcal_thickness, whole.sulcal_thickness, 1e-14);
    EXPECT_NEAR(o.mean_wavelength, whole.mean_wavelength, 1e-12);
    ASSERT_EQ(o.spectrum.size(), whole.spectrum.size());
    for (std::size_t m = 0; m < o.spectrum.size(); ++m) EXPECT_NEAR(o.spectrum[m], whole.spectrum[m], 1e-16);
  }
  EXPECT_THROW(measure_surface(g, {}, SurfaceShare{3, 3, {}}), std::invalid_argument);
  EXPECT_THROW(measure_surface(g, {}, SurfaceShare{0, 2, {}}), std::invalid_argument);
}
