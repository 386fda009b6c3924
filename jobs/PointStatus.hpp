// Where one sweep point stands, read off its files (jobs/SweepPoints.hpp) and nothing else, so
// that `sweep status`, `sweep run`, a SLURM task and `sweep reduce` agree:
//   done         the result file exists, carries the point's hash and status "converged"
//   failed       the result file exists, carries the hash, status "failed at theta = ..."
//   running      a process holds the lock of the .partial file
//   interrupted  a checkpoint of this point exists (the next run resumes from it)
//   pending      none of these (or only files of another definition of the point: stale)
#pragma once

#include <string>

#include "engine/io/ResultSchema.hpp"

namespace gyrify {

using schema::PointState;  // its codes are those of a phase map's /status

struct PointStatus {
  PointState state = PointState::pending;
  std::string detail;  // failure reason, checkpoint growth, "stale result", ...
};

PointStatus point_status(const std::string& result_path, const std::string& hash);
// Whether a point in `state` is to be run now (by `sweep run` and by a `sweep task` alike): pending
// and interrupted points are; done ones and those running elsewhere are not; failed ones only
// when retrying.
bool should_run(PointState state, bool retry_failed);
const char* state_name(PointState state);

}  // namespace gyrify
