// The subcommands of the gyrify program. Each returns the process exit code.
#pragma once

#include <string>
#include <vector>

#include "engine/io/ResultSchema.hpp"

namespace gyrify {

// The exit codes shared by the subcommands are in the result schema (sweeps read them too).
using schema::ExitCode;
using schema::kExitConverged;
using schema::kExitFailed;
using schema::kExitIncomplete;
using schema::kExitInterrupted;
using schema::kExitUsage;

int run_command(const std::vector<std::string>& args);
int check_command(const std::vector<std::string>& args);
int stability_command(const std::vector<std::string>& args);
// `gyrify stability --bilayer ...` (called by stability_command; `root`: rank 0, which computes).
int bilayer_stability_command(const std::vector<std::string>& args, bool root);
// Not an MPI program except for `sweep task` (the caller sets MPI up for that one only).
int sweep_command(const std::vector<std::string>& args);

}  // namespace gyrify
