#include "jobs/SlurmScript.hpp"

#include <filesystem>

#include "engine/io/ResultSchema.hpp"

namespace gyrify {
namespace {

// Single-quoted for the shell.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string slurm_array_script(const SweepSpec& spec, std::size_t points, const std::string& program,
                               const std::string& sweep_path, const std::string& workdir) {
  const SweepResources& r = spec.resources;
  const std::string logs = (std::filesystem::path(workdir) / spec.output / "points").lexically_normal().string();
  std::string s = kSlurmScriptHeader + sweep_path + " (" + std::to_string(points) + " points).\n";
  s += "# Written by gyrify sweep expand; submit with: sbatch " +
       (std::filesystem::path(spec.output) / "sweep.sbatch").string() + "\n";
  s += "#SBATCH --job-name=gyrify-" + spec.name + "\n";
  s += "#SBATCH --array=0-" + std::to_string(points - 1) + (r.throttle > 0 ? "%" + std::to_string(r.throttle) : "") +
       "\n";
  s += "#SBATCH --ntasks=" + std::to_string(r.ranks) + "\n";
  s += "#SBATCH --time=" + r.time + "\n";
  if (!r.partition.empty()) s += "#SBATCH --partition=" + r.partition + "\n";
  if (!r.account.empty()) s += "#SBATCH --account=" + r.account + "\n";
  if (!r.memory.empty()) s += "#SBATCH --mem=" + r.memory + "\n";
  if (r.nodes > 0) s += "#SBATCH --nodes=" + std::to_string(r.nodes) + "\n";
  for (const std::string& option : r.sbatch) s += "#SBATCH " + option + "\n";  // validated: one word
  s += "#SBATCH --chdir=" + workdir + "\n";
  s += "#SBATCH --output=" + logs + "/slurm-%A_%a.log\n";
  s += "#SBATCH --open-mode=append\n";
  s += "#SBATCH --requeue\n";
  s += "#SBATCH --signal=USR1@" + std::to_string(r.signal_lead) + "\n";
  s += "\n";
  if (!r.setup.empty()) s += "# resources.setup\n";
  for (const std::string& line : r.setup) s += line + "\n";
  if (!r.setup.empty()) s += "\n";
  s += "srun --ntasks=" + std::to_string(r.ranks) + (r.mpi.empty() ? "" : " --mpi=" + r.mpi) + " " + quoted(program) +
       " sweep task " + quoted(sweep_path) + " --index \"$SLURM_ARRAY_TASK_ID\"\n";
  s += "status=$?\n";
  s += "if [ \"$status\" -eq " + std::to_string(schema::kExitInterrupted) + " ]; then\n";
  s += "  # interrupted (time limit or preemption) after writing its checkpoint: run again from there\n";
  s += "  scontrol requeue \"${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}\"\n";
  s += "  exit 0\n";
  s += "fi\n";
  s += "exit \"$status\"\n";
  return s;
}

}  // namespace gyrify
