// Random perturbation forces along y on gray-matter nodes (docs/physics.md, Loading and boundary conditions):
//   f_y(n) = A_n * xi_n * E_GM / T0,   xi_n uniform in [-a, a),
// with A_n the lumped reference area of node n over the gray cells around it (area/4 per cell)
// and xi_n drawn from a counter-based generator keyed by (seed, global node id) — the same
// field on any number of ranks. Drawn once per run, or per growth step with redraw_each_step.
// Dead load: W_pert = -sum_n f_y(n) u_y(n), R_pert = -f, no Jacobian contribution.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/assembly/AssemblyTerm.hpp"
#include "engine/dofs/DofMap.hpp"

namespace gyrify {

class PerturbationTerm : public AssemblyTerm {
 public:
  PerturbationTerm(const DofMap& dofs, const Scene& scene);

  std::string name() const override { return "noise"; }
  double energy(const AssemblyState& s) const override;
  bool add_residual(const AssemblyState& s, double* r) const override;
  void add_jacobian(const AssemblyState&, CrsMatrix&) const override {}

  // The force on the k-th loaded node at growth step `step`.
  double force(std::size_t k, int step) const;

 private:
  struct LoadedNode {
    std::uint64_t node;  // global mesh node id (the generator's key)
    int lid_y;           // owned-map LID of its y DOF
    double scale;        // A_n * E_GM / T0
  };
  std::vector<LoadedNode> nodes_;
  double amplitude_;
  std::uint64_t seed_;
  bool redraw_;
};

}  // namespace gyrify
