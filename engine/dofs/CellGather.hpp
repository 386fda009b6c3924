// Collects values per cell onto rank 0 in global cell order, so the result file is the same for
// any number of ranks: each rank gives the values of the cells it counts (DofMap::counted_cells,
// in that order; every cell is counted by exactly one rank).
#pragma once

#include <cstddef>
#include <vector>

#include "engine/dofs/DofMap.hpp"

namespace gyrify {

class CellGather {
 public:
  explicit CellGather(const DofMap& dofs);

  // Collective. `counted` holds `per_cell` values for each counted cell (row-major); returns
  // per_cell values for every mesh cell, row-major in global cell order, on rank 0 and an empty
  // vector elsewhere.
  std::vector<double> gather(const std::vector<double>& counted, std::size_t per_cell) const;

 private:
  const DofMap& dofs_;
  RCP<const Map> counted_map_, root_map_;
  RCP<const Import> import_;
};

}  // namespace gyrify
