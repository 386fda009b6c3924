// Failures during a run end in one line and exit 3, never in an abort: a write that fails (the
// file-size limit of `ulimit -f` stands in for a full disk: the writes fail with EFBIG as they
// would with ENOSPC) leaves every earlier file intact, the result's .partial readable with the
// failure as its status and all accepted steps, the last checkpoint readable, and no temporary.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "engine/io/ResultFile.hpp"
#include "tests/integration/GyrifyProcess.hpp"

namespace fs = std::filesystem;
using gyrify::ResultReader;
using namespace gyrify_test;

namespace {

const char* kScene = R"(geometry:
  width: 4.0
  height: 4.0
  thickness: {base: 0.3, amplitude: 0.1, period: 4.0}
mesh: {cells_x: 48, gray_cells: 3}
growth: {start: 1.0, stop: 1.6, step: 0.02}
effects: {noise: {enabled: true, amplitude: 0.07, seed: 3}}
output: {fields_every: 1, checkpoint_every: 3}
)";

// `gyrify run SCENE -o OUT --quiet` in `dir` under `ulimit -f LIMIT_KIB` (PMIx kept off files,
// which MPI_Init needs): whether it exited, its exit code, its stdout + stderr.
struct LimitedRun {
  bool exited;
  int exit_code;
  std::string output;
};
LimitedRun run_limited(const fs::path& dir, std::size_t limit_kib, const fs::path& scene, const std::string& out) {
  const std::string cmd = "cd " + dir.string() + " && ulimit -f " + std::to_string(limit_kib) +
                          " && PMIX_MCA_gds=hash " + GYRIFY_BINARY + " run " + scene.string() + " -o " + out +
                          " --quiet 2>&1";
  FILE* pipe = popen(("bash -c '" + cmd + "'").c_str(), "r");
  LimitedRun r{false, -1, ""};
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe)) r.output += buf;
  const int wait_status = pclose(pipe);
  r.exited = WIFEXITED(wait_status);
  if (r.exited) r.exit_code = WEXITSTATUS(wait_status);
  return r;
}

}  // namespace

TEST(Failures, AFullDiskEndsTheRunWithOneLineAndKeepsWhatWasWritten) {
  const fs::path dir = work_dir() / "full_disk";
  fs::create_directories(dir);
  const fs::path scene = dir / "scene.yaml";
  std::ofstream(scene) << kScene;
  // An earlier, finished result in the same folder.
  const ProcessResult first = run("run " + scene.string() + " -o " + (dir / "earlier.h5").string() + " --quiet");
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const std::string earlier = file_bytes(dir / "earlier.h5");

  // The same run with room for 60 % of that result (PMIx kept off files, which MPI_Init needs).
  const std::size_t limit_kib = earlier.size() * 6 / 10 / 1024;
  const std::string out = (dir / "limited.h5").string();
  const auto [exited, exit_code, output] = run_limited(dir, limit_kib, scene, out);
  ASSERT_TRUE(exited) << output;
  EXPECT_EQ(exit_code, 3) << output;
  EXPECT_EQ(std::count(output.begin(), output.end(), '\n'), 1) << output;
  EXPECT_NE(output.find("gyrify run: failed: "), std::string::npos) << output;
  EXPECT_NE(output.find("File too large"), std::string::npos) << output;

  EXPECT_EQ(file_bytes(dir / "earlier.h5"), earlier);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out + ".checkpoint.tmp"));
  // The status is the failure where the file still had room for it, else the last one written.
  const ResultReader partial(out + ".partial");
  const std::string status = partial.status();
  EXPECT_TRUE(status.rfind("failed after the step at theta = ", 0) == 0 || status == "running") << status;
  const std::vector<double> thetas = partial.step_series("theta");
  ASSERT_GE(thetas.size(), 4u);
  const ResultReader checkpoint(out + ".checkpoint");
  const double at = checkpoint.numeric_attribute("checkpoint_theta");
  EXPECT_GE(at, 1.06 - 1e-9);
  EXPECT_LE(at, thetas.back() + 1e-9);
}

