// Loads and validates the scene named on a command line; on error rank 0 prints the one-line
// message (file:line: key: what) and the caller exits before computing anything.
#pragma once

#include <optional>

#include "apps/CommandLine.hpp"
#include "engine/scene/Scene.hpp"

namespace gyrify {

std::optional<Scene> load_scene_argument(const RunArguments& args, bool print_errors);

}  // namespace gyrify
