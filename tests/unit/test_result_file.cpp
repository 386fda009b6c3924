// ResultFile / ResultReader: everything written is read back exactly, the .partial file is
// renamed only by finish(), and a run that stops early (destroyed or killed) leaves a readable
// .partial file.
#include "engine/io/ResultFile.hpp"
#include "engine/io/XdmfIndex.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace gyrify {
namespace {

namespace fs = std::filesystem;

const std::string kScene = "mesh:\n  nx: 4   # cells\ngrowth:\n  rate: 1.5e-3\n  name: \"g\xc3\xa9\"\n";

MeshArrays small_mesh() {
  MeshArrays mesh;
  mesh.nodes = {0.0, 0.0, 1.0, 0.0, 2.0, 0.0, 0.0, 1.0, 1.0, 1.0, 2.0, 1.0};
  mesh.cells = {0, 1, 4, 3, 1, 2, 5, 4};
  mesh.region = {0, 1};
  return mesh;
}

std::map<std::string, double> step_values(int step) {
  return {{"theta", 1.0 + 0.1 * step}, {"newton_iterations", 3.0 + step}, {"residual_norm", 1e-10 / (step + 1)}};
}

std::vector<double> field(double scale) {
  std::vector<double> values(12);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = scale * (0.1 + i) / 3.0;
  return values;
}

class ResultFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("gyrify_result_file_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    path_ = (dir_ / "run.h5").string();
    partial_ = path_ + ".partial";
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
  std::string path_;
  std::string partial_;
};

TEST_F(ResultFileTest, RoundTripsEverything) {
  const MeshArrays mesh = small_mesh();
  {
    ResultFile out(path_);
    EXPECT_EQ(out.path(), path_);
    EXPECT_TRUE(fs::exists(partial_));
    out.write_scene(kScene);
    out.write_provenance({{"git_hash", "0123abc"}, {"ranks", "4"}, {"build_type", "Release"}, {"empty", ""}});
    out.set_attribute("mu", 1.25);
    out.set_attribute("mu", 2.5);  // overwrite
    out.write_mesh(mesh);
    for (int step = 0; step < 5; ++step) out.append_step(step_values(step));
    out.append_field(1.1, field(1.0));
    out.append_field(1.4, field(-2.0));
    out.set_status("interrupted");
    out.write_timings({{"assembly", 1.5}, {"solve", 0.25}});
    out.write_timings({{"solve", 0.75}, {"output", 0.125}});  // overwrite one, add one
    out.set_status("failed at theta = 1.4");
    out.set_status("converged");
    out.finish();
    EXPECT_TRUE(fs::exists(path_));
    EXPECT_FALSE(fs::exists(partial_));
  }

  ResultReader in(path_);
  EXPECT_EQ(in.scene(), kScene);
  EXPECT_EQ(in.status(), "converged");
  EXPECT_EQ(in.string_attribute("git_hash"), "0123abc");
  EXPECT_EQ(in.string_attribute("ranks"), "4");
  EXPECT_EQ(in.string_attribute("build_type"), "Release");
  EXPECT_EQ(in.string_attribute("empty"), "");
  EXPECT_EQ(in.numeric_attribute("mu"), 2.5);

  const MeshArrays back = in.mesh();
  EXPECT_EQ(back.nodes, mesh.nodes);
  EXPECT_EQ(back.cells, mesh.cells);
  EXPECT_EQ(back.region, mesh.region);

  for (const auto& [name, unused] : step_values(0)) {
    std::vector<double> expected;
    for (int step = 0; step < 5; ++step) expected.push_back(step_values(step).at(name));
    EXPECT_EQ(in.step_series(name), expected) << name;
  }

  EXPECT_EQ(in.field_thetas(), (std::vector<double>{1.1, 1.4}));
  EXPECT_EQ(in.displacement(0), field(1.0));
  EXPECT_EQ(in.displacement(1), field(-2.0));
  EXPECT_THROW(in.displacement(2), std::runtime_error);

  EXPECT_EQ(in.timings(), (std::map<std::string, double>{{"assembly", 1.5}, {"output", 0.125}, {"solve", 0.75}}));

  EXPECT_TRUE(in.has("/mesh/nodes"));
  EXPECT_TRUE(in.has("steps/theta"));
  EXPECT_TRUE(in.has("/fields/displacement"));
  EXPECT_FALSE(in.has("/steps/energy"));
  EXPECT_FALSE(in.has("/nothing/here"));
}

TEST_F(ResultFileTest, EmptyTextAndEmptyFileReadBack) {
  {
    ResultFile out(path_);
    out.write_scene("");
    out.set_status("");
    out.finish();
  }
  ResultReader in(path_);
  EXPECT_EQ(in.scene(), "");
  EXPECT_EQ(in.status(), "");
  EXPECT_TRUE(in.field_thetas().empty());
  EXPECT_TRUE(in.timings().empty());
  EXPECT_FALSE(in.has("/mesh"));
  EXPECT_THROW(in.mesh(), std::runtime_error);
  EXPECT_THROW(in.step_series("theta"), std::runtime_error);
  EXPECT_THROW(in.numeric_attribute("mu"), std::runtime_error);
}

TEST_F(ResultFileTest, DestroyedWithoutFinishLeavesReadablePartial) {
  {
    ResultFile out(path_);
    out.write_scene(kScene);
    for (int step = 0; step < 3; ++step) out.append_step(step_values(step));
    out.append_field(1.2, field(0.5));
  }
  EXPECT_FALSE(fs::exists(path_));
  ASSERT_TRUE(fs::exists(partial_));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);

