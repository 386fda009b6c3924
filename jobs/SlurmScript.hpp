// The SLURM array script of a sweep: one array task per point, each running
//   srun gyrify sweep task SWEEP.yaml --index $SLURM_ARRAY_TASK_ID
// with the sweep's ranks and time limit. SLURM sends SIGUSR1 resources.signal_lead seconds
// before the limit; the run then checkpoints and exits with status 4, and the task requeues
// itself (scontrol requeue), so the requeued task resumes from the checkpoint. A task whose point
// is already done returns at once, so the whole array can be resubmitted after a partial sweep.
#pragma once

#include <cstddef>
#include <string>

#include "jobs/SweepSpec.hpp"

namespace gyrify {

// The first lines' beginning of every script slurm_array_script writes.
inline constexpr char kSlurmScriptHeader[] = "#!/bin/bash\n# SLURM array of the sweep ";

// `program`, `sweep_path` and `workdir` should be absolute: the script runs on compute nodes.
std::string slurm_array_script(const SweepSpec& spec, std::size_t points, const std::string& program,
                               const std::string& sweep_path, const std::string& workdir);

}  // namespace gyrify
