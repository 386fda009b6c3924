// A local sweep that is interrupted resumes where it stopped (jobs/LocalRunner.hpp): the runner
// is killed with SIGKILL while points run; its children are told to checkpoint (the kernel sends
// them SIGUSR1 when the runner dies); the rerun must not recompute the points already done
// (their result files are untouched), must finish the rest, and the reduced phase map must equal
// that of a sweep that ran without interruption, to the last bit.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>

#include <chrono>
#include <cmath>
#include <map>
#include <thread>

#include "engine/io/ResultFile.hpp"
#include "tests/integration/GyrifyProcess.hpp"

using gyrify::ResultReader;
using namespace gyrify_test;

namespace {

std::string sweep_text(const std::string& output) {
  return R"(scene:
  geometry: {width: 2.0, height: 2.0, thickness: {base: 0.1, period: 2.0}}
  mesh: {cells_x: 32, gray_cells: 3}
  growth: {start: 1.0, stop: 1.8, step: 0.02, stop_after_onset: 2}
  output: {fields_every: 0, checkpoint_every: 3}
  observables: {compute: [contour_length, curvature, thickness, spectrum]}
axes:
  - {key: geometry.thickness.base, values: [0.1, 0.15]}
  - {key: A_over_T0, values: [0.0, 0.6]}
  - {key: effects.noise.seed, values: [1, 2]}
output: )" +
         output + "\nresources: {ranks: 1}\n";
}

std::vector<fs::path> finished(const std::string& output) {
  std::vector<fs::path> done;
  for (int i = 0; i < 8; ++i) {
    const fs::path p = work_dir() / output / "points" / ("000" + std::to_string(i) + ".h5");
    if (fs::exists(p)) done.push_back(p);
  }
  return done;
}

// Whether a point's log is held by the runner's child (mpirun, which outlives the point's run by
// a moment): the next runner leaves such a point alone.
bool log_held(const fs::path& log) {
  const int fd = open(log.c_str(), O_RDONLY);
  if (fd < 0) return false;
  const bool held = flock(fd, LOCK_SH | LOCK_NB) != 0;
  close(fd);
  return held;
}

bool any_running(const std::string& output) {
  for (int i = 0; i < 8; ++i) {
    const fs::path stem = work_dir() / output / "points" / ("000" + std::to_string(i));
    if (gyrify::result_being_written(stem.string() + ".h5") || log_held(stem.string() + ".log")) return true;
  }
  return false;
}

