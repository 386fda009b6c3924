// Collects a distributed displacement onto rank 0 in global mesh order (2 values per node,
// clamped bottom nodes included as 0), so the result file is the same for any number of ranks;
// or only the displacement of chosen free nodes (the top surface and the interface, for the
// observables). Also spreads a full field back.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/dofs/DofMap.hpp"

namespace gyrify {

class RootGather {
 public:
  // Gathers every node.
  explicit RootGather(const DofMap& dofs);
  // Gathers only these free nodes, in this order.
  RootGather(const DofMap& dofs, const std::vector<std::int64_t>& nodes);

  // Collective. Returns 2 values per gathered node on rank 0 and an empty vector elsewhere.
  std::vector<double> displacement(const Vector& u) const;
  // The inverse of the full gather, local: sets the owned entries of u from a full field (2 per
  // mesh node) that every rank holds.
  void scatter(const std::vector<double>& full, Vector& u) const;

 private:
  const DofMap& dofs_;
  bool all_nodes_;
  RCP<const Map> root_map_;
  RCP<const Import> import_;
};

}  // namespace gyrify
