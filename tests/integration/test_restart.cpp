// Checkpoint and restart of a run (apps/Simulation.hpp): a run stopped by SIGTERM mid-schedule
// checkpoints and exits with 4, leaving only its .partial file; a run killed by SIGKILL leaves its
// last periodic checkpoint. Either way `gyrify run --resume` must end with the same result file
// as the uninterrupted run: every step series, field (the stress fields too), Newton history and
// result attribute equal to the last bit (the continuation is deterministic for a given number of
// ranks).
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>
#include <utility>
#include <vector>

#include "engine/io/ResultFile.hpp"
#include "tests/integration/GyrifyProcess.hpp"

using gyrify::ResultReader;
using namespace gyrify_test;

namespace {

const char* kScene = R"(geometry: {width: 2.0, height: 2.0, thickness: {base: 0.1, amplitude: 0.05, period: 2.0}}
mesh: {level: 9}
growth: {start: 1.0, stop: 1.8, step: 0.02}
output: {fields_every: 5, checkpoint_every: 4}
observables: {compute: [contour_length, curvature, thickness, spectrum, self_intersections]}
)";

// The homogeneous slab with a theta_bifurcation search of a few seconds after its schedule (the
// growth block is the test's).
const char* kBifurcationScene = R"(geometry: {width: 6.0, height: 6.0, thickness: {base: 0.25, amplitude: 0.0}}
mesh: {level: 12}
output: {fields_every: 0}
observables: {compute: [curvature, bifurcation]}
)";

// Waits until the file `p` holds `text`.
bool wait_for_text(const fs::path& p, const std::string& text, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (file_bytes(p).find(text) == std::string::npos) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

bool wait_for(const fs::path& p, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!fs::exists(p)) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return true;
}

void expect_same_vector(const std::vector<double>& a, const std::vector<double>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i])))) {
      ADD_FAILURE() << what << "[" << i << "]: " << a[i] << " vs " << b[i];
      return;
    }
}

// Everything but timings and wall-clock series (`resumed`: the second was resumed).
void expect_same_result(const std::string& reference, const std::string& resumed, bool was_resumed = true) {
  const ResultReader a(reference), b(resumed);
  EXPECT_EQ(a.status(), "converged");
  EXPECT_EQ(b.status(), "converged");
  for (const char* s :
       {"theta", "increment", "energy", "residual_norm", "newton_iterations", "linear_iterations", "cuts",
        "mean_sq_curvature", "contour_length", "mean_wavelength", "self_intersections", "active_contacts", "min_det_F"})
    expect_same_vector(a.step_series(s), b.step_series(s), std::string("/steps/") + s);
  expect_same_vector(a.field_thetas(), b.field_thetas(), "/fields/theta");
  for (std::size_t k = 0; k < a.field_thetas().size(); ++k) {
    expect_same_vector(a.displacement(k), b.displacement(k), "/fields/displacement[" + std::to_string(k) + "]");
    expect_same_vector(a.spectrum(k), b.spectrum(k), "/fields/spectrum[" + std::to_string(k) + "]");
    const gyrify::StressFields sa = a.stress(k), sb = b.stress(k);
    EXPECT_FALSE(sa.empty());
    const std::string at = "[" + std::to_string(k) + "]";
    expect_same_vector(sa.cauchy_stress, sb.cauchy_stress, "/fields/cauchy_stress" + at);
    expect_same_vector(sa.pressure, sb.pressure, "/fields/pressure" + at);
    expect_same_vector(sa.von_mises, sb.von_mises, "/fields/von_mises" + at);
    expect_same_vector(sa.elastic_J, sb.elastic_J, "/fields/elastic_J" + at);
    expect_same_vector(sa.growth, sb.growth, "/fields/growth" + at);
  }
  for (const char* n : {"/newton/step", "/newton/iteration", "/newton/residual"})
    expect_same_vector(a.array(n), b.array(n), n);
  for (const char* attr : {"theta_c", "accepted_steps", "step_cuts", "last_converged_theta"})
    EXPECT_EQ(a.numeric_attribute(attr), b.numeric_attribute(attr)) << attr;
  EXPECT_EQ(a.string_attribute("scene_hash"), b.string_attribute("scene_hash"));
  if (was_resumed) {
    EXPECT_NO_THROW(b.string_attribute("resumed_at"));
  }
}

class Restart : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = write_scene("restart.yaml", kScene).string();
    const ProcessResult r = run("run " + scene_ + " -o reference.h5 --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static std::string scene_;
};
std::string Restart::scene_;

