// A sweep: one base scene, axes of values for some of its keys, and how to run the points
// (configs/sweeps/README.md). Read from YAML and checked completely before anything runs; every
// problem is one line "<file>:<line>: <key>: <what is wrong>", all of a stage together.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace gyrify {

struct SweepError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The pseudo-key of an axis that gives the thickness amplitude A as a fraction of the point's
// base thickness T0 (geometry.thickness.amplitude = A_over_T0 * geometry.thickness.base).
inline constexpr const char* kAmplitudeFraction = "A_over_T0";

inline constexpr const char* kInlineScene = "<inline scene>";

struct SweepAxis {
  std::string key;                  // a scene key path (geometry.thickness.base) or A_over_T0
  std::vector<std::string> values;  // as YAML scalars, e.g. "0.25", "3", "true"
  std::string where;                // "<file>:<line>" of the axis
};

struct SweepResources {
  int ranks = 1;                  // MPI ranks per point
  std::string time = "01:00:00";  // SLURM time limit per point ([D-]HH:MM:SS)
  std::string partition;          // empty: the cluster's default
  std::string account;
  std::string memory;               // e.g. "4G" (empty: the cluster's default)
  std::string mpi;                  // srun --mpi= plugin (e.g. pmix; empty: the cluster's default)
  int throttle = 0;                 // at most this many array tasks at once (0: no limit)
  int signal_lead = 120;            // seconds before the time limit at which SLURM sends SIGUSR1
  int nodes = 1;                    // nodes per point (--nodes; 0: SLURM's choice)
  std::vector<std::string> setup;   // shell lines run before srun (module load ..., source ...)
  std::vector<std::string> sbatch;  // further sbatch options, "--name" or "--name=value"
};

struct SweepSpec {
  std::string path;                // the sweep file
  std::string text;                // as read
  std::string name;                // file name without .yaml
  std::string scene_text;          // base scene (the file's text, or the inline block as YAML)
  std::string scene_origin;        // its file path, or kInlineScene
  int scene_line_offset = -1;      // inline scene: line k of scene_text is line k + offset of the sweep
  std::vector<std::string> fixed;  // "key.path=value" applied to every point (set:)
  std::vector<std::string> fixed_where;
  std::vector<SweepAxis> axes;      // the first varies slowest
  std::string combine = "product";  // product | zip
  std::string output;               // folder for the points' files (relative to the working folder)
  SweepResources resources;
};

SweepSpec load_sweep(const std::string& path);
SweepSpec parse_sweep(const std::string& text, const std::string& path);

}  // namespace gyrify
