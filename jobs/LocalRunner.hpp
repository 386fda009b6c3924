// Runs a sweep's points on this machine, `jobs` at a time, each as
//   mpirun -np <ranks> --bind-to none <gyrify> sweep task SWEEP.yaml --index <i>
// (GYRIFY_MPIEXEC replaces "mpirun"), its output appended to the point's .log file. Points that
// are done are skipped, interrupted ones resume from their checkpoints, failed ones are rerun
// only with retry_failed. SIGINT or SIGTERM to the runner asks every running point to checkpoint
// (SIGUSR1, which mpirun forwards to its ranks) and waits for them; if the runner itself is
// killed, its children get SIGUSR1 from the kernel (PR_SET_PDEATHSIG).
#pragma once

#include <string>
#include <vector>

#include "jobs/SweepPoints.hpp"

namespace gyrify {

struct LocalRunOptions {
  int jobs = 1;
  bool retry_failed = false;
  bool quiet = false;      // no progress display (also when stderr is not a terminal)
  std::string program;     // the gyrify executable
  std::string sweep_path;  // the sweep file, as the tasks are to read it
};

// Returns schema::kExitConverged when every point is done, kExitFailed when some failed (or
// ended without a result), kExitInterrupted when interrupted (the running points checkpoint, the
// queued ones stay pending), kExitIncomplete when nothing failed but some points are being run by
// another process (another runner or a SLURM task).
int run_sweep_locally(const SweepSpec& spec, const std::vector<SweepPoint>& points, const LocalRunOptions& options);

}  // namespace gyrify
