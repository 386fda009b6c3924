// The identity of a computation: a content hash of the resolved scene (every key with its value,
// independent of the file it came from and of its layout) and of the program version. A sweep
// counts a point as done only when its result carries the hash the point has now.
#pragma once

#include <string>

#include "engine/scene/Scene.hpp"

namespace gyrify {

// resolved_yaml without the comment naming the source file: equal for equal scenes.
std::string canonical_scene_text(const Scene& scene);

// 16 hex digits: FNV-1a (64 bit) of canonical_scene_text(scene) and `version`.
std::string scene_hash(const Scene& scene, const std::string& version);

}  // namespace gyrify