// Without checkpoints the result's .partial is the file that meets the full disk, at whichever
// write: each is refused before HDF5 starts it when there is no room for it (engine/io/FileRoom.hpp),
// so the .partial stays readable, every stored field and step in it whole.
TEST(Failures, TheResultMeetingAFullDiskStaysReadable) {
  const fs::path dir = work_dir() / "full_disk_result";
  fs::create_directories(dir);
  const fs::path scene = dir / "scene.yaml";
  std::string text = kScene;
  text.replace(text.find("checkpoint_every: 3"), 19, "checkpoint_every: 0");
  std::ofstream(scene) << text;
  const std::string whole = (dir / "whole.h5").string();
  ASSERT_EQ(run("run " + scene.string() + " -o " + whole + " --quiet").exit_code, 0);
  const std::size_t size = fs::file_size(whole);
  for (const double share : {0.1, 0.3, 0.6, 0.9}) {
    const std::string out = (dir / "limited.h5").string();
    const auto [exited, exit_code, output] = run_limited(dir, std::size_t(share * double(size)) / 1024, scene, out);
    ASSERT_TRUE(exited) << output;
    EXPECT_EQ(exit_code, 3) << output;
    EXPECT_NE(output.find("File too large"), std::string::npos) << output;
    const ResultReader partial(out + ".partial");
    const std::vector<double> thetas = partial.field_thetas();
    const std::size_t steps = partial.has("/steps/theta") ? partial.step_series("theta").size() : 0;
    EXPECT_TRUE(steps == thetas.size() || steps == thetas.size() + 1) << steps << " steps, " << thetas.size();
    for (std::size_t k = 0; k < thetas.size(); ++k) {
      EXPECT_EQ(partial.displacement(k).size(), partial.mesh().nodes.size());
      EXPECT_FALSE(partial.stress(k).empty());
    }
    EXPECT_FALSE(fs::exists(out + ".checkpoint"));
  }
}

// The ParaView view (OUT.viz.h5 and OUT.xdmf, written after the result is finished) is optional:
// with room for the result but not for the view, the run ends converged (exit 0) with its result
// complete, one line saying why the view is missing, and no file of the view left behind (not
// even the earlier run's, which would show that run's fields).
TEST(Failures, AViewWithoutRoomCostsTheResultNothing) {
  const fs::path dir = work_dir() / "no_room_for_view";
  fs::create_directories(dir);
  const fs::path scene = dir / "scene.yaml";
  std::ofstream(scene) << kScene;
  const std::string out = (dir / "result.h5").string();
  const ProcessResult first = run("run " + scene.string() + " -o " + out + " --quiet");
  ASSERT_EQ(first.exit_code, 0) << first.output;
  ASSERT_TRUE(fs::exists(dir / "result.viz.h5"));
  ASSERT_TRUE(fs::exists(dir / "result.xdmf"));
  const std::vector<double> stored = ResultReader(out).field_thetas();
  const std::size_t limit_kib = fs::file_size(out) / 1024 + 64;
  const auto [exited, exit_code, output] = run_limited(dir, limit_kib, scene, out);
  ASSERT_TRUE(exited) << output;
  EXPECT_EQ(exit_code, 0) << output;
  EXPECT_EQ(std::count(output.begin(), output.end(), '\n'), 1) << output;
  EXPECT_NE(output.find("the ParaView view was not written (" + out + " is complete)"), std::string::npos) << output;
  EXPECT_EQ(ResultReader(out).status(), "converged");
  EXPECT_EQ(ResultReader(out).field_thetas(), stored);
  for (const char* name : {"result.viz.h5", "result.viz.h5.partial", "result.xdmf", "result.xdmf.partial"})
    EXPECT_FALSE(fs::exists(dir / name)) << name;
}

// Sizes the machine cannot give are refused before anything is allocated, with one line and
// exit 2: a mesh beyond the mesh arithmetic's bounds, and a scene whose estimated memory exceeds
// what is available (or --max-memory). `gyrify check` prints the estimate.
struct TooLarge {
  const char* name;
  const char* command;
  const char* expected;
};

class TooLargeScenes : public ::testing::TestWithParam<TooLarge> {};

TEST_P(TooLargeScenes, AreRefusedWithOneLine) {
  const fs::path scene = write_scene("too_large.yaml", kScene);
  const fs::path out = work_dir() / (std::string(GetParam().name) + ".h5");
  const ProcessResult r = run(std::string(GetParam().command) + " " + scene.string() + " -o " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find(GetParam().expected), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out.string() + ".partial"));
}

INSTANTIATE_TEST_SUITE_P(
    Limits, TooLargeScenes,
    ::testing::Values(TooLarge{"columns", "check --set mesh.cells_x=100000000", "mesh: the cortex would need"},
                      TooLarge{"huge_box", "check --set geometry.width=1e300 --set geometry.height=1e300",
                               "mesh: the white matter would need"},
                      TooLarge{"level_24",
                               "run --set mesh.cells_x=0 --set mesh.level=24 --set mesh.order=1 --max-memory 24G",
                               "needs about 70.6 GiB"},
                      TooLarge{"budget", "run --set mesh.cells_x=2000 --max-memory 100M", "but 100 MiB is available"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Limits, CheckPrintsTheMemoryEstimate) {
  const fs::path scene = write_scene("estimate.yaml", kScene);
  const ProcessResult r = run("check " + scene.string() + " --max-memory 8G");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("estimated peak: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("available: 8.0 GiB (--max-memory)"), std::string::npos) << r.output;
}
