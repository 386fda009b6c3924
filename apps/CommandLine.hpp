// Arguments of `gyrify run` and `gyrify check`:
//   SCENE.yaml [-o OUT.h5] [--set key.path=value ...] [--from RESULT.h5 | --resume] [--quiet]
//   [--max-memory SIZE]
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace gyrify {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct RunArguments {
  std::string scene_path;
  std::string output_path;  // default: the scene's file name with .h5, in the current folder
  std::vector<std::string> overrides;
  std::string initial_state;  // --from RESULT.h5: start from its last stored field and growth
  bool resume = false;        // --resume: continue from OUT.h5.checkpoint when there is one
  bool quiet = false;
  double max_memory = 0.0;  // --max-memory SIZE (bytes; 0: what the machine has available)
};

RunArguments parse_run_arguments(const std::vector<std::string>& args);

}  // namespace gyrify
