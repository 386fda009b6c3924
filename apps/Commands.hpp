// The subcommands of the gyrify program. Each returns the process exit code.
#pragma once

#include <string>
#include <vector>

namespace gyrify {

// Exit codes shared by the subcommands.
enum ExitCode : int {
  kExitConverged = 0,
  kExitUsage = 2,       // bad command line or invalid scene: nothing was computed
  kExitFailed = 3,      // a step would not converge, or the computation failed (memory, disk, a library)
  kExitInterrupted = 4  // a signal stopped the run; the result file says where
};

int run_command(const std::vector<std::string>& args);
int check_command(const std::vector<std::string>& args);
int stability_command(const std::vector<std::string>& args);
// Not an MPI program except for `sweep task` (the caller sets MPI up for that one only).
int sweep_command(const std::vector<std::string>& args);

}  // namespace gyrify
