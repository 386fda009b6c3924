// theta_bifurcation converges at the element's order on the self-similar family of
// mesh.cells_across (engine/mesh/SlabMesh.cpp, refinement: every refinement cuts the cells of one
// fixed graded map), to the independent value of the bilayer's linear stability
// (engine/plate/BilayerStability.hpp: a 1-D Fourier-mode problem with its own moduli,
// discretisation and factorisation). The homogeneous bilayer in a periodic 6 x 3 cm box,
// T = 0.25 (configs/accuracy/bilayer_box.yaml), at 3, 4 and 6 cells across the cortex; the study
// over 3 to 16 cells is in docs/accuracy.md (Self-similar refinement).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "engine/io/ResultFile.hpp"
#include "engine/plate/BilayerStability.hpp"
#include "tests/integration/GyrifyProcess.hpp"

using namespace gyrify_test;

namespace {

// The observed order p of three values at h1 > h2 > h3: (v1 - v2) / (v2 - v3) =
// (h1^p - h2^p) / (h2^p - h3^p), by bisection on p in [0.25, 8].
double observed_order(const double h[3], const double v[3]) {
  const double r = (v[0] - v[1]) / (v[1] - v[2]);
  const auto f = [&](double p) {
    return (std::pow(h[0], p) - std::pow(h[1], p)) / (std::pow(h[1], p) - std::pow(h[2], p)) - r;
  };
  double lo = 0.25, hi = 8.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(lo) * f(mid) <= 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

// theta_bifurcation of the bilayer box at each of 3 meshes of `cells` across, with `extra` --set
// options; h = T / k. Each run must find the box's n = 4 mode.
void box_runs(const int cells[3], const std::string& extra, double h[3], double theta[3]) {
  const std::string scene = std::string(GYRIFY_SOURCE_DIR) + "/configs/accuracy/bilayer_box.yaml";
  for (int i = 0; i < 3; ++i) {
    const std::string out = "box" + std::to_string(cells[i]) + (extra.empty() ? "" : "_q2") + ".h5";
    const ProcessResult r = run("run " + scene + extra + " --set mesh.cells_across=" + std::to_string(cells[i]) +
                                " -o " + out + " --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const gyrify::ResultReader f((work_dir() / out).string());
    h[i] = 0.25 / cells[i];
    theta[i] = f.numeric_attribute("theta_bifurcation");
    EXPECT_EQ(f.numeric_attribute("theta_bifurcation_wavelength"), 1.5) << "the box's n = 4 mode";
  }
}

// The box's theta_b from the bilayer's 1-D Fourier-mode problem (1.3351890).
double bilayer_box_theta_b() {
  const gyrify::BilayerModel box;  // its defaults are the box's: L_b = 6, H = 3, T = 0.25
  const auto admitted = gyrify::bilayer_admitted_modes(box, gyrify::bilayer_critical_wave(box), 2);
  EXPECT_EQ(admitted.front().n, 4);
  return admitted.front().theta_b;
}

}  // namespace

TEST(Refinement, ThetaBifurcationConvergesAtSecondOrderToTheBilayerValue) {
  const int cells[3] = {3, 4, 6};
  double h[3], theta[3];
  ASSERT_NO_FATAL_FAILURE(box_runs(cells, "", h, theta));
  const double exact = bilayer_box_theta_b();
  const double p = observed_order(h, theta);
  const double extrapolated = theta[2] - (theta[1] - theta[2]) / (std::pow(h[1] / h[2], p) - 1.0);
  std::printf(
      "theta_bifurcation %.8f %.8f %.8f at 3, 4, 6 cells across: order %.4f, extrapolated %.8f, "
      "bilayer %.8f\n",
      theta[0], theta[1], theta[2], p, extrapolated, exact);
  EXPECT_NEAR(p, 2.0, 0.05);               // measured 2.0043; on the earlier, not self-similar family 1.96 to 1.46
  EXPECT_NEAR(extrapolated, exact, 5e-5);  // measured 1.4e-5 apart
  for (int i = 0; i < 3; ++i) EXPECT_GT(theta[i], exact);  // from above, the bilinear cells too stiff
}

// The biquadratic elements converge at order 4 (the energy error h^(2p), p = 2): at 2, 3 and 4
// cells across, from above, and within 2e-5 of the bilayer value already at 4 (the bilinear
// cells are 0.0087 off there; docs/accuracy.md, Element order). The bracket is narrowed to 1e-7 so
// that it does not blur the differences of 4e-5 the order is read from.
TEST(Refinement, BiquadraticThetaBifurcationConvergesAtFourthOrder) {
  const int cells[3] = {2, 3, 4};
  double h[3], theta[3];
  ASSERT_NO_FATAL_FAILURE(
      box_runs(cells, " --set mesh.order=2 --set observables.bifurcation_tolerance=1e-7", h, theta));
  const double exact = bilayer_box_theta_b();
  const double p = observed_order(h, theta);
  std::printf("order 2: theta_bifurcation %.8f %.8f %.8f at 2, 3, 4 cells across: order %.4f, bilayer %.8f\n", theta[0],
              theta[1], theta[2], p, exact);
  EXPECT_GT(p, 3.5);
  EXPECT_LT(p, 4.6);
  EXPECT_LT(theta[2] - exact, 3e-5);
  for (int i = 0; i < 3; ++i) EXPECT_GT(theta[i], exact);
}