  ResultReader in(partial_);
  EXPECT_EQ(in.scene(), kScene);
  EXPECT_EQ(in.step_series("theta"), (std::vector<double>{1.0, 1.1, 1.2}));
  EXPECT_EQ(in.displacement(0), field(0.5));
  EXPECT_FALSE(in.has("/status"));
}

TEST_F(ResultFileTest, KilledRunLeavesPartialReadableUpToLastStep) {
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      ResultFile out(path_);
      out.write_mesh(small_mesh());
      for (int step = 0; step < 4; ++step) out.append_step(step_values(step));
      out.append_field(1.3, field(3.0));
      ::raise(SIGKILL);  // no destructor, no close: only what append_* flushed is on disk
    } catch (...) {
    }
    ::_exit(1);  // never run the rest of the test program in the child
  }
  int wait_status = 0;
  ASSERT_EQ(::waitpid(child, &wait_status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(wait_status));

  EXPECT_FALSE(fs::exists(path_));
  ResultReader in(partial_);
  EXPECT_EQ(in.step_series("newton_iterations"), (std::vector<double>{3.0, 4.0, 5.0, 6.0}));
  EXPECT_EQ(in.mesh().cells, small_mesh().cells);
  EXPECT_EQ(in.field_thetas(), (std::vector<double>{1.3}));
  EXPECT_EQ(in.displacement(0), field(3.0));
}

TEST_F(ResultFileTest, MismatchedStepNamesThrow) {
  ResultFile out(path_);
  out.append_step(step_values(0));

  auto missing = step_values(1);
  missing.erase("theta");
  EXPECT_THROW(out.append_step(missing), std::runtime_error);
  auto extra = step_values(1);
  extra["energy"] = 1.0;
  EXPECT_THROW(out.append_step(extra), std::runtime_error);
  auto renamed = missing;
  renamed["energy"] = 1.0;
  EXPECT_THROW(out.append_step(renamed), std::runtime_error);
  EXPECT_THROW(out.append_step({}), std::runtime_error);

  out.append_step(step_values(1));  // still usable after a rejected call
  out.finish();
  ResultReader in(path_);
  EXPECT_EQ(in.step_series("theta"), (std::vector<double>{1.0, 1.1}));
  EXPECT_FALSE(in.has("/steps/energy"));
}

