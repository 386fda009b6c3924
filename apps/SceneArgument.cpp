#include "apps/SceneArgument.hpp"

#include <cstdio>

#include "engine/scene/SceneLoader.hpp"

namespace gyrify {

std::optional<SceneCommand> parse_scene_command(const std::vector<std::string>& args, const char* command,
                                                bool print_errors) {
  try {
    RunArguments a = parse_run_arguments(args);
    Scene scene = load_scene(a.scene_path, a.overrides);
    return SceneCommand{std::move(a), std::move(scene)};
  } catch (const UsageError& e) {
    if (print_errors) std::fprintf(stderr, "gyrify %s: %s\n", command, e.what());
  } catch (const SceneError& e) {
    if (print_errors) std::fprintf(stderr, "gyrify: %s\n", e.what());
  }
  return std::nullopt;
}

}  // namespace gyrify
