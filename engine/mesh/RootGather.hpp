// Collects a distributed displacement onto rank 0 (and spreads one back) in global mesh order (2 values per node,
// clamped bottom nodes included as 0), so the result file is the same for any number of ranks.
#pragma once

#include <vector>

#include "engine/mesh/DofMap.hpp"

namespace gyrify {

class RootGather {
 public:
  explicit RootGather(const DofMap& dofs);
  // Collective. Returns the full field on rank 0 and an empty vector elsewhere.
  std::vector<double> displacement(const Vector& u) const;
  // The inverse, local: sets the owned entries of u from a full field (2 per mesh node) that
  // every rank holds.
  void scatter(const std::vector<double>& full, Vector& u) const;

 private:
  const DofMap& dofs_;
  RCP<const Map> root_map_;
  RCP<const Import> import_;
};

}  // namespace gyrify
