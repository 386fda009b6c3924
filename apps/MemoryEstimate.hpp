// The memory a run needs, estimated from the scene before anything is allocated, and the memory
// this machine can give; `gyrify check` prints both and `gyrify run` refuses a scene that does not
// fit (docs/performance.md: the model and the measurements it is fitted to).
#pragma once

#include <optional>
#include <string>

#include "engine/mesh/SlabMesh.hpp"
#include "engine/scene/Scene.hpp"

namespace gyrify {

struct MemoryEstimate {
  LinearMethod route = LinearMethod::direct;  // direct, gmres or cg
  double bytes_per_process = 0.0;
};

// Peak resident memory of the largest of `ranks` processes for this scene on this mesh.
MemoryEstimate estimate_memory(const Scene& scene, const MeshSize& size, int ranks);

// What this machine lets one process use now, in bytes: the least of the memory available
// (/proc/meminfo), the cgroup's limit less its usage, and the address-space and data limits.
double available_memory();

// "512M", "8G", "1.5T", "2000000000" (bytes): the size in bytes, or nothing if malformed.
std::optional<double> parse_memory_size(const std::string& text);

// "1.2 GiB", "350 MiB".
std::string format_bytes(double bytes);

// Why a run of `ranks_here` processes of `estimate` each cannot be given `budget` bytes, or "".
std::string memory_problem(const MemoryEstimate& estimate, int ranks_here, double budget);

// Why the scene cannot run here on `ranks` processes, `ranks_here` of them on this machine, with
// `budget` bytes (0: available_memory()): its mesh exceeds the mesh arithmetic's bounds or the
// memory; "" if it fits.
std::string scene_fit_problem(const Scene& scene, int ranks, int ranks_here, double budget);

}  // namespace gyrify
