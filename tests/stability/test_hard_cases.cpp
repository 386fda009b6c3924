// The hard cases of configs/stability/ (docs/stability.md): each runs its whole growth schedule
// (step cutting allowed) and must satisfy at every accepted step: residual below the Newton
// tolerance, nothing NaN or Inf, det F > 0 at every quadrature point, every Newton iterate of a
// line-search solve lowering ||R|| (the merit its backtracking works on), and with contact on
// no self-intersection of the top surface (the independent segment check of
// engine/observables/SelfIntersection). Cases that must end otherwise say so below. Every case
// runs with each element order (mesh.order 1 and 2): the same cells, and for order 2 the
// biquadratic elements on them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <tuple>

#include "engine/io/ResultFile.hpp"
#include "tests/integration/GyrifyProcess.hpp"
#include "tests/stability/Invariants.hpp"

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

using OrderedCase = std::tuple<HardCase, int>;  // the case, mesh.order

std::string case_name(const HardCase& c, int order) {
  return std::string(c.name) + (order == 1 ? "" : "_order" + std::to_string(order));
}

class HardCases : public ::testing::TestWithParam<OrderedCase> {};

TEST_P(HardCases, StayNumericallyStable) {
  const HardCase& c = std::get<0>(GetParam());
  const int order = std::get<1>(GetParam());
  const std::string scene = std::string(GYRIFY_SOURCE_DIR) + "/configs/stability/" + c.name + ".yaml";
  const std::string name = case_name(c, order), out = name + ".h5";
  const ProcessResult r =
      run("run " + scene + " -o " + out + " --set mesh.order=" + std::to_string(order) + " --quiet");
  const ResultReader f((work_dir() / out).string());
  print_summary(name.c_str(), f);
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

std::string test_name(const ::testing::TestParamInfo<OrderedCase>& info) {
  return case_name(std::get<0>(info.param), std::get<1>(info.param));
}

}  // namespace

// The impossible tolerance cuts its steps down to growth.min_step before it fails: 3 minutes on
// biquadratic cells, so that order runs in the slow label.
#ifdef GYRIFY_SLOW_CASES
INSTANTIATE_TEST_SUITE_P(Slow, HardCases,
                         ::testing::Combine(::testing::Values(HardCase{"thin_uneven"}, HardCase{"deep_sulci"}),
                                            ::testing::Values(1, 2)),
                         test_name);
INSTANTIATE_TEST_SUITE_P(SlowFailing, HardCases,
                         ::testing::Values(OrderedCase{HardCase{"impossible_tolerance", false}, 2}), test_name);
#else
INSTANTIATE_TEST_SUITE_P(
    Stability, HardCases,
    ::testing::Combine(::testing::Values(HardCase{"contact_on"}, HardCase{"contact_off", true, true},
                                         HardCase{"deep_sulci_contact_off", true, true}, HardCase{"coarsest_mesh"},
                                         HardCase{"perfect_bifurcation", true, false, true},
                                         HardCase{"stiffness_ratio_1"}, HardCase{"stiffness_ratio_10"}),
                       ::testing::Values(1, 2)),
    test_name);
INSTANTIATE_TEST_SUITE_P(StabilityFailing, HardCases,
                         ::testing::Values(OrderedCase{HardCase{"impossible_tolerance", false}, 1}), test_name);
#endif
