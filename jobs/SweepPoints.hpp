// The points of a sweep: each axis value combination (product or zip) applied to the base
// scene, every point's scene validated, and where each point's files live:
//   <output>/points/<NNNN>.yaml        the point's resolved scene (gyrify run can run it alone)
//   <output>/points/<NNNN>.h5          its result (.partial while running, .checkpoint to resume)
//   <output>/points/<NNNN>.log         what its run printed
//   <output>/manifest.yaml             every point: index, parameters, files, hash
//   <output>/sweep.sbatch              the SLURM array script (jobs/SlurmScript.hpp)
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "engine/scene/Scene.hpp"
#include "jobs/SweepSpec.hpp"

namespace gyrify {

struct SweepPoint {
  int index = 0;
  // axis key -> value, in axis order (A_over_T0 as given; the amplitude it gives is in scene)
  std::vector<std::pair<std::string, std::string>> parameters;
  Scene scene;       // base + set + axes, validated
  std::string hash;  // scene_hash(scene, version)
};

// Throws SweepError naming the sweep file and the axis line for a point whose scene is invalid.
std::vector<SweepPoint> expand_sweep(const SweepSpec& spec, const std::string& version);

// "<output>/points/0007" (at least 4 digits, more for sweeps of 10000 points and up).
std::string point_stem(const SweepSpec& spec, int index, std::size_t points);
inline std::string point_result(const SweepSpec& spec, int index, std::size_t points) {
  return point_stem(spec, index, points) + ".h5";
}

// "k1=v1, k2=v2" for messages and the progress display.
std::string describe_parameters(const SweepPoint& point);

// Why a sweep may not write under its output folder, or "": some level below it that it writes
// (points/, the manifest, the SLURM script, the phase map, every point's scene, log, result and
// their companions) is a symbolic link, which would lead its writes outside the folder
// (docs/safety.md), or a manifest, script or point scene there that the program did not write
// (it would be replaced). The output folder itself may be reached through links of the user's.
// `only`: the index of the one point a command writes (a SLURM task: its own files and the
// folders above them, not the whole sweep's thousands of paths on a shared file system); -1: all.
std::string sweep_paths_problem(const SweepSpec& spec, std::size_t points, int only = -1);

// Writes the manifest and the point scene files (creating the folders), never through a link.
void write_manifest(const SweepSpec& spec, const std::vector<SweepPoint>& points, const std::string& version);

}  // namespace gyrify
