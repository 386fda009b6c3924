#include "engine/io/ResultSchema.hpp"

#include <cstdio>
#include <cstring>

namespace gyrify::schema {

namespace {
bool starts_with(const std::string& text, const char* prefix) { return text.rfind(prefix, 0) == 0; }
}  // namespace

RunStatus run_status(const std::string& text) {
  if (text == status::running) return RunStatus::running;
  if (text == status::converged) return RunStatus::converged;
  if (starts_with(text, status::interrupted)) return RunStatus::interrupted;
  return RunStatus::failed;
}

std::string view_field_path(const char* group, std::size_t k) {
  char name[32];
  std::snprintf(name, sizeof name, "/%06zu", k);
  return group + std::string(name);
}

std::string timer_name(const char* phase) {
  std::string name = std::string("gyrify: ") + phase;
  for (char& ch : name) ch = ch == '_' ? ' ' : ch;
  return name;
}

std::string at_theta(const char* what, double theta) {
  char buf[192];
  std::snprintf(buf, sizeof buf, "%s at theta = %.6g", what, theta);
  return buf;
}

}  // namespace gyrify::schema
