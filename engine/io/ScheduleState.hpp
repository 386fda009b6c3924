// Where a run's growth schedule stands after an accepted step: what a step reports, what the
// continuation returns, what a checkpoint stores and what a resumed run starts from (one struct
// for all four, so nothing is converted by hand). Plain values: no Trilinos, no HDF5.
#pragma once

namespace gyrify {

struct ScheduleState {
  double last_theta = 1.0;      // the last accepted growth
  double next_increment = 0.0;  // the growth increment the next step takes
  int steps = 0;                // accepted steps so far
  int total_cuts = 0;           // step cuts so far
};

}  // namespace gyrify
