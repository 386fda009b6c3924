#include "jobs/PointStatus.hpp"

#include <cstdio>
#include <filesystem>

#include "engine/io/ResultFile.hpp"

namespace gyrify {

const char* state_name(PointState state) {
  switch (state) {
    case PointState::pending:
      return "pending";
    case PointState::running:
      return "running";
    case PointState::interrupted:
      return "interrupted";
    case PointState::done:
      return "done";
    case PointState::failed:
      return "failed";
  }
  return "?";
}

bool should_run(PointState state, bool retry_failed) {
  return state == PointState::pending || state == PointState::interrupted ||
         (state == PointState::failed && retry_failed);
}

PointStatus point_status(const std::string& result_path, const std::string& hash) {
  namespace fs = std::filesystem;
  if (result_being_written(result_path)) return {PointState::running, ""};
  std::string stale;
  if (fs::exists(result_path)) {
    try {
      const ResultReader r(result_path);
      if (r.string_attribute(schema::attribute::scene_hash) == hash) {
        const std::string status = r.status();
        if (schema::run_status(status) == schema::RunStatus::converged) return {PointState::done, ""};
        return {PointState::failed, status};
      }
      stale = "stale result (another scene or version)";
    } catch (const std::exception& e) {
      stale = std::string("unreadable result: ") + e.what();
    }
  }
  const std::string checkpoint = checkpoint_path_for(result_path);
  if (fs::exists(checkpoint)) {
    try {
      const ResultReader c(checkpoint);
      if (c.string_attribute(schema::attribute::scene_hash) == hash) {
        return {PointState::interrupted,
                schema::at_theta("checkpoint", c.numeric_attribute(schema::attribute::checkpoint_theta))};
      }
      stale = "stale checkpoint (another scene or version)";
    } catch (const std::exception& e) {
      stale = std::string("unreadable checkpoint: ") + e.what();
    }
  }
  return {PointState::pending, stale};
}

}  // namespace gyrify
