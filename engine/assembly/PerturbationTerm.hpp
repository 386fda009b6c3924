// The perturbation that seeds the folds, as a dead load (docs/physics.md, Loading and boundary
// conditions): W_pert = -sum_n f_y(n) u_y(n), R_pert = -f, no Jacobian contribution, with the
// nodal forces f of the scene's kind (engine/assembly/PerturbationField.hpp). They are computed
// once per run, or once per growth step with redraw_each_step.
#pragma once

#include <vector>

#include "engine/assembly/AssemblyTerm.hpp"
#include "engine/assembly/PerturbationField.hpp"
#include "engine/io/ResultSchema.hpp"

namespace gyrify {

class PerturbationTerm : public AssemblyTerm {
 public:
  PerturbationTerm(const DofMap& dofs, const Scene& scene);

  std::string name() const override { return schema::term::noise; }
  double energy(const AssemblyState& s) const override;
  bool add_residual(const AssemblyState& s, double* r) const override;
  void add_jacobian(const AssemblyState&, CrsMatrix&) const override {}

 private:
  // The forces at growth step `step` (recomputed only when the field is redrawn and the step changed).
  const std::vector<NodalForce>& forces(int step) const;

  const DofMap& dofs_;  // outlives the term, as the Assembler's
  const Scene scene_;
  mutable std::vector<NodalForce> forces_;
  mutable int step_ = 0;
};

}  // namespace gyrify