TEST_F(ResultFileTest, FieldOfWrongSizeThrows) {
  ResultFile out(path_);
  out.write_mesh(small_mesh());  // 6 nodes
  EXPECT_THROW(out.append_field(1.0, std::vector<double>(10)), std::runtime_error);
  EXPECT_THROW(out.append_field(1.0, std::vector<double>(11)), std::runtime_error);
  out.append_field(1.0, field(1.0));

  ResultFile other((dir_ / "other.h5").string());
  other.append_field(1.0, std::vector<double>(8));  // the first field fixes 4 nodes
  EXPECT_THROW(other.append_field(1.1, field(1.0)), std::runtime_error);
  EXPECT_THROW(other.write_mesh(small_mesh()), std::runtime_error);
}

// A field on more nodes than one HDF5 chunk holds (65 536, the study's meshes have up to 2^20
// cells) is stored whole: every node's value reads back, the last chunk's partly filled.
TEST_F(ResultFileTest, FieldLargerThanAChunkIsStoredWhole) {
  const std::size_t nodes = 3 * 65536 + 17;
  std::vector<double> first(2 * nodes), second(2 * nodes);
  for (std::size_t i = 0; i < first.size(); ++i) {
    first[i] = 1e-3 * double(i);
    second[i] = -0.5 * double(i % 977);
  }
  {
    ResultFile out(path_);
    out.append_field(1.0, first);
    out.append_field(1.5, second);
    out.finish();
  }
  const ResultReader in(path_);
  EXPECT_EQ(in.displacement(0), first);
  EXPECT_EQ(in.displacement(1), second);
}

