#include "engine/scene/SceneHash.hpp"

#include <cstdint>
#include <cstdio>

#include "engine/scene/SceneLoader.hpp"

namespace gyrify {

std::string canonical_scene_text(const Scene& scene) {
  Scene copy = scene;
  copy.source_path.clear();
  copy.source_text.clear();
  return resolved_yaml(copy);
}

std::string scene_hash(const Scene& scene, const std::string& version) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a offset basis
  auto mix = [&h](const std::string& text) {
    for (const unsigned char c : text) {
      h ^= c;
      h *= 1099511628211ull;  // FNV prime
    }
  };
  mix(canonical_scene_text(scene));
  mix("\nversion: " + version);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace gyrify
