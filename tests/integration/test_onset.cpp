// The growth continuation through the folding onset (issue: the unfolded state turns unstable
// near theta 1.3, the tangent becomes indefinite and Newton from the previous state alone can
// fail step after step). A homogeneous slab (T = 0.25 cm, about four film-on-substrate
// wavelengths 5.96 T wide) grows from 1.0 to 1.6 with noise and contact on; every step must
// converge, the surface must stay flat well before the onset and be folded after it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/io/ResultFile.hpp"
#include "tests/integration/GyrifyProcess.hpp"

using gyrify::ResultReader;
using namespace gyrify_test;

namespace {

const char* kHomogeneous = R"(geometry:
  width: 6.0
  height: 6.0
  thickness: {base: 0.25, amplitude: 0.0, period: 6.0}
mesh: {cells_x: 48, gray_cells: 2}
growth: {start: 1.0, stop: 1.6, step: 0.01}
effects:
  noise: {enabled: true, amplitude: 0.07, seed: 1}
  contact: {enabled: true}
output: {fields_every: 10}
)";

// Peak-to-peak vertical displacement of the top surface in a stored field.
double surface_relief(const ResultReader& f, std::size_t stored, int nx) {
  const auto u = f.displacement(stored);
  const std::size_t n = u.size() / 2;
  double lo = 1e300, hi = -1e300;
  for (std::size_t k = n - std::size_t(nx); k < n; ++k) {
    lo = std::min(lo, u[2 * k + 1]);
    hi = std::max(hi, u[2 * k + 1]);
  }
  return hi - lo;
}

}  // namespace

