// The command line of `gyrify run` and `gyrify check` and the scene it names, loaded and
// validated; on error rank 0 prints the one-line message (file:line: key: what) and the caller
// exits before computing anything.
#pragma once

#include <optional>

#include "apps/CommandLine.hpp"
#include "engine/scene/Scene.hpp"

namespace gyrify {

struct SceneCommand {
  RunArguments args;
  Scene scene;
};

// `command` names the subcommand in messages ("run", "check").
std::optional<SceneCommand> parse_scene_command(const std::vector<std::string>& args, const char* command,
                                                bool print_errors);

}  // namespace gyrify
