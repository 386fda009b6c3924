// What a scene key means, in words (configs/README.md, word for word).
#pragma once

#include <string>

namespace gyrify {

// nullptr for a path that is not a key of the scene.
const char* key_help(const std::string& path);

}  // namespace gyrify