TEST_F(ResultFileTest, SpectrumStoredWithTheFields) {
  {
    ResultFile out(path_);
    out.write_mesh(small_mesh());
    out.append_field(1.0, field(1.0), {0.5, 0.25, 0.125});
    out.append_field(1.5, field(1.5), {1.0, 2.0, 3.0});
    EXPECT_THROW(out.append_field(2.0, field(2.0), {1.0}), std::runtime_error);
    EXPECT_THROW(out.append_field(2.0, field(2.0)), std::runtime_error);
    out.set_attribute("theta_c_reason", std::string("never reached"));
    out.finish();
  }
  const ResultReader in(path_);
  EXPECT_EQ(in.spectrum(0), (std::vector<double>{0.5, 0.25, 0.125}));
  EXPECT_EQ(in.spectrum(1), (std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_THROW(in.spectrum(2), std::runtime_error);
  EXPECT_EQ(in.string_attribute("theta_c_reason"), "never reached");

  ResultFile without((dir_ / "none.h5").string());  // no spectrum at the first field: none ever
  without.append_field(1.0, field(1.0));
  EXPECT_THROW(without.append_field(1.1, field(1.1), {1.0}), std::runtime_error);
}

// The stress fields of the small mesh's two cells, distinct per value.
StressFields stress(double scale) {
  StressFields s;
  s.cauchy_stress = {-scale, 0.5 * scale, 0.25, -0.125 * scale, 1.0, 2.0, 3.0, 4.0 * scale};
  s.pressure = {0.1 * scale, -0.2};
  s.von_mises = {0.3, 0.4 * scale};
  s.elastic_J = {0.9, 1.0};
  s.growth = {1.0, 1.0 + scale};
  return s;
}

void expect_same_stress(const StressFields& a, const StressFields& b) {
  EXPECT_EQ(a.cauchy_stress, b.cauchy_stress);
  EXPECT_EQ(a.pressure, b.pressure);
  EXPECT_EQ(a.von_mises, b.von_mises);
  EXPECT_EQ(a.elastic_J, b.elastic_J);
  EXPECT_EQ(a.growth, b.growth);
}

// Stored with every field, one row per cell, kept by a checkpoint and continued after a resume.
TEST_F(ResultFileTest, StressFieldsStoredWithTheFieldsAndContinuedAfterAResume) {
  {
    ResultFile out(path_);
    out.write_mesh(small_mesh());
    out.append_field(1.0, field(1.0), {}, stress(1.0));
    StressFields three_cells = stress(2.0);
    three_cells.pressure.push_back(0.0);
    EXPECT_THROW(out.append_field(1.5, field(1.5), {}, three_cells), std::runtime_error);
    EXPECT_THROW(out.append_field(1.5, field(1.5)), std::runtime_error);  // at every field or none
    RunCheckpoint state;
    state.last_theta = 1.0;
    state.displacement = field(1.0);
    out.write_checkpoint(state);
  }
  {
    ResultFile resumed(path_, ResultFile::Resume{});
    resumed.append_field(1.5, field(1.5), {}, stress(2.0));
    resumed.finish();
  }
  const ResultReader in(path_);
  EXPECT_EQ(in.field_thetas(), (std::vector<double>{1.0, 1.5}));
  expect_same_stress(in.stress(0), stress(1.0));
  expect_same_stress(in.stress(1), stress(2.0));
  EXPECT_THROW(in.stress(2), std::runtime_error);
  EXPECT_EQ(in.array("/fields/cauchy_stress").size(), 2u * 2u * 4u);

  ResultFile without((dir_ / "none.h5").string());  // none at the first field: none ever
  without.write_mesh(small_mesh());
  without.append_field(1.0, field(1.0));
  EXPECT_THROW(without.append_field(1.1, field(1.1), {}, stress(1.0)), std::runtime_error);
  without.finish();
  EXPECT_TRUE(ResultReader((dir_ / "none.h5").string()).stress(0).empty());
}

// The view file carries the stress state of each stored step as cell attributes: the Cauchy
// stress as a symmetric tensor in VTK's order (xx, yy, zz, xy, yz, xz), the rest as they are.
TEST_F(ResultFileTest, ViewFileCarriesTheStressFields) {
  {
    ResultFile out(path_);
    out.write_mesh(small_mesh());
    out.append_field(1.0, field(1.0), {}, stress(1.0));
    out.append_field(1.5, field(1.5), {}, stress(2.0));
    out.finish();
  }
  const std::vector<std::int64_t> source = {0, 1, 2, 3, 4, 5};
  const MeshArrays mesh = small_mesh();
  write_view_file(path_, source, mesh.nodes, mesh.cells);
  const ResultReader view(view_path_for(path_));
  for (std::size_t k = 0; k < 2; ++k) {
    const StressFields s = stress(k == 0 ? 1.0 : 2.0);
    const std::string step = k == 0 ? "/000000" : "/000001";
    const std::vector<double>& c = s.cauchy_stress;
    EXPECT_EQ(view.array("/viz/cauchy_stress" + step),
              (std::vector<double>{c[0], c[1], c[3], c[2], 0.0, 0.0, c[4], c[5], c[7], c[6], 0.0, 0.0}));
    EXPECT_EQ(view.array("/viz/pressure" + step), s.pressure);
    EXPECT_EQ(view.array("/viz/von_mises" + step), s.von_mises);
    EXPECT_EQ(view.array("/viz/elastic_J" + step), s.elastic_J);
    EXPECT_EQ(view.array("/viz/growth" + step), s.growth);
  }
}

TEST_F(ResultFileTest, SecondWriterToTheSameFileIsRefusedAndTheFirstIsKept) {
  ResultFile first(path_);
  first.append_step({{"theta", 1.0}});
  const pid_t child = fork();
  if (child == 0) {  // another process: HDF5's lock is per process
    int code = 0;
    try {
      ResultFile second(path_);
      code = 1;  // must not get here
    } catch (const std::runtime_error& e) {
      code = std::string(e.what()).find(
                 "another process holds this file (a run writing it, or a program reading it)") != std::string::npos
                 ? 0
                 : 2;
    }
    _exit(code);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  first.append_step({{"theta", 1.1}});
  first.finish();
  EXPECT_EQ(ResultReader(path_).step_series("theta"), (std::vector<double>{1.0, 1.1}));
}

TEST_F(ResultFileTest, RerunReplacesEarlierResult) {
  for (const std::string status : {"failed at theta = 1.2", "converged"}) {
    ResultFile out(path_);
    out.set_status(status);
    out.finish();
  }
  EXPECT_EQ(ResultReader(path_).status(), "converged");
  EXPECT_FALSE(fs::exists(partial_));
}

TEST_F(ResultFileTest, UseAfterFinishThrows) {
  ResultFile out(path_);
  out.finish();
  EXPECT_THROW(out.set_status("converged"), std::runtime_error);
  EXPECT_THROW(out.finish(), std::runtime_error);
}

TEST_F(ResultFileTest, ErrorsNameTheFileAndOperation) {
  const std::string missing = (dir_ / "missing.h5").string();
  try {
    ResultReader in(missing);
    FAIL() << "opened a missing file";
  } catch (const std::runtime_error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(missing), std::string::npos) << message;
    EXPECT_NE(message.find("open file"), std::string::npos) << message;
  }
  EXPECT_THROW(ResultFile((dir_ / "no_dir" / "run.h5").string()), std::runtime_error);
}

}  // namespace
}  // namespace gyrify

