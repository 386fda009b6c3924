#include "engine/assembly/PerturbationTerm.hpp"

namespace gyrify {

PerturbationTerm::PerturbationTerm(const DofMap& dofs, const Scene& scene)
    : dofs_(dofs), scene_(scene), forces_(perturbation_forces(dofs, scene, 0)) {}

const std::vector<NodalForce>& PerturbationTerm::forces(int step) const {
  if (scene_.effects.noise.redraw_each_step && step != step_) {
    forces_ = perturbation_forces(dofs_, scene_, step);
    step_ = step;
  }
  return forces_;
}

double PerturbationTerm::energy(const AssemblyState& s) const {
  double W = 0.0;
  for (const NodalForce& n : forces(s.step)) W -= n.f_y * s.u[n.lid_y];
  return W;
}

bool PerturbationTerm::add_residual(const AssemblyState& s, double* r) const {
  for (const NodalForce& n : forces(s.step)) r[n.lid_y] -= n.f_y;
  return true;
}

}  // namespace gyrify
