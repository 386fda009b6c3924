#include "apps/SceneArgument.hpp"

#include <cstdio>

#include "engine/scene/SceneLoader.hpp"

namespace gyrify {

std::optional<Scene> load_scene_argument(const RunArguments& args, bool print_errors) {
  try {
    return load_scene(args.scene_path, args.overrides);
  } catch (const SceneError& e) {
    if (print_errors) std::fprintf(stderr, "gyrify: %s\n", e.what());
    return std::nullopt;
  }
}

}  // namespace gyrify
