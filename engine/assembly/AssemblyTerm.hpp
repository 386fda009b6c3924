// One additive piece of the discrete energy W(u) and of its derivatives R = dW/du, K = dR/du.
// The Assembler is the sum of the terms a scene enables; a term that is not enabled is never
// constructed, so it allocates nothing and costs nothing in the Newton loop.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/dofs/TpetraTypes.hpp"

namespace gyrify {

// The parameter of the discrete problem W(u; theta): the growth of the gray matter, and the
// growth-step counter (for fields redrawn at every step). Held by the model evaluator
// (solvers/SlabModelEvaluator.hpp); every evaluation is given it.
struct Growth {
  double theta = 1.0;
  int step = 0;
};

struct AssemblyState {
  const double* u = nullptr;        // displacement on the overlap map (owned DOFs first, then ghosts)
  const Vector* owned_u = nullptr;  // the same state on the owned map (for non-local terms)
  double theta = 1.0;               // Growth::theta
  int step = 0;                     // Growth::step
};

// The terms beyond the growing elastic body that a scene enables (engine/effects/SceneTerms.hpp).
class AssemblyTerm;
using AssemblyTerms = std::vector<std::unique_ptr<AssemblyTerm>>;

class AssemblyTerm {
 public:
  virtual ~AssemblyTerm() = default;
  virtual std::string name() const = 0;
  // This rank's share of the term's energy (each contribution counted on exactly one rank).
  virtual double energy(const AssemblyState& s) const = 0;
  // Adds dW/du to r (owned DOFs, local indices of the owned map). Returns false if the state is
  // outside the term's domain (an inverted cell); the affected rows are then set to +infinity so
  // that every norm of the residual is infinite and line searches step back.
  virtual bool add_residual(const AssemblyState& s, double* r) const = 0;
  // Adds d2W/du2 into K (rows: owned DOFs; K is between resumeFill and fillComplete).
  virtual void add_jacobian(const AssemblyState& s, CrsMatrix& K) const = 0;
  // Node pairs (global mesh ids) this term may couple beyond the cells' own couplings, for the
  // Jacobian's graph at state s. Terms that couple only within cells add nothing.
  virtual void add_couplings(const AssemblyState& s, std::vector<std::pair<std::int64_t, std::int64_t>>& out) const {
    (void)s;
    (void)out;
  }
};

}  // namespace gyrify
