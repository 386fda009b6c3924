// What a result needs to be traced back: version, build, ranks, date, host.
#pragma once

#include <map>
#include <string>

namespace gyrify {

const char* git_hash();  // generated at build time (cmake/version.cmake)

std::map<std::string, std::string> provenance(int ranks);

}  // namespace gyrify
