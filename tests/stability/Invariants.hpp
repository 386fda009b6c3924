// What every run of a hard case or of a shipped scene must satisfy at every accepted step
// (tests/stability/): residual below the Newton tolerance, nothing NaN or Inf, det F > 0 at every
// quadrature point, every Newton iterate of a line-search solve lowering ||R|| (the merit its
// backtracking works on), and with contact on no self-intersection of the top surface (the
// independent segment check of engine/observables/SelfIntersection).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/io/ResultFile.hpp"

namespace gyrify_test {

using gyrify::ResultReader;

inline void print_summary(const std::string& name, const ResultReader& f) {
  const auto n = f.step_series("newton_iterations"), k = f.step_series("linear_iterations"), c = f.step_series("cuts");
  double newton = 0, krylov = 0, cuts = 0;
  for (std::size_t i = 0; i < n.size(); ++i) newton += n[i], krylov += k[i], cuts += c[i];
  std::printf("%s: %s, %zu steps, %g cuts, %g Newton, %g Krylov, %.1f s\n", name.c_str(), f.status().c_str(), n.size(),
              cuts, newton, krylov, f.timings().at("total"));
}

// The invariants of every accepted step (see the file comment).
inline void expect_invariants(const ResultReader& f, bool contact_must_hold) {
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
  const auto by_ptc = f.step_series("converged_by_descent");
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

}  // namespace gyrify_test