TEST(Onset, HomogeneousSlabGrowsWellPastItsOnset) {
  const auto scene = write_scene("onset.yaml", kHomogeneous);
  const ProcessResult r = run("run " + scene.string() + " -o onset.h5 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const ResultReader f((work_dir() / "onset.h5").string());
  ASSERT_EQ(f.status(), "converged");
  const auto theta = f.step_series("theta");
  EXPECT_NEAR(theta.back(), 1.6, 1e-12);
  const auto residual = f.step_series("residual_norm");
  for (double res : residual) EXPECT_TRUE(std::isfinite(res));
  const auto stored = f.field_thetas();
  ASSERT_GE(stored.size(), 6u);
  const double T = 0.25;
  // Stored every 10 steps: index 0 is theta = 1.0, 1 is 1.1, the last 1.6. Before the onset the
  // relief is the linear response to the perturbation forces (about 0.2 T at a = 0.07) and barely
  // grows; past it the folds grow by about an order of magnitude (9.6 times on these biquadratic
  // cells) and deeper than twice the cortex's thickness.
  EXPECT_NEAR(stored[1], 1.1, 1e-9);
  const double flat = surface_relief(f, 1, 96);
  EXPECT_LT(flat, 1.5 * surface_relief(f, 0, 96)) << "before the onset the relief barely grows";
  EXPECT_LT(flat, 0.5 * T);
  const double folded = surface_relief(f, stored.size() - 1, 96);
  EXPECT_GT(folded, 8.0 * flat) << "after the onset it folds";
  EXPECT_GT(folded, 2.0 * T);
  // The observables see the onset: theta_c (<C^2> reaching 2 cm^-2) lies between the flat and
  // the folded states, and the folds are spaced near the film-on-substrate wavelength 5.96 T.
  const double theta_c = f.numeric_attribute("theta_c");
  std::printf("theta_c = %.4f, final mean wavelength = %.4f cm (5.96 T = %.4f)\n", theta_c,
              f.step_series("mean_wavelength").back(), 5.96 * T);
  EXPECT_GT(theta_c, 1.1);
  EXPECT_LT(theta_c, 1.6);
  // The threshold-free estimate: the unfolded branch loses positive definiteness before the
  // folds are deep enough for theta_c (1.3355 at this resolution; test_bifurcation checks the
  // eigenvalues against a dense solver).
  const double theta_b = f.numeric_attribute("theta_bifurcation");
  std::printf("theta_bifurcation = %.4f (%s)\n", theta_b, f.string_attribute("theta_bifurcation_reason").c_str());
  EXPECT_GT(theta_b, 1.25);
  EXPECT_LT(theta_b, theta_c);
  EXPECT_NEAR(f.step_series("mean_wavelength").back(), 5.96 * T, 0.25 * 5.96 * T);
  EXPECT_NEAR(f.step_series("contour_length").front(), 6.0, 0.01 * 6.0);
  const auto det = f.step_series("min_det_F");
  EXPECT_GT(*std::min_element(det.begin(), det.end()), 0.0);
  // Sulci end thinner than gyri (docs/physics.md, The runs of the study): the cortex is compressed at the bottom of
  // a fold and stretched over its crest.
  const double sulcal = f.step_series("sulcal_thickness").back();
  const double gyral = f.step_series("gyral_thickness").back();
  std::printf("sulcal / gyral thickness at theta 1.6: %.4f / %.4f\n", sulcal, gyral);
  EXPECT_LT(sulcal, gyral);
  // With self-contact on, the top surface never crosses itself (independent segment check).
  for (double crossings : f.step_series("self_intersections")) EXPECT_EQ(crossings, 0.0);
  // The spectrum is stored with each field: 48 modes of the 96 top nodes, and its mean
  // wavenumber is the recorded one.
  const auto spectrum = f.spectrum(stored.size() - 1);
  ASSERT_EQ(spectrum.size(), 48u);
  double num = 0.0, den = 0.0;
  for (std::size_t m = 0; m < spectrum.size(); ++m) {
    num += 2.0 * M_PI * double(m + 1) / 6.0 * spectrum[m];
    den += spectrum[m];
  }
  EXPECT_NEAR(num / den, f.step_series("mean_wavenumber").back(), 1e-9 * num / den);
}

// theta_c inside its crossing step (solvers/run/OnsetBracket.hpp): the step of 0.01 in which
// <C^2> first reaches the threshold is re-solved by bisection down to observables.onset_bracket
// (1e-3). The independent value: the same scene grown in steps of 0.001 (ten per step of the
// default schedule), theta_c interpolated between its stored steps. The stored steps of the
// default run are those of the run without the bracket. At 3 cells across the box folds into its
// n = 4 mode at every increment (at 2 cells across the n = 3 and n = 4 modes nearly tie and the
// increment picks the mode: docs/observables.md, theta_c).
TEST(Onset, ThetaCIsLocatedInsideItsCrossingStep) {
  const std::string scene = std::string(GYRIFY_SOURCE_DIR) + "/configs/accuracy/bilayer_box.yaml";
  const std::string common = " --set mesh.cells_across=3 --set observables.compute=[curvature] --quiet";
  ASSERT_EQ(run("run " + scene + common + " -o bracket.h5").exit_code, 0);
  ASSERT_EQ(
      run("run " + scene + common + " --set growth.step=0.001 --set observables.onset_bracket=0 -o fine.h5").exit_code,
      0);
  const ResultReader f((work_dir() / "bracket.h5").string()), fine((work_dir() / "fine.h5").string());
  const double theta_c = f.numeric_attribute("theta_c"), low = f.numeric_attribute("theta_c_low"),
               high = f.numeric_attribute("theta_c_high");
  std::printf("theta_c = %.7f in [%.7f, %.7f] (between the steps %.7f); steps of 0.001: %.7f\n", theta_c, low, high,
              f.numeric_attribute("theta_c_between_steps"), fine.numeric_attribute("theta_c"));
  EXPECT_LE(high - low, 1e-3 + 1e-12);
  EXPECT_LE(low, theta_c);
  EXPECT_LE(theta_c, high);
  EXPECT_EQ(f.numeric_attribute("theta_c_bracket_solves"), 4.0);  // 0.01 halved four times: 0.000625
  EXPECT_NEAR(theta_c, fine.numeric_attribute("theta_c"), 5e-4);
  // The stored steps are the schedule's, those of the same run without the bracket, and
  // theta_c_between_steps is the interpolation between them.
  ASSERT_EQ(run("run " + scene + common + " --set observables.onset_bracket=0 -o steps.h5").exit_code, 0);
  const ResultReader steps((work_dir() / "steps.h5").string());
  const auto theta = f.step_series("theta"), c2 = f.step_series("mean_sq_curvature");
  EXPECT_EQ(theta, steps.step_series("theta"));
  EXPECT_EQ(c2, steps.step_series("mean_sq_curvature"));
  std::size_t k = 1;
  while (k < c2.size() && c2[k] < 2.0) ++k;
  ASSERT_LT(k, c2.size());
  EXPECT_NEAR(f.numeric_attribute("theta_c_between_steps"),
              theta[k - 1] + (2.0 - c2[k - 1]) / (c2[k] - c2[k - 1]) * (theta[k] - theta[k - 1]), 1e-12);
  EXPECT_GE(low, theta[k - 1] - 1e-12);
  EXPECT_LE(high, theta[k] + 1e-12);
  // Without the bracket theta_c is the value between the steps, and the bracket is NaN.
  EXPECT_TRUE(std::isnan(fine.numeric_attribute("theta_c_low")));
  EXPECT_EQ(fine.numeric_attribute("theta_c"), fine.numeric_attribute("theta_c_between_steps"));
}

// An uneven cortex (the quickstart, A = 0.32 T0, biquadratic cells at its shipped level): trials
// that cross a wide interval in one step land near theta = 1.2951 to 1.2955 on states with two
// negative eigenvalues, saddles of another branch, and inside that bracket Newton on one step
// fails where the tangent is nearly singular (the bracket used to stand there, [1.294922,
// 1.295117], "bisection stopped"). Crossed from the bracket's lower end in 16 steps, the branch
// followed is positive definite there each time, and the search goes on beyond to where the
// branch itself turns indefinite, a simple crossing (one negative eigenvalue) near 1.3003,
// bisected to the tolerance. The stored probes (their inertia) agree: the last one, the
// confirming state at the upper end, has one negative eigenvalue; the lower end was probed
// positive definite.
TEST(Onset, TheBranchIsFollowedPastTheSaddlesOfAnotherBranch) {
  const std::string scene = std::string(GYRIFY_SOURCE_DIR) + "/configs/scenes/quickstart.yaml";
  const ProcessResult r = run("run " + scene +
                              " -o lost.h5 --quiet --set growth.stop_after_onset=2 --set output.fields_every=0"
                              " --set observables.compute=[curvature,bifurcation]");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const ResultReader f((work_dir() / "lost.h5").string());
  const double theta_b = f.numeric_attribute("theta_bifurcation"), low = f.numeric_attribute("theta_bifurcation_low"),
               high = f.numeric_attribute("theta_bifurcation_high");
  const std::string reason = f.string_attribute("theta_bifurcation_reason");
  std::printf("theta_bifurcation = %.6f in [%.6f, %.6f]: %s\n", theta_b, low, high, reason.c_str());
  EXPECT_NE(reason.find("turns indefinite"), std::string::npos) << reason;
  EXPECT_NE(reason.find("only on another branch"), std::string::npos) << reason;
  EXPECT_DOUBLE_EQ(theta_b, 0.5 * (low + high));
  EXPECT_LE(high - low, 1e-5 + 1e-12) << "bisected to observables.bifurcation_tolerance";
  EXPECT_GT(low, 1.2956) << "past the other branch's saddles";
  const auto thetas = f.array("/bifurcation/theta"), counts = f.array("/bifurcation/negative_eigenvalue_count");
  ASSERT_EQ(thetas.size(), counts.size());
  ASSERT_GE(thetas.size(), 2u);
  EXPECT_DOUBLE_EQ(thetas.back(), high);
  EXPECT_EQ(counts.back(), 1.0) << "a simple crossing on the branch followed";
  bool lower_end_positive = false;
  for (std::size_t i = 0; i < thetas.size(); ++i)
    if (std::abs(thetas[i] - low) < 1e-12 && counts[i] == 0.0) lower_end_positive = true;
  EXPECT_TRUE(lower_end_positive) << "the lower end was probed positive definite";
  EXPECT_LT(theta_b, f.numeric_attribute("theta_c")) << "the branch loses stability before the folds are deep";
}

// growth.max_step: on the plainly stable branch before the onset the steps double up to it, and a
// coarse step that Newton alone cannot end in a stable state sends the schedule back to
// growth.step (solvers/GrowthContinuation.hpp). The folds, theta_c's bracket and theta_bifurcation
// are then those of the fixed schedule: the states before the onset are the same equilibria, and
// the snap and what follows are grown in the same steps. Every step lands on the grid start + k step.
TEST(Onset, CoarseStepsOnTheStableBranchLeaveTheOnsetAsItWas) {
  const std::string scene = std::string(GYRIFY_SOURCE_DIR) + "/configs/scenes/quickstart.yaml";
  const std::string sets =
      " --quiet --set growth.stop_after_onset=2 --set output.fields_every=0"
      " --set observables.compute=[curvature,bifurcation]";
  ASSERT_EQ(run("run " + scene + " -o fixed.h5" + sets).exit_code, 0);
  const ProcessResult r = run("run " + scene + " -o coarse.h5 --set growth.max_step=0.08" + sets);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const ResultReader fixed((work_dir() / "fixed.h5").string()), coarse((work_dir() / "coarse.h5").string());
  const double theta_c = coarse.numeric_attribute("theta_c");
  std::printf("theta_c %.9f (fixed schedule %.9f), steps %g (%g)\n", theta_c, fixed.numeric_attribute("theta_c"),
              coarse.numeric_attribute("accepted_steps"), fixed.numeric_attribute("accepted_steps"));
  EXPECT_NEAR(theta_c, fixed.numeric_attribute("theta_c"), 1e-7);
  for (const char* name : {"theta_c_low", "theta_c_high", "theta_bifurcation_low", "theta_bifurcation_high"})
    EXPECT_DOUBLE_EQ(coarse.numeric_attribute(name), fixed.numeric_attribute(name)) << name;
  EXPECT_LT(coarse.numeric_attribute("accepted_steps"), fixed.numeric_attribute("accepted_steps") - 10);
  const auto thetas = coarse.array("/steps/theta"), increments = coarse.array("/steps/increment");
  double largest = 0.0;
  for (std::size_t i = 0; i < thetas.size(); ++i) {
    EXPECT_NEAR(std::remainder(thetas[i] - 1.0, 0.01), 0.0, 1e-9) << "step " << i << " at " << thetas[i];
    largest = std::max(largest, increments[i]);
    if (thetas[i] > theta_c) {
      EXPECT_LE(increments[i], 0.01 + 1e-9) << "after theta_c: step " << i;
    }
  }
  EXPECT_GT(largest, 0.05);
  EXPECT_LE(largest, 0.08 + 1e-9);
}

// On an uneven cortex the unfolded branch does not bifurcate: it ends at a limit point, where K is
// singular and beyond which Newton finds no equilibrium near it (the thickness breaks the symmetry
// a pitchfork needs). The search brackets that end (the last state followed, positive definite, and
// the growth it failed at, then bisected); and the perturbed body snaps there, so theta_c, the
// threshold crossed in the snap, is the same growth. T0 = 0.5, A = 0.1 on the study's slab, two
// biquadratic cells across the thinnest cortex: both 1.31514 to 2e-5.
TEST(Onset, TheUnevenCortexSnapsWhereItsUnfoldedBranchEnds) {
  const std::string scene = std::string(GYRIFY_SOURCE_DIR) + "/configs/paper/inhomogeneous.yaml";
  const ProcessResult r =
      run("run " + scene +
          " -o ends.h5 --quiet --set geometry.thickness.base=0.5 --set geometry.thickness.amplitude=0.1"
          " --set mesh.columns=follow_thickness --set mesh.cells_x=0 --set mesh.cells_across=2"
          " --set growth.max_step=0.08 --set growth.stop_after_onset=1 --set output.fields_every=0"
          " --set observables.onset_bracket=2.5e-4 --set observables.compute=[curvature,bifurcation]");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const ResultReader f((work_dir() / "ends.h5").string());
  const double theta_b = f.numeric_attribute("theta_bifurcation"), theta_c = f.numeric_attribute("theta_c");
  const std::string reason = f.string_attribute("theta_bifurcation_reason");
  std::printf("theta_bifurcation = %.6f, theta_c = %.6f: %s\n", theta_b, theta_c, reason.c_str());
  EXPECT_NE(reason.find("limit point"), std::string::npos) << reason;
  EXPECT_LT(f.numeric_attribute("theta_bifurcation_high") - f.numeric_attribute("theta_bifurcation_low"), 2e-4);
  EXPECT_NEAR(theta_c, theta_b, 2e-4);
  const auto counts = f.array("/bifurcation/negative_eigenvalue_count");
  for (double c : counts) EXPECT_EQ(c, 0.0) << "every state followed is positive definite";
}

namespace {

// A point of the study's map (configs/sweeps/phase_map_paper.yaml's settings) run to one step past
// theta_c with theta_bifurcation's search; its onset and the search's result.
struct MapPointOnset {
  int exit_code = -1;
  std::string output, reason;
  double theta_b = 0.0, theta_c = 0.0, theta_b_low = 0.0;
};

MapPointOnset run_map_point(const std::string& name, const std::string& T0, const std::string& A, int cells_across) {
  const std::string scene = std::string(GYRIFY_SOURCE_DIR) + "/configs/paper/inhomogeneous.yaml";
  const ProcessResult r =
      run("run " + scene + " -o " + name + ".h5 --quiet --set geometry.thickness.base=" + T0 +
          " --set geometry.thickness.amplitude=" + A +
          " --set mesh.columns=follow_thickness --set mesh.cells_x=0 --set mesh.cells_across=" +
          std::to_string(cells_across) +
          " --set growth.max_step=0.08 --set growth.stop_after_onset=1 --set output.fields_every=0"
          " --set observables.onset_bracket=2.5e-4 --set observables.compute=[curvature,bifurcation]");
  MapPointOnset p;
  p.exit_code = r.exit_code;
  p.output = r.output;
  if (r.exit_code != 0) return p;
  const ResultReader f((work_dir() / (name + ".h5")).string());
  p.theta_b = f.numeric_attribute("theta_bifurcation");
  p.theta_c = f.numeric_attribute("theta_c");
  p.theta_b_low = f.numeric_attribute("theta_bifurcation_low");
  p.reason = f.string_attribute("theta_bifurcation_reason");
  std::printf("theta_bifurcation = %.6f, theta_c = %.6f: %s\n", p.theta_b, p.theta_c, p.reason.c_str());
  return p;
}

}  // namespace

// A wide trial of the search can converge to an equilibrium of another branch. T0 = 0.4,
// A = 0.2 T0, k = 2: the unfolded branch (noise and contact off, Newton alone, followed in steps of
// 5e-5 and 5e-4) stays positive definite through the steep growth of its fold near theta = 1.307 up
// to 1.312, but the bisection's trial from 1.30875 to 1.309375 lands on a saddle (K indefinite, its
// eigenvalue nearest zero the slab's softest positive mode, 0.00914); bisected against it, the
// search gave theta_bifurcation = 1.309372 with no critical mode, 5e-3 below theta_c. Crossed once
// more from the bracket's lower end, the branch is positive definite there, and the search goes on
// to the branch's real end, the limit point where the perturbed body snaps (theta_c).
TEST(Onset, ABracketEndOnAnotherBranchIsNotTheBifurcation) {
  const MapPointOnset p = run_map_point("detour", "0.4", "0.08", 2);
  ASSERT_EQ(p.exit_code, 0) << p.output;
  EXPECT_NE(p.reason.find("only on another branch"), std::string::npos) << p.reason;
  EXPECT_GT(p.theta_b_low, 1.312) << "past the growth the branch was followed to";
  EXPECT_NEAR(p.theta_c, p.theta_b, 2e-4);
}

// T0 = 0.35, A = 0.1 T0, three biquadratic cells across: followed in steps of 5e-5 with Newton
// alone, the unfolded branch stays positive definite through a steep knee near theta = 1.3236,
// where its fold grows a thousandfold within 2e-4 of growth and then as theta - 1.32355 (an
// imperfect pitchfork), up to its limit point, where the perturbed body snaps. The bisection
// narrowed a bracket onto the knee, and one step across it, from the bracket's lower end, landed
// on the saddle of the other branch beside the knee (K indefinite): theta_bifurcation was
// 1.323633, 0.0094 below theta_c. Crossed in 16 steps, the branch is followed through the knee,
// and the search goes on to the limit point (1.333144).
TEST(Onset, AKneeOfTheUnfoldedBranchIsNotItsLossOfStability) {
  const MapPointOnset p = run_map_point("knee", "0.35", "0.035", 3);
  ASSERT_EQ(p.exit_code, 0) << p.output;
  EXPECT_NE(p.reason.find("ends at a limit point"), std::string::npos) << p.reason;
  EXPECT_GT(p.theta_b_low, 1.33) << "past the knee near 1.3236";
  EXPECT_NEAR(p.theta_c, p.theta_b, 5e-4);
}
