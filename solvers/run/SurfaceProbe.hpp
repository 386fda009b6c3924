// The observables of one accepted state (docs/observables.md): the top surface and the
// gray/white interface gathered to rank 0 and broadcast, then measured on every rank, each
// taking its share of the costly loops (engine/observables/StepObservables.hpp). Collective.
#pragma once

#include <cstddef>

#include "engine/dofs/RootGather.hpp"
#include "engine/mesh/SlabMesh.hpp"
#include "engine/observables/StepObservables.hpp"

namespace gyrify {

class SurfaceProbe {
 public:
  SurfaceProbe(const SlabMesh& mesh, const DofMap& dofs, const ObservablesSpec& spec);
  // Collective; every rank returns the same observations.
  StepObservations observe(const Vector& u) const;

 private:
  const SlabMesh& mesh_;
  const ObservablesSpec& spec_;
  RCP<const Comm> comm_;
  RootGather gather_;
  std::size_t surface_size_;
  SurfaceShare share_;
};

}  // namespace gyrify
