#include "solvers/StopRequest.hpp"

#include <utility>

namespace gyrify {

namespace {
StopPoll& poll() {
  static StopPoll p;
  return p;
}
}  // namespace

void set_stop_poll(StopPoll p) { poll() = std::move(p); }

void stop_if_requested() {
  if (poll() && poll()()) throw StopRequested();
}

}  // namespace gyrify
