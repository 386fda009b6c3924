// The stress fields of one stored state (docs/observables.md, Stress fields): the stress state at
// the centre of every cell, evaluated by the ranks on the cells they count
// (Assembler::cell_stresses) and gathered to rank 0 in global cell order (CellGather), so the
// fields are the same for any number of ranks. Collective.
#pragma once

#include "engine/assembly/Assembler.hpp"
#include "engine/dofs/CellGather.hpp"
#include "engine/io/ResultFile.hpp"

namespace gyrify {

class StressProbe {
 public:
  explicit StressProbe(const Assembler& assembler);
  // Collective; the fields on rank 0, empty elsewhere.
  StressFields observe(const Vector& u, const Growth& g) const;

 private:
  const Assembler& assembler_;
  CellGather gather_;
};

}  // namespace gyrify
