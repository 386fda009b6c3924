// One simulation of a scene through its growth schedule into one result file: what `gyrify run`
// and a sweep's task (`gyrify sweep task`) both do. Collective over the MPI ranks.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "engine/scene/Scene.hpp"

namespace gyrify {

struct SimulationRequest {
  Scene scene;
  std::string output_path;
  std::string initial_state;  // --from RESULT.h5 (empty: the flat state)
  bool resume = false;        // continue from <output>.checkpoint when there is one
  bool quiet = false;
  double max_memory = 0.0;                        // bytes the run may use (0: what the machine has available)
  std::map<std::string, std::string> provenance;  // added to the result's attributes
  std::vector<std::string> inputs;                // more files the run reads (a sweep file)
};

// Returns the process exit code (Commands.hpp): converged, failed or interrupted (after writing
// the checkpoint, for a requeue); usage when the output or the initial state cannot be used
// (the output path is checked before anything is computed: engine/io/OutputPath.hpp).
int run_simulation(const SimulationRequest& request);

}  // namespace gyrify
