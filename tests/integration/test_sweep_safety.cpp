// What a sweep may write and how it stops (docs/safety.md, docs/sweeps.md): no write under the
// sweep's output folder goes through a symbolic link (a folder or a file there that points
// elsewhere is refused with exit 2 and its target left as it was); a stop signal checkpoints the
// running point, leaves the queued ones pending and ends the runner promptly with exit 4, also
// when the point had only just started; a point that another process is running is not reported
// done (exit 5), and a point whose log another runner holds is left to that runner.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <functional>
#include <string>
#include <thread>

#include "engine/io/ResultFile.hpp"
#include "tests/integration/GyrifyProcess.hpp"

using namespace gyrify_test;

namespace {

// Points of a few seconds each (growth.stop 2.0) or a fraction of one (1.1).
std::string sweep_text(const std::string& output, const std::string& stops) {
  return R"(scene:
  geometry: {width: 2.0, height: 2.0, thickness: {base: 0.1, period: 2.0}}
  mesh: {cells_x: 48, gray_cells: 3}
  growth: {start: 1.0, stop: 2.0, step: 0.02}
  output: {fields_every: 0, checkpoint_every: 5}
  observables: {compute: [curvature]}
axes:
  - {key: growth.stop, values: [)" +
         stops + "]}\noutput: " + output + "\n";
}

fs::path point_file(const std::string& output, int index, const std::string& suffix) {
  return work_dir() / output / "points" / ("000" + std::to_string(index) + suffix);
}

bool running(const std::string& output, int index) {
  return gyrify::result_being_written(point_file(output, index, ".h5").string());
}

void wait_until(const std::function<bool()>& done, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!done() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
}

bool one_line(const std::string& text) { return std::count(text.begin(), text.end(), '\n') == 1; }

TEST(SweepSafety, NoWriteGoesThroughALinkInsideTheOutput) {
  const std::string sweep = write_scene("linked.yaml", sweep_text("linked", "1.1, 1.1")).string();
  const fs::path elsewhere = work_dir() / "elsewhere";
  fs::create_directories(elsewhere);
  std::ofstream(elsewhere / "0000.yaml") << "precious\n";
  std::ofstream(elsewhere / "victim") << "precious\n";
  fs::create_directories(work_dir() / "linked");
  fs::create_directory_symlink(elsewhere, work_dir() / "linked" / "points");
  for (const std::string action : {"expand", "run", "task"}) {
    const ProcessResult r = run("sweep " + action + " " + sweep + (action == "task" ? " --index 0" : ""));
    EXPECT_EQ(r.exit_code, 2) << action << "\n" << r.output;
    EXPECT_NE(r.output.find("linked/points: is a symbolic link inside the sweep's output"), std::string::npos)
        << action << "\n"
        << r.output;
    EXPECT_TRUE(one_line(r.output)) << r.output;
  }
  EXPECT_EQ(file_bytes(elsewhere / "0000.yaml"), "precious\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(elsewhere), fs::directory_iterator()), 2);

  // A link at a file: a point's log, its scene, the phase map's temporary.
  fs::remove(work_dir() / "linked" / "points");
  fs::create_directories(work_dir() / "linked" / "points");
  for (const std::string name : {"points/0001.log", "points/0000.yaml", "phase_map.h5.partial"}) {
    const fs::path link = work_dir() / "linked" / name;
    fs::create_symlink(elsewhere / "victim", link);
    for (const std::string action : {"expand", "run", "reduce"}) {
      const ProcessResult r = run("sweep " + action + " " + sweep);
      EXPECT_EQ(r.exit_code, 2) << name << " " << action << "\n" << r.output;
      EXPECT_NE(r.output.find(name + ": is a symbolic link"), std::string::npos) << name << "\n" << r.output;
    }
    EXPECT_EQ(file_bytes(elsewhere / "victim"), "precious\n") << name;
    fs::remove(link);
  }
  EXPECT_EQ(run("sweep run " + sweep).exit_code, 0);  // without the links it runs
}

// A manifest, script or point scene in the output folder that this program did not write (a
// folder of the user's named as the output) is not replaced: exit 2, the file intact. The
// sweep's own files are replaced as before.
TEST(SweepSafety, AFileTheSweepDidNotWriteIsNotReplaced) {
  const std::string sweep = write_scene("foreign.yaml", sweep_text("foreign", "1.1")).string();
  fs::create_directories(work_dir() / "foreign" / "points");
  for (const std::string name : {"manifest.yaml", "sweep.sbatch", "points/0000.yaml"}) {
    const fs::path path = work_dir() / "foreign" / name;
    std::ofstream(path) << "notes of my own\n";
    const ProcessResult r = run("sweep expand " + sweep);
    EXPECT_EQ(r.exit_code, 2) << name << "\n" << r.output;
    EXPECT_NE(r.output.find(name + ": is not a file of a gyrify sweep"), std::string::npos) << r.output;
    EXPECT_EQ(file_bytes(path), "notes of my own\n") << name;
    fs::remove(path);
  }
  ASSERT_EQ(run("sweep expand " + sweep).exit_code, 0);
  EXPECT_EQ(run("sweep expand " + sweep).exit_code, 0);  // its own files are replaced
}

TEST(SweepSafety, AStopCheckpointsTheRunningPointAndLeavesTheQueuedOnesPending) {
  const std::string sweep = write_scene("stopped.yaml", sweep_text("stopped", "2.0, 2.0, 2.0")).string();
  const pid_t runner = spawn({"sweep", "run", sweep, "--quiet"}, "stopped.log");
  // Stopped once its first periodic checkpoint is there: the point has accepted steps to keep
  // (a stop before its first step leaves it pending, AStopAsAPointStartsLeavesItPending).
  wait_until([] { return fs::exists(point_file("stopped", 0, ".h5.checkpoint")); }, 120);
  ASSERT_TRUE(running("stopped", 0));
  kill(runner, SIGTERM);
  EXPECT_EQ(wait_exit_within(runner, 60), 4) << file_bytes(work_dir() / "stopped.log");
  const ProcessResult status = run("sweep status " + sweep);
  EXPECT_NE(status.output.find("3 points: 0 done, 0 failed, 0 running, 1 interrupted, 2 pending"), std::string::npos)
      << status.output;
}

// A stop at the moment a point starts ends it by the signal before it can catch it: nothing of
// it was written, and the runner counts it interrupted (pending again), not as a point without
// result.
TEST(SweepSafety, AStopAsAPointStartsLeavesItPending) {
  const std::string sweep = write_scene("at_start.yaml", sweep_text("at_start", "2.0, 2.0")).string();
  const pid_t runner = spawn({"sweep", "run", sweep}, "at_start.log");
  wait_until([] { return fs::exists(point_file("at_start", 0, ".log")); }, 60);
  kill(runner, SIGTERM);
  EXPECT_EQ(wait_exit_within(runner, 60), 4);
  const std::string log = file_bytes(work_dir() / "at_start.log");
  EXPECT_NE(log.find(", 0 without result, 1 not started"), std::string::npos) << log;
  EXPECT_EQ(log.find("no result"), std::string::npos) << log;
}

TEST(SweepSafety, APointRunningElsewhereIsNotReportedDone) {
  const std::string sweep = write_scene("elsewhere.yaml", sweep_text("elsewhere", "2.0, 1.1")).string();
  ASSERT_EQ(run("sweep expand " + sweep).exit_code, 0);
  const pid_t task = spawn({"sweep", "task", sweep, "--index", "0", "--quiet"}, "elsewhere_task.log");
  wait_until([] { return running("elsewhere", 0); }, 60);
  ASSERT_TRUE(running("elsewhere", 0));
  const ProcessResult r = run("sweep run " + sweep);
  EXPECT_EQ(r.exit_code, 5) << r.output;
  EXPECT_NE(r.output.find("1 points are being run by another process"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1/2 done"), std::string::npos) << r.output;
  kill(task, SIGTERM);
  EXPECT_EQ(wait_exit_within(task, 60), 4);
}

// Another runner holds point 0's log (it runs that point): this runner leaves the point and its
// log alone and runs the others.
TEST(SweepSafety, APointWhoseLogAnotherRunnerHoldsIsLeftToIt) {
  const std::string sweep = write_scene("held.yaml", sweep_text("held", "1.1, 1.1")).string();
  ASSERT_EQ(run("sweep expand " + sweep).exit_code, 0);
  const int fd = open(point_file("held", 0, ".log").c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(flock(fd, LOCK_EX | LOCK_NB), 0);
  const ProcessResult r = run("sweep run " + sweep);
  EXPECT_EQ(r.exit_code, 5) << r.output;
  EXPECT_EQ(file_bytes(point_file("held", 0, ".log")), "");
  EXPECT_FALSE(fs::exists(point_file("held", 0, ".h5")));
  EXPECT_TRUE(fs::exists(point_file("held", 1, ".h5")));
  close(fd);
  EXPECT_EQ(run("sweep run " + sweep).exit_code, 0);
}

}  // namespace
