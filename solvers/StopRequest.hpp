// A stop asked for from outside the solvers (a signal: apps/StopSignal.hpp). Every phase that
// iterates polls it: each Newton and pseudo-transient iteration (a NOX status test), each step
// of the inertia descent, each probe of the theta_bifurcation search and each Krylov-Schur
// iteration of an eigen-solve. When the poll says stop they throw StopRequested, which the run
// catches: it ends "interrupted" at its last accepted growth step, checkpointed (exit 4), so a
// stop takes effect within one iteration instead of at the next step boundary.
#pragma once

#include <functional>
#include <stdexcept>
#include <utility>

namespace gyrify {

struct StopRequested : std::runtime_error {
  StopRequested() : std::runtime_error("stopped by a signal") {}
};

// Collective: the same answer on every rank (e.g. an all-reduce of a signal flag). One poll for
// the process, set by the program before any solve; none set: never stop.
using StopPoll = std::function<bool()>;
void set_stop_poll(StopPoll poll);

// Throws StopRequested when the poll says stop. Collective.
void stop_if_requested();

// Sets the poll for its lifetime (none after it, also when an exception ends it).
struct StopPollScope {
  explicit StopPollScope(StopPoll poll) { set_stop_poll(std::move(poll)); }
  ~StopPollScope() { set_stop_poll({}); }
  StopPollScope(const StopPollScope&) = delete;
  StopPollScope& operator=(const StopPollScope&) = delete;
};

}  // namespace gyrify
