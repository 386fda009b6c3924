#include "apps/Provenance.hpp"

#include <unistd.h>

#include <ctime>

#include "engine/io/ResultSchema.hpp"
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
  namespace attribute = schema::attribute;
  return {{attribute::program, "gyrify"},
          {attribute::git_hash, git_hash()},
          {attribute::build_type, GYRIFY_BUILD_TYPE},
          {attribute::ranks, std::to_string(ranks)},
          {attribute::date, date},
          {attribute::host, host}};
}

}  // namespace gyrify
