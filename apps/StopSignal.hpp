// SIGINT, SIGTERM and SIGUSR1 (what SLURM sends before a time limit, and what mpirun forwards)
// ask a run to stop within one solver iteration (solvers/StopRequest.hpp), checkpointed. Installed first thing in main,
// so a signal that comes while MPI starts up is not lost (the default action would kill the process).
#pragma once

namespace gyrify {

void install_stop_signals();
int stop_signal();  // the last such signal received, 0 if none

}  // namespace gyrify
