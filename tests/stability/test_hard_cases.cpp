// The hard cases of configs/stability/ (docs/stability.md): each runs its whole growth schedule
// (step cutting allowed) and must satisfy at every accepted step: residual below the Newton
// tolerance, nothing NaN or Inf, det F > 0 at every quadrature point, every Newton iterate of a
// line-search solve lowering ||R|| (the merit its backtracking works on), and with contact on
// no self-intersection of the top surface (the independent segment check of
// engine/observables/SelfIntersection). Cases that must end otherwise say so below.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

#include "engine/io/ResultFile.hpp"
#include "tests/integration/GyrifyProcess.hpp"

using gyrify::ResultReader;
using namespace gyrify_test;

namespace {

struct HardCase {
  const char* name;       // configs/stability/<name>.yaml
  bool converges = true;  // false: must stop with "failed at theta = ..."
  bool crosses = false;   // true: contact off, the surface must cross itself
  bool switches = false;  // true: no perturbation; branch switching must make it fold
};

// gtest prints a parameter with this (ctest's test list too).
void PrintTo(const HardCase& c, std::ostream* os) { *os << c.name; }

void print_summary(const std::string& name, const ResultReader& f) {
  const auto n = f.step_series("newton_iterations"), k = f.step_series("linear_iterations"), c = f.step_series("cuts");
  double newton = 0, krylov = 0, cuts = 0;
  for (std::size_t i = 0; i < n.size(); ++i) newton += n[i], krylov += k[i], cuts += c[i];
  std::printf("%s: %s, %zu steps, %g cuts, %g Newton, %g Krylov, %.1f s\n", name.c_str(), f.status().c_str(), n.size(),
              cuts, newton, krylov, f.timings().at("total"));
}

// The invariants of every accepted step (see the file comment).
void expect_invariants(const ResultReader& f, bool contact_must_hold) {
  const auto theta = f.step_series("theta");
  ASSERT_FALSE(theta.empty());
  for (const char* name : {"theta", "residual_norm", "energy", "min_det_F", "mean_sq_curvature", "contour_length",
                           "mean_thickness", "newton_iterations"}) {
    for (double v : f.step_series(name)) ASSERT_TRUE(std::isfinite(v)) << name;
  }
  // The mean wavelength of an exactly flat surface (zero spectrum) is undefined, NaN by
  // definition; anywhere else it must be finite.
  const auto c2 = f.step_series("mean_sq_curvature"), wavelength = f.step_series("mean_wavelength");
  for (std::size_t s = 0; s < theta.size(); ++s)
    if (c2[s] > 0.0) {
      EXPECT_TRUE(std::isfinite(wavelength[s])) << "mean_wavelength at theta " << theta[s];
    }
  for (double d : f.step_series("min_det_F")) EXPECT_GT(d, 0.0);
  for (std::size_t k = 0; k < f.field_thetas().size(); ++k)
    for (double v : f.displacement(k)) ASSERT_TRUE(std::isfinite(v)) << "stored field " << k;

  const double abs_tol = f.numeric_attribute("newton_tolerance");
  const double rel_tol = f.numeric_attribute("newton_rel_tolerance");
  const auto step = f.array("/newton/step"), residual = f.array("/newton/residual");
  const auto by_ptc = f.step_series("converged_by_pseudo_transient");
  for (std::size_t s = 0; s < theta.size(); ++s) {
    std::vector<double> r;
    for (std::size_t i = 0; i < step.size(); ++i)
      if (step[i] == double(s)) r.push_back(residual[i]);
    ASSERT_FALSE(r.empty()) << "step " << s;
    EXPECT_LE(r.back(), std::max(abs_tol, rel_tol * r.front()) * (1 + 1e-12)) << "step " << s;
    if (by_ptc[s] == 0.0) {
      for (std::size_t i = 1; i < r.size(); ++i)
        EXPECT_LT(r[i], r[i - 1]) << "step " << s << " (theta " << theta[s] << "), iterate " << i;
    }
  }
  if (contact_must_hold) {
    for (double crossings : f.step_series("self_intersections")) EXPECT_EQ(crossings, 0.0);
  }
}

class HardCases : public ::testing::TestWithParam<HardCase> {};

TEST_P(HardCases, StayNumericallyStable) {
  const HardCase& c = GetParam();
  const std::string scene = std::string(GYRIFY_SOURCE_DIR) + "/configs/stability/" + c.name + ".yaml";
  const std::string out = std::string(c.name) + ".h5";
  const ProcessResult r = run("run " + scene + " -o " + out + " --quiet");
  const ResultReader f((work_dir() / out).string());
  print_summary(c.name, f);
  if (c.converges) {
    ASSERT_EQ(r.exit_code, 0) << r.output;
    ASSERT_EQ(f.status(), "converged");
  } else {
    // A clean failure: exit 3, the status names the growth, the file is complete (renamed
    // from .partial) and holds the last converged state.
    ASSERT_EQ(r.exit_code, 3) << r.output;
    ASSERT_EQ(f.status().rfind("failed at theta = ", 0), 0u) << f.status();
    EXPECT_FALSE(fs::exists(work_dir() / (out + ".partial")));
    const auto stored = f.field_thetas();
    ASSERT_FALSE(stored.empty());
    EXPECT_DOUBLE_EQ(stored.back(), f.numeric_attribute("last_converged_theta"));
    EXPECT_DOUBLE_EQ(stored.back(), f.step_series("theta").back());
    EXPECT_LT(stored.back(), std::stod(f.status().substr(18)));
    EXPECT_EQ(f.displacement(stored.size() - 1).size(), f.mesh().nodes.size());
  }
  const bool contact_on = f.string_attribute("effect_contact") == "on";
  expect_invariants(f, contact_on);
  if (c.switches) {
    const auto switched = f.step_series("branch_switched");
    EXPECT_GT(*std::max_element(switched.begin(), switched.end()), 0.0);
    EXPECT_TRUE(std::isfinite(f.numeric_attribute("theta_c"))) << "the perfect slab must fold";
  }
  if (c.crosses) {
    ASSERT_FALSE(contact_on);
    const auto x = f.step_series("self_intersections");
    EXPECT_GT(*std::max_element(x.begin(), x.end()), 0.0) << "without contact the fold walls must cross";
  }
}

std::string case_name(const ::testing::TestParamInfo<HardCase>& info) { return info.param.name; }

}  // namespace

#ifdef GYRIFY_SLOW_CASES
INSTANTIATE_TEST_SUITE_P(Slow, HardCases, ::testing::Values(HardCase{"thin_uneven"}, HardCase{"deep_sulci"}),
                         case_name);
#else
INSTANTIATE_TEST_SUITE_P(Stability, HardCases,
                         ::testing::Values(HardCase{"contact_on"}, HardCase{"contact_off", true, true},
                                           HardCase{"deep_sulci_contact_off", true, true},
                                           HardCase{"impossible_tolerance", false}, HardCase{"coarsest_mesh"},
                                           HardCase{"perfect_bifurcation", true, false, true},
                                           HardCase{"stiffness_ratio_1"}, HardCase{"stiffness_ratio_10"}),
                         case_name);
#endif
