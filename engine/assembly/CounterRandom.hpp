// Counter-based random numbers: a value is a pure function of (seed, key, stream), so the
// perturbation field is the same for any number of MPI ranks and any partition (docs/physics.md,
// Loading and boundary conditions). The mixing function is SplitMix64's finaliser applied to a combined counter.
#pragma once

#include <cstdint>

namespace gyrify {

inline std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Uniform in [0, 1) with 53 random bits.
inline double counter_uniform(std::uint64_t seed, std::uint64_t key, std::uint64_t stream) {
  const std::uint64_t h = mix64(mix64(mix64(seed) ^ key) ^ (stream * 0xd1b54a32d192ed03ULL));
  return double(h >> 11) * 0x1.0p-53;
}

}  // namespace gyrify
