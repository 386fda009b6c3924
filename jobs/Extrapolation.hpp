// A quantity computed on several meshes, extrapolated to the infinitely refined mesh
// (docs/accuracy.md). With the values v_k on meshes of cell size h_k (coarse to fine):
//   richardson: when the finest three converge monotonically (their two differences of one sign),
//               v(h) = v_inf + C h^p through those three, the observed
//               order p from (v1 - v2) / (v2 - v3) = (h1^p - h2^p) / (h2^p - h3^p), kept in
//               [kMinOrder, kMaxOrder]. Its error: the change of v_inf when the next-coarser three
//               give it instead (when they too converge monotonically), at least a tenth of the
//               correction |v_inf - v3|; with only three values, the correction itself.
//   linear:     otherwise, with two or more values (the study's rule): the least-squares line
//               v = v_inf + c h; its error is the larger of the intercept's standard error and
//               the correction |v_inf - v_finest|.
//   none:       a single value: v_inf = it, error NaN.
// Values that are not finite (a run that did not reach the quantity) are left out.
#pragma once

#include <vector>

#include "engine/io/ResultSchema.hpp"

namespace gyrify {

using schema::ExtrapolationMethod;

inline constexpr double kMinOrder = 0.25, kMaxOrder = 8.0;

struct Extrapolated {
  double value = 0.0;  // v_inf (NaN without any finite value)
  double error = 0.0;  // estimated |v_inf - the converged value| (NaN when unknown)
  double order = 0.0;  // observed order p (NaN unless richardson)
  ExtrapolationMethod method = ExtrapolationMethod::none;
};

// h and v of equal length, in any order; throws std::invalid_argument for two finite values at one h.
Extrapolated extrapolate(const std::vector<double>& h, const std::vector<double>& v);

}  // namespace gyrify