TEST(SweepResume, KilledRunnerResumesWithoutRecomputingAndReducesToTheSameMap) {
  const std::string reference = write_scene("reference.yaml", sweep_text("reference")).string();
  const std::string interrupted = write_scene("interrupted.yaml", sweep_text("interrupted")).string();

  const ProcessResult ref = run("sweep run " + reference + " -j 2");
  ASSERT_EQ(ref.exit_code, 0) << ref.output;
  ASSERT_EQ(finished("reference").size(), 8u);

  // Kill the runner once two points are done and others are on their way.
  const pid_t runner = spawn({"sweep", "run", interrupted, "-j", "2"}, "interrupted_1.log");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (finished("interrupted").size() < 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(runner, SIGKILL);
  EXPECT_EQ(wait_exit(runner), -SIGKILL);
  // The orphaned points checkpoint and stop on their own (and their mpirun ends); one that was
  // already writing its result when the signal came finishes it and counts as done.
  while (any_running("interrupted") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_FALSE(any_running("interrupted"));
  const std::vector<fs::path> done_before = finished("interrupted");
  ASSERT_GE(done_before.size(), 2u);
  ASSERT_LT(done_before.size(), 8u) << "the sweep finished before it could be interrupted";
  std::map<fs::path, fs::file_time_type> stamps;
  for (const fs::path& p : done_before) stamps[p] = fs::last_write_time(p);

  const ProcessResult status = run("sweep status " + interrupted);
  EXPECT_NE(status.output.find(std::to_string(done_before.size()) + " done"), std::string::npos) << status.output;

  // A partial sweep reduces: NaN where a point is not done, and the counts say so.
  ASSERT_EQ(run("sweep reduce " + interrupted + " -o partial.h5").exit_code, 0);
  {
    const ResultReader partial((work_dir() / "partial.h5").string());
    EXPECT_EQ(partial.numeric_attribute("points_done"), double(done_before.size()));
    EXPECT_EQ(partial.numeric_attribute("points_missing"), double(8 - done_before.size()));
    const std::vector<double> st = partial.array("/status"), tc = partial.array("/theta_c_per_seed");
    ASSERT_EQ(st.size(), 8u);
    for (std::size_t i = 0; i < st.size(); ++i) EXPECT_EQ(std::isnan(tc[i]), st[i] != 0.0) << i;
  }

  const ProcessResult rerun = run("sweep run " + interrupted + " -j 2");
  ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
  EXPECT_NE(rerun.output.find(std::to_string(done_before.size()) + " done already"), std::string::npos) << rerun.output;
  EXPECT_EQ(finished("interrupted").size(), 8u);
  for (const auto& [p, t] : stamps) EXPECT_EQ(fs::last_write_time(p), t) << p << " was recomputed";

  // A third run has nothing to do.
  const ProcessResult again = run("sweep run " + interrupted);
  EXPECT_NE(again.output.find("8 done already, 0 to run"), std::string::npos) << again.output;

  ASSERT_EQ(run("sweep reduce " + reference).exit_code, 0);
  ASSERT_EQ(run("sweep reduce " + interrupted).exit_code, 0);
  const ResultReader a((work_dir() / "reference" / "phase_map.h5").string());
  const ResultReader b((work_dir() / "interrupted" / "phase_map.h5").string());
  for (const char* name : {"/T0", "/A", "/A_over_T0", "/seed", "/status", "/theta_c_per_seed", "/theta_c",
                           "/theta_c_std", "/wavelength_per_seed", "/point_index"}) {
    const std::vector<double> x = a.array(name), y = b.array(name);
    ASSERT_EQ(x.size(), y.size()) << name;
    for (std::size_t i = 0; i < x.size(); ++i)
      EXPECT_TRUE(x[i] == y[i] || (std::isnan(x[i]) && std::isnan(y[i]))) << name << "[" << i << "]";
  }
  EXPECT_EQ(b.numeric_attribute("points_done"), 8.0);
  EXPECT_EQ(b.numeric_attribute("points_missing"), 0.0);
  for (const double s : b.array("/status")) EXPECT_EQ(s, 0.0);
  for (const double t : b.array("/theta_c_per_seed")) EXPECT_TRUE(std::isfinite(t));  // every point reached onset
}

TEST(SweepStatus, FailedPointsAreReportedSkippedAndRetriedOnRequest) {
  // Point 1 cannot converge (an impossible tolerance): it fails at its first step.
  const std::string text = R"(scene:
  geometry: {width: 2.0, height: 2.0, thickness: {base: 0.1, period: 2.0}}
  mesh: {cells_x: 16, gray_cells: 2}
  growth: {start: 1.0, stop: 1.1, step: 0.05}
  observables: {compute: [curvature]}
axes:
  - {key: solver.newton.abs_tolerance, values: [1.0e-8, 1.0e-30]}
  - {key: solver.newton.rel_tolerance, values: [1.0e-9, 1.0e-30]}
  - {key: solver.newton.pseudo_transient, values: [true, false]}  # the old name of solver.newton.descent
  - {key: effects.noise.seed, values: [1, 2]}
combine: zip
output: failing
)";
  const std::string sweep = write_scene("failing.yaml", text).string();
  const ProcessResult dry = run("sweep expand " + sweep + " --dry-run");
  EXPECT_EQ(dry.exit_code, 0) << dry.output;
  EXPECT_NE(dry.output.find("#SBATCH --array=0-1\n"), std::string::npos) << dry.output;
  EXPECT_FALSE(fs::exists(work_dir() / "failing")) << "--dry-run wrote files";

  const ProcessResult first = run("sweep run " + sweep);
  EXPECT_EQ(first.exit_code, 3) << first.output;  // some point failed
  EXPECT_NE(first.output.find("point 1 ("), std::string::npos) << first.output;
  const ProcessResult status = run("sweep status " + sweep);
  EXPECT_NE(status.output.find("1 done, 1 failed"), std::string::npos) << status.output;
  EXPECT_NE(status.output.find("failed at theta = 1"), std::string::npos) << status.output;
  const auto stamp = fs::last_write_time(work_dir() / "failing" / "points" / "0001.h5");
  // Not rerun unless asked; rerun (and failed again) with --retry-failed.
  const ProcessResult again = run("sweep run " + sweep);
  EXPECT_NE(again.output.find("0 to run"), std::string::npos) << again.output;
  EXPECT_EQ(fs::last_write_time(work_dir() / "failing" / "points" / "0001.h5"), stamp);
  const ProcessResult retry = run("sweep run " + sweep + " --retry-failed");
  EXPECT_NE(retry.output.find("1 to run"), std::string::npos) << retry.output;
  EXPECT_NE(fs::last_write_time(work_dir() / "failing" / "points" / "0001.h5"), stamp);
  // The map records the failure with its reason.
  ASSERT_EQ(run("sweep reduce " + sweep).exit_code, 0);
  const ResultReader map((work_dir() / "failing" / "phase_map.h5").string());
  EXPECT_EQ(map.numeric_attribute("points_failed"), 1.0);
  EXPECT_NE(map.string_attribute("failures").find("point 1 (solver.newton.abs_tolerance=1.0e-30"), std::string::npos)
      << map.string_attribute("failures");
}

// A point that fails after its onset keeps the theta_c it reached (and its state at the stop is
// NaN): no Newton step may be cut and pseudo-transient continuation is off, so the snap past the
// onset (theta_c 1.282) ends the run at theta = 1.6.
TEST(SweepReduce, AFailedPointKeepsTheThetaCItReached) {
  const std::string text = R"(scene:
  geometry: {width: 2.0, height: 2.0, thickness: {base: 0.1, amplitude: 0.0, period: 2.0}}
  mesh: {cells_x: 40, gray_cells: 2}
  growth: {start: 1.0, stop: 2.0, step: 0.02, min_step: 0.02}
  solver: {newton: {max_iterations: 6, descent: false}}
  observables: {compute: [curvature, spectrum]}
  output: {fields_every: 0}
axes:
  - {key: effects.noise.seed, values: [1]}
output: late_failure
)";
  const std::string sweep = write_scene("late_failure.yaml", text).string();
  EXPECT_EQ(run("sweep run " + sweep).exit_code, 3);
  ASSERT_EQ(run("sweep reduce " + sweep).exit_code, 0);
  const ResultReader point((work_dir() / "late_failure" / "points" / "0000.h5").string());
  EXPECT_NE(point.status().find("failed at theta"), std::string::npos) << point.status();
  const ResultReader map((work_dir() / "late_failure" / "phase_map.h5").string());
  EXPECT_EQ(map.numeric_attribute("points_failed"), 1.0);
  EXPECT_EQ(map.array("/theta_c")[0], point.numeric_attribute("theta_c"));
  EXPECT_GT(map.array("/theta_c")[0], 1.2);
  EXPECT_TRUE(std::isnan(map.array("/wavelength")[0]));
}

}  // namespace