TEST_F(Restart, SigtermCheckpointsAndResumeEndsWithTheUninterruptedResult) {
  const pid_t pid = spawn({"run", scene_, "-o", "term.h5", "--quiet"}, "term.log");
  ASSERT_TRUE(wait_for(work_dir() / "term.h5.checkpoint", 60.0));
  kill(pid, SIGTERM);
  EXPECT_EQ(wait_exit(pid), 4);                      // interrupted: requeue me
  EXPECT_FALSE(fs::exists(work_dir() / "term.h5"));  // no finished-looking file
  {
    const ResultReader partial((work_dir() / "term.h5.partial").string());
    EXPECT_EQ(partial.status().rfind("interrupted at theta = ", 0), 0u) << partial.status();
    const ResultReader checkpoint((work_dir() / "term.h5.checkpoint").string());
    const double theta = checkpoint.numeric_attribute("checkpoint_theta");
    EXPECT_GT(theta, 1.0);
    EXPECT_LT(theta, 1.8);
    // The checkpoint holds the state of the last step the partial file records.
    EXPECT_EQ(partial.step_series("theta").back(), theta);
  }
  const ProcessResult r = run("run " + scene_ + " -o term.h5 --resume --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(work_dir() / "term.h5.checkpoint"));  // removed once finished
  expect_same_result((work_dir() / "reference.h5").string(), (work_dir() / "term.h5").string());
}

TEST_F(Restart, SigkillResumesFromTheLastPeriodicCheckpoint) {
  const pid_t pid = spawn({"run", scene_, "-o", "kill.h5", "--quiet"}, "kill.log");
  ASSERT_TRUE(wait_for(work_dir() / "kill.h5.checkpoint", 60.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(700));  // steps past the checkpoint
  kill(pid, SIGKILL);
  EXPECT_EQ(wait_exit(pid), -SIGKILL);
  const ProcessResult r = run("run " + scene_ + " -o kill.h5 --resume");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("resuming kill.h5 from its checkpoint at theta = "), std::string::npos) << r.output;
  expect_same_result((work_dir() / "reference.h5").string(), (work_dir() / "kill.h5").string());
}

// The same with biquadratic cells (mesh.order 2, level 7: as many nodes as level 9 of order 1):
// the checkpoint holds the node lattice's state and the resumed run repeats the uninterrupted one.
TEST_F(Restart, BiquadraticCellsResumeFromAPeriodicCheckpoint) {
  const std::string order2 = "--set mesh.order=2 --set mesh.level=7";
  ASSERT_EQ(run("run " + scene_ + " -o reference2.h5 --quiet " + order2).exit_code, 0);
  const pid_t pid = spawn(
      {"run", scene_, "-o", "kill2.h5", "--quiet", "--set", "mesh.order=2", "--set", "mesh.level=7"}, "kill2.log");
  ASSERT_TRUE(wait_for(work_dir() / "kill2.h5.checkpoint", 60.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(700));  // steps past the checkpoint
  kill(pid, SIGKILL);
  wait_exit(pid);  // killed, or finished first on a fast machine: both resume to the same result
  const ProcessResult r = run("run " + scene_ + " -o kill2.h5 --resume " + order2);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const bool resumed = r.output.find("resuming kill2.h5 from its checkpoint") != std::string::npos;
  expect_same_result((work_dir() / "reference2.h5").string(), (work_dir() / "kill2.h5").string(), resumed);
  EXPECT_EQ(ResultReader((work_dir() / "kill2.h5").string()).mesh().nodes_per_cell, 9);
}

// A stop signal during the theta_bifurcation search (after the schedule's last step) ends the run
// within seconds, interrupted and checkpointed; --resume searches again and ends as the
// uninterrupted run does.
TEST(RestartInSearch, SigtermDuringTheBifurcationSearchExitsFourAndResumes) {
  // The schedule ends two steps after theta_c (growth.stop_after_onset), before growth.stop: the
  // resumed run must not grow another step after it.
  const std::string scene = write_scene("search.yaml", std::string(kBifurcationScene) +
                                                           "growth: {start: 1.0, stop: 1.6, step: 0.02, "
                                                           "stop_after_onset: 2}\n")
                                .string();
  ASSERT_EQ(run("run " + scene + " -o search_reference.h5 --quiet").exit_code, 0);
  const pid_t pid = spawn({"run", scene, "-o", "search.h5"}, "search.log");
  ASSERT_TRUE(wait_for_text(work_dir() / "search.log", "theta_bifurcation: following the unfolded branch", 120.0));
  const auto signalled = std::chrono::steady_clock::now();
  kill(pid, SIGTERM);
  EXPECT_EQ(wait_exit(pid), 4) << file_bytes(work_dir() / "search.log");
  const double latency = std::chrono::duration<double>(std::chrono::steady_clock::now() - signalled).count();
  EXPECT_LT(latency, 10.0);  // a search step or one factorisation, not the rest of the search
  EXPECT_FALSE(fs::exists(work_dir() / "search.h5"));
  {
    const ResultReader partial((work_dir() / "search.h5.partial").string());
    const std::string status = partial.status();
    EXPECT_EQ(status.rfind("interrupted at theta = 1.", 0), 0u) << status;
    EXPECT_NE(status.find(" (theta_bifurcation search)"), std::string::npos) << status;
  }
  ASSERT_TRUE(fs::exists(work_dir() / "search.h5.checkpoint"));
  const ProcessResult r = run("run " + scene + " -o search.h5 --resume --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const ResultReader a((work_dir() / "search_reference.h5").string()), b((work_dir() / "search.h5").string());
  EXPECT_EQ(b.status(), "converged");
  EXPECT_TRUE(std::isfinite(a.numeric_attribute("theta_bifurcation")));
  EXPECT_EQ(a.numeric_attribute("theta_bifurcation"), b.numeric_attribute("theta_bifurcation"));
  EXPECT_EQ(a.numeric_attribute("theta_c"), b.numeric_attribute("theta_c"));
  EXPECT_EQ(a.step_series("theta"), b.step_series("theta"));  // no step grown after the schedule ended
  EXPECT_LT(a.step_series("theta").back(), 1.6 - 1e-9);
}

// Off a terminal a run writes plain progress lines: the first and last steps, every 25 steps
// or minute in between, the search, the summary.
TEST(RestartInSearch, ProgressLinesInALogFile) {
  const std::string scene =
      write_scene("lines.yaml", std::string(kBifurcationScene) + "growth: {start: 1.0, stop: 1.4, step: 0.02}\n")
          .string();
  const pid_t pid = spawn({"run", scene, "-o", "lines.h5"}, "lines.log");
  ASSERT_EQ(wait_exit(pid), 0);
  const std::string log = file_bytes(work_dir() / "lines.log");
  for (const char* line :
       {"step    0  theta 1.0000", "step   20  theta 1.4000", "theta_bifurcation: following the unfolded branch",
        "lines.h5: converged after 21 steps (0 cuts; "})
    EXPECT_NE(log.find(line), std::string::npos) << line << "\n" << log;
  EXPECT_EQ(log.find('\r'), std::string::npos) << "no terminal redraws in a log";
}

// Where the stored bytes of `dataset` begin in the file, and how many there are (its first chunk,
// or its contiguous data).
std::pair<haddr_t, hsize_t> stored_bytes(const std::string& path, const std::string& dataset) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(file, dataset.c_str(), H5P_DEFAULT);
  std::pair<haddr_t, hsize_t> where{H5Dget_offset(d), H5Dget_storage_size(d)};
  if (where.first == HADDR_UNDEF) {  // chunked
    const hid_t space = H5Dget_space(d);
    std::vector<hsize_t> offset(std::size_t(H5Sget_simple_extent_ndims(space)));
    unsigned mask = 0;
    H5Dget_chunk_info(d, space, 0, offset.data(), &mask, &where.first, &where.second);
    H5Sclose(space);
  }
  H5Dclose(d);
  H5Fclose(file);
  return where;
}

// Flips the bits of one byte in the middle of `dataset`'s stored bytes.
void damage(const fs::path& path, const std::string& dataset) {
  const auto [address, size] = stored_bytes(path.string(), dataset);
  ASSERT_NE(address, HADDR_UNDEF) << dataset;
  ASSERT_GT(size, 0u) << dataset;
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  f.seekg(std::streamoff(address + size / 2));
  const char byte = char(f.get());
  f.seekp(std::streamoff(address + size / 2));
  f.put(char(~byte));
}

// One damaged byte anywhere in a checkpoint (a step series, a stored field, the restart state, a
// string, an attribute) and --resume refuses it with exit 2, naming the damaged object; the
// result is not written. The undamaged copy still resumes to the uninterrupted result.
TEST_F(Restart, ADamagedCheckpointIsRefusedNamingWhatIsDamaged) {
  const pid_t pid = spawn({"run", scene_, "-o", "damaged.h5", "--quiet"}, "damaged.log");
  const auto holds_a_field = [](const fs::path& p) {
    try {
      return fs::exists(p) && !ResultReader(p.string()).field_thetas().empty();
    } catch (const std::exception&) {  // renamed over while read
      return false;
    }
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!holds_a_field(work_dir() / "damaged.h5.checkpoint") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  kill(pid, SIGTERM);
  ASSERT_EQ(wait_exit(pid), 4);
  const fs::path checkpoint = work_dir() / "damaged.h5.checkpoint", intact = work_dir() / "intact.checkpoint";
  fs::copy_file(checkpoint, intact, fs::copy_options::overwrite_existing);
  ASSERT_GT(ResultReader(intact.string()).field_thetas().size(), 0u);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"/steps/mean_sq_curvature", "/steps/mean_sq_curvature: cannot be read"},
      {"/fields/displacement", "/fields/displacement: cannot be read"},
      {"/checkpoint/displacement", "/checkpoint/displacement: cannot be read"},
      {"/status", "/status: its checksum does not match"},
      {"", "/: its checksum does not match"}};  // the attribute checkpoint_theta, rewritten
  for (const auto& [dataset, expected] : cases) {
    fs::copy_file(intact, checkpoint, fs::copy_options::overwrite_existing);
    if (dataset.empty()) {
      const hid_t file = H5Fopen(checkpoint.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
      const hid_t a = H5Aopen(file, "checkpoint_theta", H5P_DEFAULT);
      const double theta = 1.01;
      H5Awrite(a, H5T_NATIVE_DOUBLE, &theta);
      H5Aclose(a);
      H5Fclose(file);
    } else {
      damage(checkpoint, dataset);
    }
    const ProcessResult r = run("run " + scene_ + " -o damaged.h5 --resume --quiet");
    EXPECT_EQ(r.exit_code, 2) << dataset << "\n" << r.output;
    EXPECT_NE(r.output.find("damaged.h5.checkpoint: the checkpoint is damaged: " + expected), std::string::npos)
        << dataset << "\n"
        << r.output;
    EXPECT_FALSE(fs::exists(work_dir() / "damaged.h5")) << dataset;
  }
  fs::copy_file(intact, checkpoint, fs::copy_options::overwrite_existing);
  const ProcessResult r = run("run " + scene_ + " -o damaged.h5 --resume --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_same_result((work_dir() / "reference.h5").string(), (work_dir() / "damaged.h5").string());
  EXPECT_EQ(gyrify::result_file_damage((work_dir() / "damaged.h5").string()), "");
}

// A finished result reads back with its checksums; a damaged one is not taken as finished by
// --resume (it is computed again).
TEST_F(Restart, ADamagedResultIsComputedAgainByResume) {
  const fs::path result = work_dir() / "redo.h5";
  fs::copy_file(work_dir() / "reference.h5", result, fs::copy_options::overwrite_existing);
  EXPECT_EQ(gyrify::result_file_damage(result.string()), "");
  EXPECT_NE(run("run " + scene_ + " -o redo.h5 --resume").output.find("already finished"), std::string::npos);
  damage(result, "/steps/energy");
  EXPECT_NE(gyrify::result_file_damage(result.string()).find("/steps/energy: cannot be read"), std::string::npos);
  const ProcessResult r = run("run " + scene_ + " -o redo.h5 --resume --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("already finished"), std::string::npos) << r.output;
  expect_same_result((work_dir() / "reference.h5").string(), result.string(), false);
}

// The result's folder moved away during the run: the run cannot put the result in place, and the
// file it wrote (now in the moved folder) does not say converged.
TEST_F(Restart, AResultWhoseFolderMovedIsNotLabelledConverged) {
  fs::create_directories(work_dir() / "moving");
  const pid_t pid =
      spawn({"run", scene_, "-o", "moving/moved.h5", "--quiet", "--set", "output.checkpoint_every=0"}, "moved.log");
  ASSERT_TRUE(wait_for(work_dir() / "moving" / "moved.h5.partial", 60.0));
  fs::rename(work_dir() / "moving", work_dir() / "moved_away");
  EXPECT_EQ(wait_exit(pid), 3) << file_bytes(work_dir() / "moved.log");
  EXPECT_NE(file_bytes(work_dir() / "moved.log").find("its folder was moved or removed while the run wrote it"),
            std::string::npos)
      << file_bytes(work_dir() / "moved.log");
  const ResultReader moved((work_dir() / "moved_away" / "moved.h5.partial").string());
  EXPECT_EQ(moved.status().rfind("failed to finish: ", 0), 0u) << moved.status();
}

TEST_F(Restart, ResumeWithoutACheckpointStartsOverAndAnotherSceneIsRefused) {
  const ProcessResult fresh = run("run " + scene_ + " -o fresh.h5 --resume --set growth.stop=1.1");
  ASSERT_EQ(fresh.exit_code, 0) << fresh.output;
  EXPECT_NE(fresh.output.find("no checkpoint, starting from the beginning"), std::string::npos) << fresh.output;
  // A checkpoint of another scene is not continued.
  const pid_t pid = spawn({"run", scene_, "-o", "other.h5", "--quiet"}, "other.log");
  ASSERT_TRUE(wait_for(work_dir() / "other.h5.checkpoint", 60.0));
  kill(pid, SIGTERM);
  EXPECT_EQ(wait_exit(pid), 4);
  const ProcessResult other = run("run " + scene_ + " -o other.h5 --resume --set mesh.level=8");
  EXPECT_EQ(other.exit_code, 2) << other.output;
  EXPECT_NE(other.output.find("the checkpoint is of another scene"), std::string::npos) << other.output;
}

}  // namespace
