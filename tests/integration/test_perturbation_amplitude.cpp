// theta_c belongs to the cortex, not to the perturbation, at the amplitude docs/perturbation.md
// recommends (band-limited, a = 5e-5): over seeds 1, 2, 3 and over a/2 and 2a it moves by at
// most 0.005 (measured 0.0000 at both points here, 0.0044 in the worst class of the map), while
// at the study's a = 0.07 two seeds already differ by 0.05. Two classes of the map on the 10 cm
// slab at 2 cells across the thinnest cortex: T0 = 0.3 with A = 0 (a symmetric bifurcation) and
// A = 0.5 T0 (an uneven cortex).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/io/ResultFile.hpp"
#include "tests/integration/GyrifyProcess.hpp"

using namespace gyrify_test;

namespace {

double theta_c(double A, double a, int seed) {
  char name[96], sets[400];
  std::snprintf(name, sizeof name, "amp_%g_%g_%d.h5", A, a, seed);
  std::snprintf(sets, sizeof sets,
                " --set mesh.columns=follow_thickness --set mesh.cells_x=0 --set mesh.cells_across=2"
                " --set geometry.thickness.base=0.3 --set geometry.thickness.amplitude=%g"
                " --set effects.noise.kind=band_limited --set effects.noise.amplitude=%g --set effects.noise.seed=%d"
                " --set growth.stop_after_onset=1 --set observables.compute=[curvature] --quiet -o ",
                A, a, seed);
  const ProcessResult r =
      run(std::string("run ") + GYRIFY_SOURCE_DIR + "/configs/paper/inhomogeneous.yaml" + sets + name);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return gyrify::ResultReader((work_dir() / name).string()).numeric_attribute("theta_c");
}

double spread(const std::vector<double>& v) {
  return *std::max_element(v.begin(), v.end()) - *std::min_element(v.begin(), v.end());
}

}  // namespace

TEST(PerturbationAmplitude, ThetaCDoesNotDependOnTheSeedOrOnAFactorTwo) {
  const double a = 5e-5;
  for (const double A : {0.0, 0.15}) {
    const std::vector<double> t = {theta_c(A, a, 1), theta_c(A, a, 2), theta_c(A, a, 3), theta_c(A, a / 2, 1),
                                   theta_c(A, 2 * a, 1)};
    std::printf("A = %g: theta_c %.5f %.5f %.5f (seeds 1-3), %.5f %.5f (a/2, 2a): spread %.5f\n", A, t[0], t[1], t[2],
                t[3], t[4], spread(t));
    for (double v : t) EXPECT_TRUE(std::isfinite(v));
    EXPECT_LE(spread(t), 0.005) << "A = " << A;
  }
  // The study's amplitude: the seed alone moves theta_c by 0.052 (1.3840, 1.4361).
  EXPECT_GT(std::abs(theta_c(0.0, 0.07, 1) - theta_c(0.0, 0.07, 2)), 0.02);
}
