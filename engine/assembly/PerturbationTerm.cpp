#include "engine/assembly/PerturbationTerm.hpp"

#include <map>

#include <Tpetra_Map.hpp>

#include "engine/assembly/CounterRandom.hpp"
#include "engine/assembly/QuadElement.hpp"
#include "engine/scene/Scales.hpp"

namespace gyrify {

PerturbationTerm::PerturbationTerm(const DofMap& dofs, const Scene& scene)
    : amplitude_(scene.effects.noise.amplitude),
      seed_(scene.effects.noise.seed),
      redraw_(scene.effects.noise.redraw_each_step) {
  const SlabMesh& mesh = dofs.mesh();
  std::map<std::int64_t, double> area;  // owned gray nodes -> lumped area
  for (std::int64_t c : dofs.local_cells()) {
    if (mesh.cell_region(c) != Region::Gray) continue;
    const double quarter = 0.25 * quad_area(mesh.cell_coords(c));
    for (auto n : mesh.cell_nodes(c))
      if (dofs.owns(n)) area[n] += quarter;
  }
  const double force_scale = Scales::of(scene).load();
  const Map& owned = *dofs.owned_map();
  for (const auto& [n, a] : area)
    nodes_.push_back({std::uint64_t(n), owned.getLocalElement(dofs.dof(n, 1)), a * force_scale});
}

double PerturbationTerm::force(std::size_t k, int step) const {
  const LoadedNode& n = nodes_[k];
  const double xi = amplitude_ * (2.0 * counter_uniform(seed_, n.node, redraw_ ? std::uint64_t(step) : 0) - 1.0);
  return n.scale * xi;
}

double PerturbationTerm::energy(const AssemblyState& s) const {
  double W = 0.0;
  for (std::size_t k = 0; k < nodes_.size(); ++k) W -= force(k, s.step) * s.u[nodes_[k].lid_y];
  return W;
}

bool PerturbationTerm::add_residual(const AssemblyState& s, double* r) const {
  for (std::size_t k = 0; k < nodes_.size(); ++k) r[nodes_[k].lid_y] -= force(k, s.step);
  return true;
}

}  // namespace gyrify
