#include "apps/MemoryEstimate.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "solvers/LinearRoute.hpp"

namespace gyrify {

namespace {

constexpr double kKiB = 1024.0, kMiB = kKiB * kKiB;
// An upper bound fitted to the peak memory of runs of the W = 12 slab (docs/performance.md): the
// program's footprint at any size (85 MiB measured), then per unknown. On the direct route
// 1.5-1.8 KiB before the onset at 26.6k-205k unknowns and 2.6 KiB through the folds at 26.6k
// (contact couplings, more fill), and the L D L^T factors grow like N log N on a 2-D mesh (2.3 KiB
// before the onset at 493k); on the Krylov route 2.1 KiB at 205k, growing linearly.
constexpr double kFootprint = 90.0 * kMiB;
constexpr double kKrylovPerUnknown = 2.2 * kKiB;
double direct_per_unknown(double n) { return std::max(2.6, 0.2 * std::log2(std::max(n, 2.0)) - 1.3) * kKiB; }
// Biquadratic cells couple more nodes per row (on average 32 matrix columns per node against 18):
// at equal unknowns their runs peaked 1.05x (33k) and 1.10x (130k) above the bilinear ones'.
constexpr double kOrderTwo = 1.1;
// On more than one rank the largest process holds more than its share (MUMPS' host; 1.17x
// measured at 205k unknowns on 2 ranks).
constexpr double kImbalance = 1.2;

double read_number(const std::string& path) {
  std::ifstream in(path);
  std::string word;
  if (!(in >> word) || word == "max") return std::numeric_limits<double>::infinity();
  try {
    return std::stod(word);
  } catch (const std::exception&) {
    return std::numeric_limits<double>::infinity();
  }
}

double meminfo_available() {
  std::ifstream in("/proc/meminfo");
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string key;
    double kib = 0.0;
    if (words >> key >> kib && key == "MemAvailable:") return kib * kKiB;
  }
  return std::numeric_limits<double>::infinity();
}

double rlimit_bytes(int resource) {
  rlimit r{};
  if (getrlimit(resource, &r) != 0 || r.rlim_cur == RLIM_INFINITY) return std::numeric_limits<double>::infinity();
  return double(r.rlim_cur);
}

}  // namespace

MemoryEstimate estimate_memory(const Scene& scene, const MeshSize& size, int ranks) {
  MemoryEstimate e;
  const double n = double(size.dofs);
  e.route = linear_method(scene, size.dofs);
  const double per_unknown = (e.route == LinearMethod::direct ? direct_per_unknown(n) : kKrylovPerUnknown) *
                             (size.order == 2 ? kOrderTwo : 1.0);
  const double share = ranks > 1 ? kImbalance / ranks : 1.0;
  e.bytes_per_process = kFootprint + n * per_unknown * share;
  return e;
}

double available_memory() {
  // Without a cgroup limit ("max", or no cgroup files) the difference is inf or NaN: no bound.
  const double cgroup = read_number("/sys/fs/cgroup/memory.max") - read_number("/sys/fs/cgroup/memory.current");
  const double limit = std::min(rlimit_bytes(RLIMIT_AS), rlimit_bytes(RLIMIT_DATA));
  return std::min({meminfo_available(), std::isnan(cgroup) ? limit : cgroup, limit});
}

std::optional<double> parse_memory_size(const std::string& text) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  const std::string unit = text.substr(used);
  double scale = 1.0;
  if (unit == "K" || unit == "KiB")
    scale = kKiB;
  else if (unit == "M" || unit == "MiB")
    scale = kMiB;
  else if (unit == "G" || unit == "GiB")
    scale = kMiB * kKiB;
  else if (unit == "T" || unit == "TiB")
    scale = kMiB * kMiB;
  else if (!unit.empty())
    return std::nullopt;
  if (!std::isfinite(value) || value <= 0.0) return std::nullopt;
  return value * scale;
}

std::string format_bytes(double bytes) {
  char buf[32];
  if (bytes >= kMiB * kKiB)
    std::snprintf(buf, sizeof buf, "%.1f GiB", bytes / (kMiB * kKiB));
  else
    std::snprintf(buf, sizeof buf, "%.0f MiB", bytes / kMiB);
  return buf;
}

std::string memory_problem(const MemoryEstimate& estimate, int ranks_here, double budget) {
  const double needed = estimate.bytes_per_process * ranks_here;
  if (needed <= budget) return "";
  return "needs about " + format_bytes(needed) + " (" + std::to_string(ranks_here) + " process(es) of " +
         format_bytes(estimate.bytes_per_process) + ", " + name_of(estimate.route) + " route) but " +
         format_bytes(budget) + " is available; use a coarser mesh, more nodes, or --max-memory SIZE to override";
}

std::string scene_fit_problem(const Scene& scene, int ranks, int ranks_here, double budget) {
  MeshSize size;
  try {
    size = mesh_size(scene);
  } catch (const MeshTooLarge& e) {
    return std::string("mesh: ") + e.what() + " (mesh.level, mesh.cells_x, mesh.cells_across, geometry)";
  }
  return memory_problem(estimate_memory(scene, size, ranks), ranks_here, budget > 0.0 ? budget : available_memory());
}

}  // namespace gyrify
