// The shift mu of an assembled W = K(u) + mu M, carried by the matrix itself (as Teuchos extra
// data on its RCP node, which every RCP to it shares): the model evaluator labels each W it
// assembles, and the direct route's factorisation stamps what it factored with the label
// (solvers/SymmetricFactorization.hpp), so that nothing has to remember what was assembled last.
#pragma once

#include <limits>

#include <Teuchos_RCP.hpp>

#include "engine/dofs/TpetraTypes.hpp"

namespace gyrify {

inline constexpr const char* kTangentShiftLabel = "gyrify tangent shift";

inline void label_tangent_shift(const RCP<CrsMatrix>& W, double shift) {
  RCP<CrsMatrix> labelled = W;
  Teuchos::set_extra_data(shift, kTangentShiftLabel, Teuchos::inOutArg(labelled), Teuchos::POST_DESTROY, false);
}

// NaN for a matrix never labelled (a copy on another RCP node, say): its factorisation is then
// never taken for one of the plain tangent (FactorizationStamp::plain_tangent_since).
inline double tangent_shift(const RCP<const CrsMatrix>& W) {
  const Teuchos::Ptr<const double> shift = Teuchos::get_optional_extra_data<double>(W, kTangentShiftLabel);
  return shift.is_null() ? std::numeric_limits<double>::quiet_NaN() : *shift;
}

}  // namespace gyrify
