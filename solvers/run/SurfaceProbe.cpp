#include "solvers/run/SurfaceProbe.hpp"

#include <Teuchos_CommHelpers.hpp>

namespace gyrify {

SurfaceProbe::SurfaceProbe(const SlabMesh& mesh, const DofMap& dofs, const ObservablesSpec& spec)
    : mesh_(mesh),
      spec_(spec),
      comm_(dofs.comm()),
      gather_(dofs, surface_nodes(mesh)),
      surface_size_(surface_nodes(mesh).size()) {
  share_.part = std::size_t(comm_->getRank());
  share_.parts = std::size_t(comm_->getSize());
  share_.sum = [comm = comm_](std::vector<double>& v) {
    std::vector<double> total(v.size());
    Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, int(v.size()), v.data(), total.data());
    v.swap(total);
  };
}

StepObservations SurfaceProbe::observe(const Vector& u) const {
  std::vector<double> surface = gather_.displacement(u);  // collective
  surface.resize(2 * surface_size_);
  Teuchos::broadcast(*comm_, 0, int(surface.size()), surface.data());
  return observe_surface(mesh_, spec_, surface, share_);  // collective
}

}  // namespace gyrify
