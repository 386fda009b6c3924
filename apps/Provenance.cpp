#include "apps/Provenance.hpp"

#include <unistd.h>

#include <ctime>

#ifndef GYRIFY_BUILD_TYPE
#define GYRIFY_BUILD_TYPE "unknown"
#endif

namespace gyrify {

std::map<std::string, std::string> provenance(int ranks) {
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return {{"program", "gyrify"},
          {"git_hash", git_hash()},
          {"build_type", GYRIFY_BUILD_TYPE},
          {"ranks", std::to_string(ranks)},
          {"date", date},
          {"host", host}};
}

}  // namespace gyrify
