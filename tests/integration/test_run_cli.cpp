// The gyrify program as a user runs it: bad scenes stop before any computation with one line
// naming file:line and key and leave no result file; a run writes the documented layout; the same
// scene on 1 and 2 MPI ranks gives the same displacement to 1e-8 relative before folding.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "engine/io/ResultFile.hpp"
#include "engine/plate/BilayerStability.hpp"
#include "tests/integration/GyrifyProcess.hpp"

namespace fs = std::filesystem;
using gyrify::ResultReader;
using namespace gyrify_test;

namespace {

const char* kSmallScene = R"(geometry:
  width: 4.0
  height: 4.0
  thickness: {base: 0.3, amplitude: 0.1, period: 4.0}
mesh: {cells_x: 32, gray_cells: 3}
growth: {start: 1.0, stop: 1.1, step: 0.02}
effects: {noise: {enabled: true, amplitude: 0.07, seed: 3}}
output: {fields_every: 1}
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

}  // namespace

struct BadScene {
  const char* name;
  const char* from;
  const char* to;
  const char* expected;  // substring of the one-line error
};

class BadScenes : public ::testing::TestWithParam<BadScene> {};

TEST_P(BadScenes, StopBeforeComputingWithFileLineAndKey) {
  const BadScene& b = GetParam();
  const fs::path scene = write_scene(std::string(b.name) + ".yaml", replace(kSmallScene, b.from, b.to));
  const fs::path out = work_dir() / (std::string(b.name) + ".h5");
  const ProcessResult r = run("run " + scene.string() + " -o " + out.string() + " --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(b.expected), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(scene.filename().string() + ":"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out.string() + ".partial"));
}

INSTANTIATE_TEST_SUITE_P(
    Cli, BadScenes,
    ::testing::Values(
        BadScene{"unknown_key", "  thickness:", "  thicknes:", ":4: geometry.thicknes"},
        BadScene{"base_not_positive", "base: 0.3", "base: -0.3", ":4: geometry.thickness.base"},
        BadScene{"amplitude_too_large", "amplitude: 0.1", "amplitude: 0.3", ":4: geometry.thickness.amplitude"},
        BadScene{"nu_incompressible", "effects:", "materials: {gray: {nu: 0.5}}\neffects:", ":7: materials.gray.nu"},
        BadScene{"step_not_positive", "step: 0.02", "step: 0.0", ":6: growth.step"},
        BadScene{"period_not_dividing", "period: 4.0", "period: 3.0", ":4: geometry.thickness.period"},
        BadScene{"wrong_type", "cells_x: 32", "cells_x: many", ":5: mesh.cells_x"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Cli, BadOverrideNamesTheKey) {
  const fs::path scene = write_scene("good.yaml", kSmallScene);
  const ProcessResult r = run("run " + scene.string() + " -o bad_override.h5 --set mesh.gray_cells=1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("mesh.gray_cells"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(work_dir() / "bad_override.h5"));
}

// --help and -h on the program and every command: the command's own options, on stdout, exit 0,
// and nothing of the libraries' (Kokkos answers --help with its own 40 lines otherwise).
TEST(Cli, HelpOnEveryCommandListsItsOptions) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--help", "gyrify <command> --help"}, {"-h", "check --explain"},
      {"run --help", "--max-memory SIZE"},   {"run -h", "--resume"},
      {"check --help", "--explain"},         {"stability --help", "--kappa-ratio"},
      {"sweep --help", "--retry-failed"},    {"sweep run -h", "expand"}};
  for (const auto& [args, expected] : cases) {
    const ProcessResult r = run(args);
    EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << args << "\n" << r.output;
    EXPECT_EQ(r.output.find("Kokkos"), std::string::npos) << args << "\n" << r.output;
  }
  // A --set value that spells --help is a value, not a request for help.
  EXPECT_EQ(run("run --set foo=--help").exit_code, 2);
}

// An unknown command is a usage error with --help too (exit 2, the program's usage on stderr),
// as without it.
TEST(Cli, AnUnknownCommandIsRefusedWithHelpToo) {
  for (const std::string args : {"frobnicate --help", "frobnicate -h", "frobnicate"}) {
    const ProcessResult r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("gyrify: unknown command 'frobnicate'"), std::string::npos) << args << "\n" << r.output;
  }
}

// TMPDIR naming a file (or a missing folder) is one line and exit 2 before MPI starts, not Open
// MPI's banner and its exit code.
TEST(Cli, AnUnusableTemporaryFolderIsRefusedBeforeMpiStarts) {
  const fs::path scene = write_scene("tmpdir.yaml", kSmallScene);
  std::ofstream(work_dir() / "tmpdir_file") << "not a folder\n";
  for (const std::string& tmpdir : {(work_dir() / "tmpdir_file").string(), (work_dir() / "no_such_dir").string()}) {
    const ProcessResult r = run("run " + scene.string() + " -o tmpdir.h5", 1, "TMPDIR=" + tmpdir);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(r.output.rfind("gyrify: TMPDIR=" + tmpdir + ": ", 0), 0u) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_FALSE(fs::exists(work_dir() / "tmpdir.h5.partial"));
  }
}

// A FIFO given where a result is read (--from) is refused at once with one line, exit 2: HDF5's
// open would wait for a writer, and no stop signal ends that wait (killed after 60 s if it does).
TEST(Cli, AFifoGivenAsAResultIsRefusedWithoutBlocking) {
  const fs::path scene = write_scene("from_fifo.yaml", kSmallScene);
  const fs::path fifo = work_dir() / "fifo_result.h5";
  fs::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const ProcessResult r =
      run("run " + scene.string() + " -o from_fifo.h5 --from " + fifo.string(), 1, "timeout -s KILL 60");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("fifo_result.h5: is a FIFO (named pipe), not a regular file"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  fs::remove(fifo);
}

// A mesh no run can compute on (a slab too wide for double precision, or cells stretched beyond
// kMaxCellAspectRatio) is refused by run and check alike, with the same line and exit 2, before
// anything is computed.
TEST(Cli, AMeshNoRunCanComputeOnIsRefusedByRunAndCheck) {
  const fs::path scene = write_scene("too_wide.yaml", kSmallScene);
  for (const std::string width : {"1e308", "1e6"}) {
    const ProcessResult ran = run("run " + scene.string() + " -o too_wide.h5 --set geometry.width=" + width);
    const ProcessResult checked = run("check " + scene.string() + " --set geometry.width=" + width);
    EXPECT_EQ(ran.exit_code, 2) << width << "\n" << ran.output;
    EXPECT_EQ(checked.exit_code, 2) << width << "\n" << checked.output;
    const std::string why = checked.output.substr(checked.output.find(": mesh: "));
    EXPECT_NE(ran.output.find(why), std::string::npos) << ran.output << "\n" << checked.output;
    EXPECT_FALSE(fs::exists(work_dir() / "too_wide.h5.partial"));
    EXPECT_FALSE(fs::exists(work_dir() / "too_wide.h5"));
  }
}

// --resume on a finished result says so and computes nothing (the file is left as it was).
TEST(Cli, ResumeOfAFinishedResultComputesNothing) {
  const fs::path scene = write_scene("finished.yaml", kSmallScene);
  ASSERT_EQ(run("run " + scene.string() + " -o finished.h5 --quiet").exit_code, 0);
  const std::string before = file_bytes(work_dir() / "finished.h5");
  const ProcessResult r = run("run " + scene.string() + " -o finished.h5 --resume");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("finished.h5: already finished (converged); nothing to resume"), std::string::npos)
      << r.output;
  EXPECT_EQ(file_bytes(work_dir() / "finished.h5"), before);
  // Another scene's result is not "finished" for this one: the run starts from the beginning.
  const ProcessResult other = run("run " + scene.string() + " -o finished.h5 --resume --set growth.stop=1.06");
  EXPECT_EQ(other.exit_code, 0) << other.output;
  EXPECT_NE(other.output.find("no checkpoint, starting from the beginning"), std::string::npos) << other.output;
}

TEST(Cli, CheckPrintsResolvedSceneAndMesh) {
  const fs::path scene = write_scene("check.yaml", kSmallScene);
  const ProcessResult r = run("check " + scene.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("cells across the thinnest cortex: 3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("dofs:"), std::string::npos);
  EXPECT_NE(r.output.find("min_step"), std::string::npos) << "defaults are printed";
}

TEST(Cli, OneAndTwoRanksGiveTheSameDisplacement) {
  const fs::path scene = write_scene("ranks.yaml", kSmallScene);
  const std::string tight =
      " --quiet --set solver.newton.abs_tolerance=1e-13 --set solver.newton.rel_tolerance=1e-14"
      " --set solver.linear.tolerance=1e-10";
  const ProcessResult r1 = run("run " + scene.string() + " -o np1.h5" + tight, 1);
  ASSERT_EQ(r1.exit_code, 0) << r1.output;
  const ProcessResult r2 = run("run " + scene.string() + " -o np2.h5" + tight, 2);
  ASSERT_EQ(r2.exit_code, 0) << r2.output;

  const ResultReader a((work_dir() / "np1.h5").string()), b((work_dir() / "np2.h5").string());
  EXPECT_EQ(a.status(), "converged");
  EXPECT_EQ(b.string_attribute("ranks"), "2");
  const auto ta = a.field_thetas(), tb = b.field_thetas();
  ASSERT_EQ(ta.size(), tb.size());
  ASSERT_GE(ta.size(), 5u);
  for (std::size_t k = 0; k < ta.size(); ++k) {
    const auto ua = a.displacement(k), ub = b.displacement(k);
    ASSERT_EQ(ua.size(), ub.size());
    double diff = 0.0, norm = 0.0;
    for (std::size_t i = 0; i < ua.size(); ++i) {
      diff = std::max(diff, std::abs(ua[i] - ub[i]));
      norm = std::max(norm, std::abs(ua[i]));
    }
    EXPECT_GT(norm, 0.0);
    EXPECT_LT(diff, 1e-8 * norm) << "stored field " << k << " at theta = " << ta[k];
  }
}

TEST(Cli, ResultFileHasTheDocumentedLayout) {
  const fs::path scene = write_scene("layout.yaml", kSmallScene);
  const ProcessResult r = run("run " + scene.string() + " -o layout.h5 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(work_dir() / "layout.h5.partial"));
  const ResultReader f((work_dir() / "layout.h5").string());
  EXPECT_EQ(f.status(), "converged");
  EXPECT_NE(f.scene().find("thickness"), std::string::npos);
  EXPECT_FALSE(f.string_attribute("git_hash").empty());
  EXPECT_EQ(f.string_attribute("seed"), "3");
  for (const char* d : {"/mesh/nodes", "/mesh/cells", "/mesh/region", "/steps/theta", "/steps/newton_iterations",
                        "/steps/linear_iterations", "/steps/wall_seconds", "/steps/residual_norm", "/steps/energy",
                        "/fields/displacement", "/fields/theta"})
    EXPECT_TRUE(f.has(d)) << d;
  const auto theta = f.step_series("theta");
  ASSERT_EQ(theta.size(), 6u);  // 1.00 (initial equilibrium), 1.02, ..., 1.10
  EXPECT_DOUBLE_EQ(theta.front(), 1.0);
  EXPECT_NEAR(theta.back(), 1.1, 1e-12);
  const auto mesh = f.mesh();
  // Biquadratic cells (the default order): 9 nodes each, 2 nx node columns, 2 ny + 1 node rows.
  EXPECT_EQ(mesh.nodes.size() / 2, 4 * (mesh.cells.size() / 9) + 64);  // 2 nx (2 ny + 1) nodes, nx ny cells
  EXPECT_EQ(f.displacement(0).size(), mesh.nodes.size());
  // Every observable group by default: their series, the spectrum with the fields, the
  // bifurcation probes, and the XDMF index next to the file.
  for (const char* d : {"/steps/contour_length", "/steps/mean_sq_curvature", "/steps/mean_thickness",
                        "/steps/sulcal_thickness", "/steps/gyral_thickness", "/steps/mean_wavelength",
                        "/steps/self_intersections", "/fields/spectrum", "/bifurcation/theta"})
    EXPECT_TRUE(f.has(d)) << d;
  EXPECT_EQ(f.spectrum(0).size(), 32u);  // 64 top nodes
  EXPECT_TRUE(fs::exists(work_dir() / "layout.xdmf"));
  EXPECT_EQ(f.string_attribute("stop_reason"), "growth.stop reached");
  // Effects: both on (contact by default), each with its time and share of the run.
  EXPECT_EQ(f.string_attribute("effect_noise"), "on");
  EXPECT_EQ(f.string_attribute("effect_contact"), "on");
  const auto t = f.timings();
  for (const char* term : {"term_elastic_growth", "term_noise", "term_contact"}) EXPECT_GT(t.at(term), 0.0) << term;
  EXPECT_NEAR(f.numeric_attribute("effect_contact_time_share"), t.at("term_contact") / t.at("total"), 1e-12);
}

TEST(Cli, AnEffectSwitchedOffIsNeitherBuiltNorTimed) {
  const fs::path scene = write_scene("effects_off.yaml", kSmallScene);
  const ProcessResult r = run("run " + scene.string() +
                              " -o effects_off.h5 --quiet --set effects.contact.enabled=false"
                              " --set effects.noise.enabled=false --set 'observables.compute=[curvature]'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const ResultReader f((work_dir() / "effects_off.h5").string());
  EXPECT_EQ(f.string_attribute("effect_noise"), "off");
  EXPECT_EQ(f.string_attribute("effect_contact"), "off");
  EXPECT_EQ(f.string_attribute("terms"), "elastic_growth");
  EXPECT_EQ(f.numeric_attribute("effect_contact_time_share"), 0.0);
  const auto t = f.timings();
  EXPECT_EQ(t.count("term_contact"), 0u);
  EXPECT_EQ(t.count("term_noise"), 0u);
  EXPECT_FALSE(f.has("/steps/active_contacts"));
}

TEST(Cli, ObservablesNotAskedForAreNotComputed) {
  const fs::path scene = write_scene("selection.yaml", kSmallScene);
  const ProcessResult r =
      run("run " + scene.string() + " -o selection/run.h5 --quiet --set 'observables.compute=[curvature]'");
  ASSERT_EQ(r.exit_code, 0) << r.output;  // the directory selection/ is created
  const ResultReader f((work_dir() / "selection" / "run.h5").string());
  EXPECT_TRUE(f.has("/steps/mean_sq_curvature"));
  for (const char* d : {"/steps/contour_length", "/steps/mean_thickness", "/steps/mean_wavelength",
                        "/steps/self_intersections", "/fields/spectrum", "/bifurcation"})
    EXPECT_FALSE(f.has(d)) << d;
  EXPECT_TRUE(std::isnan(f.numeric_attribute("theta_c")));  // <C^2> stays small up to 1.1
  EXPECT_EQ(f.string_attribute("theta_c_reason"), "<C^2> stayed below the threshold up to the last converged step");
  EXPECT_EQ(f.timings().at("bifurcation"), 0.0);
  // No group at all: the step observers of the solve and the state only (solvers/run/StepObservers).
  const ProcessResult none =
      run("run " + scene.string() + " -o selection/none.h5 --quiet --set 'observables.compute=[]'");
  ASSERT_EQ(none.exit_code, 0) << none.output;
  const ResultReader g((work_dir() / "selection" / "none.h5").string());
  for (const char* d : {"/steps/theta", "/steps/newton_iterations", "/steps/energy", "/steps/min_det_F"})
    EXPECT_TRUE(g.has(d)) << d;
  for (const char* d : {"/steps/mean_sq_curvature", "/steps/contour_length", "/steps/folds", "/steps/mean_thickness",
                        "/steps/self_intersections", "/fields/spectrum"})
    EXPECT_FALSE(g.has(d)) << d;
  EXPECT_EQ(g.step_series("energy"), f.step_series("energy"));  // the state does not depend on what is observed
}

TEST(Cli, UnwritableResultStopsWithAMessage) {
  const fs::path scene = write_scene("unwritable.yaml", kSmallScene);
  write_scene("a_file", "not a directory");
  const ProcessResult r = run("run " + scene.string() + " -o a_file/run.h5 --quiet", 2);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("gyrify run: -o a_file/run.h5:"), std::string::npos) << r.output;
}

TEST(Cli, StabilityThresholdIsPrintedAndStored) {
  const ProcessResult r = run("stability --kappa-ratio 0 --threshold --modes 16 -o plate.h5");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto at = r.output.find("gamma_c = ");
  ASSERT_NE(at, std::string::npos) << r.output;
  const double printed = std::stod(r.output.substr(at + 10));
  const double k = 4.0 * M_PI;  // homogeneous, E_hat = 2000: the n = 2 mode
  EXPECT_NEAR(printed, -(k * k + 2000.0 / k), 1e-7 * 317.0);
  const ResultReader f((work_dir() / "plate.h5").string());
  EXPECT_NEAR(f.numeric_attribute("gamma_c"), printed, 1e-9 * 317.0);
  EXPECT_EQ(f.array("/modes/eigenvalues").size(), 4u);
  EXPECT_EQ(f.array("/modes/profiles").size(), 4u * 512u);
  EXPECT_EQ(f.array("/convergence/gamma_c").size(), 4u);
  EXPECT_EQ(run("stability --kappa-ratio 1.5").exit_code, 2);
  EXPECT_EQ(run("stability --gamma -100 --threshold").exit_code, 2);
  EXPECT_EQ(run("stability --modes x").exit_code, 2);
}

// The bilayer box (configs/accuracy/bilayer_box.yaml): the printed and stored theta_b are the
// library's, the n = 4 fold, within the band of the 2-D engine's extrapolated theta_bifurcation
// (docs/bilayer_stability.md); an uneven cortex is refused before anything is computed.
TEST(Cli, BilayerStabilityOfTheBoxIsPrintedAndStored) {
  const std::string box = std::string(GYRIFY_SOURCE_DIR) + "/configs/accuracy/bilayer_box.yaml";
  const ProcessResult r = run("stability --bilayer " + box + " --out bilayer.h5 --modes 3 --theta 1.3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto at = r.output.find("box theta_b = ");
  ASSERT_NE(at, std::string::npos) << r.output;
  const double printed = std::stod(r.output.substr(at + 14));
  gyrify::BilayerModel m;  // the box: L_b = 6, H = 3, T = 0.25, the default materials
  m.width = 6.0;
  m.height = 3.0;
  m.thickness = 0.25;
  const auto modes = gyrify::bilayer_admitted_modes(m, gyrify::bilayer_critical_wave(m), 3);
  EXPECT_EQ(modes.front().n, 4);
  EXPECT_NEAR(printed, modes.front().theta_b, 1e-9);
  EXPECT_NEAR(printed, 1.3355, 4e-4);  // the engine: 1.33534 .. 1.33563 extrapolated
  EXPECT_NE(r.output.find("(n = 4, wavelength = L_b/4 = 1.5 cm"), std::string::npos) << r.output;
  const ResultReader f((work_dir() / "bilayer.h5").string());
  EXPECT_EQ(f.status(), "converged");
  EXPECT_NEAR(f.numeric_attribute("box_theta_b"), modes.front().theta_b, 1e-12);
  EXPECT_EQ(f.numeric_attribute("box_n"), 4.0);
  EXPECT_EQ(f.array("/admitted/n"), (std::vector<double>{4.0, 5.0, 3.0}));
  EXPECT_NEAR(f.array("/admitted/eigenvalue")[0], gyrify::bilayer_lowest_mode(m, modes[0].k, 1.3).eigenvalue, 1e-9);
  const std::vector<double> y = f.array("/mode/y"), V = f.array("/mode/V");
  ASSERT_EQ(V.size(), y.size());
  EXPECT_EQ(y.front(), 0.0);
  EXPECT_EQ(y.back(), 3.0);
  EXPECT_EQ(V.front(), 0.0);  // clamped
  EXPECT_EQ(f.array("/scan/theta_b").size(), 64u);

  const ProcessResult uneven = run("stability --bilayer " + box +
                                   " --set geometry.thickness.amplitude=0.05 --set geometry.thickness.period=6"
                                   " --out uneven.h5");
  EXPECT_EQ(uneven.exit_code, 2) << uneven.output;
  EXPECT_NE(uneven.output.find("the calculation is for the homogeneous bilayer"), std::string::npos) << uneven.output;
  EXPECT_FALSE(fs::exists(work_dir() / "uneven.h5"));
  EXPECT_FALSE(fs::exists(work_dir() / "uneven.h5.partial"));
  EXPECT_EQ(run("stability --bilayer " + box + " --modes x").exit_code, 2);
  EXPECT_EQ(run("stability --bilayer " + box + " --theta 0").exit_code, 2);
}
