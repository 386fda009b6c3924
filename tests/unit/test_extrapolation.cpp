// Extrapolation to the refined mesh (jobs/Extrapolation.hpp) on sequences with known limits.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "jobs/Extrapolation.hpp"

using namespace gyrify;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

// v = 1 + 0.5 h^2 - 0.3 h^3 on h = 0.4 .. 0.05: Richardson through the finest three, order near 2,
// the error estimate (the change from the coarser three) covers the true error.
TEST(Extrapolation, RichardsonFindsTheOrderAndTheLimit) {
  std::vector<double> h{0.4, 0.2, 0.1, 0.05}, v;
  for (double x : h) v.push_back(1.0 + 0.5 * x * x - 0.3 * x * x * x);
  const Extrapolated e = extrapolate(h, v);
  EXPECT_EQ(e.method, ExtrapolationMethod::richardson);
  EXPECT_NEAR(e.order, 2.0, 0.15);  // 1.89: the h^3 term still counts at h = 0.2
  EXPECT_NEAR(e.value, 1.0, 1e-4);
  EXPECT_GE(e.error, std::abs(e.value - 1.0));
  EXPECT_LT(e.error, std::abs(v.back() - 1.0));  // better than the finest mesh's own error
}

// A pure power law with a non-constant refinement ratio is reproduced exactly.
TEST(Extrapolation, ExactForAPowerLawOnUnevenMeshes) {
  std::vector<double> h{0.3, 0.17, 0.08}, v;
  for (double x : h) v.push_back(2.5 - 4.0 * std::pow(x, 1.5));
  const Extrapolated e = extrapolate(h, v);
  EXPECT_EQ(e.method, ExtrapolationMethod::richardson);
  EXPECT_NEAR(e.order, 1.5, 1e-9);
  EXPECT_NEAR(e.value, 2.5, 1e-9);
  EXPECT_NEAR(e.error, std::abs(e.value - v.back()), 1e-12);  // three values: the correction itself
}

TEST(Extrapolation, OrderAndInputDoNotDependOnTheOrderOfTheValues) {
  const Extrapolated a =
      extrapolate({0.3, 0.17, 0.08},
                  {2.5 - 4.0 * std::pow(0.3, 1.5), 2.5 - 4.0 * std::pow(0.17, 1.5), 2.5 - 4.0 * std::pow(0.08, 1.5)});
  const Extrapolated b =
      extrapolate({0.08, 0.3, 0.17},
                  {2.5 - 4.0 * std::pow(0.08, 1.5), 2.5 - 4.0 * std::pow(0.3, 1.5), 2.5 - 4.0 * std::pow(0.17, 1.5)});
  EXPECT_EQ(a.value, b.value);
  EXPECT_EQ(a.order, b.order);
  EXPECT_THROW(extrapolate({0.1, 0.1}, {1.0, 2.0}), std::invalid_argument);
}

// Not monotone (or only two values): the study's linear extrapolation, with an error at least the
// correction; values that are NaN are left out; one value is not extrapolated.
TEST(Extrapolation, LinearWhenNotMonotoneAndNoneForOneValue) {
  const Extrapolated osc = extrapolate({0.4, 0.2, 0.1}, {1.3, 1.2, 1.25});
  EXPECT_EQ(osc.method, ExtrapolationMethod::linear);
  EXPECT_TRUE(std::isnan(osc.order));
  EXPECT_GE(osc.error, std::abs(osc.value - 1.25));

  const Extrapolated two = extrapolate({0.2, 0.1, 0.05}, {1.4, kNaN, 1.2});
  EXPECT_EQ(two.method, ExtrapolationMethod::linear);
  EXPECT_NEAR(two.value, 1.2 - (1.4 - 1.2) / 3.0, 1e-12);  // the line through both, at h = 0
  EXPECT_NEAR(two.error, (1.4 - 1.2) / 3.0, 1e-12);

  const Extrapolated one = extrapolate({0.2, 0.1}, {kNaN, 1.7});
  EXPECT_EQ(one.method, ExtrapolationMethod::none);
  EXPECT_EQ(one.value, 1.7);
  EXPECT_TRUE(std::isnan(one.error));
  EXPECT_TRUE(std::isnan(extrapolate({0.2}, {kNaN}).value));
}