TEST(XdmfIndex, ReferencesEveryStoredStepOfTheResultFile) {
  using namespace gyrify;
  const XdmfLayout layout{"run.h5", 6, 2, 4, {1.0, 1.5}};
  const std::string x = xdmf_text(layout);
  auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (auto at = x.find(what); at != std::string::npos; at = x.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("<Grid Name=\"theta "), 2u);
  EXPECT_EQ(count("<Time Value=\"1\"/>"), 1u);
  EXPECT_EQ(count("<Time Value=\"1.5\"/>"), 1u);
  EXPECT_EQ(count("run.h5:/viz/cells"), 2u);
  EXPECT_EQ(count("run.h5:/viz/region"), 2u);
  // Per step: plain datasets of the seam-cut view (no Function, no HyperSlab: ParaView 5.11's
  // reader crashes on the one and skips the other), named by the step's index.
  EXPECT_EQ(count("run.h5:/viz/points/000000<"), 1u);
  EXPECT_EQ(count("run.h5:/viz/points/000001<"), 1u);
  EXPECT_EQ(count("run.h5:/viz/displacement/000001<"), 1u);
  EXPECT_EQ(count("Dimensions=\"6 2\""), 4u);
  // The stress state of each cell, per step (docs/observables.md, Stress fields).
  EXPECT_EQ(count("<Attribute Name=\"cauchy_stress\" AttributeType=\"Tensor6\" Center=\"Cell\">"), 2u);
  EXPECT_EQ(count("run.h5:/viz/cauchy_stress/000001<"), 1u);
  EXPECT_EQ(count("Dimensions=\"2 6\""), 2u);
  for (const char* name : {"pressure", "von_mises", "elastic_J", "growth"}) {
    EXPECT_EQ(count(std::string("<Attribute Name=\"") + name + "\" AttributeType=\"Scalar\" Center=\"Cell\">"), 2u);
    EXPECT_EQ(count(std::string("run.h5:/viz/") + name + "/000000<"), 1u) << name;
  }
  EXPECT_EQ(count("Function"), 0u);
  EXPECT_EQ(count("HyperSlab"), 0u);
  EXPECT_EQ(count("NumberOfElements=\"2\""), 2u);
  EXPECT_EQ(count("<"), count(">"));
  EXPECT_EQ(xdmf_path_for("out/run.h5"), "out/run.xdmf");
  EXPECT_EQ(xdmf_path_for("run.hdf5"), "run.hdf5.xdmf");
  EXPECT_EQ(view_path_for("out/run.h5"), "out/run.viz.h5");
}
