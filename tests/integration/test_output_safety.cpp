// The output path of `gyrify run` is checked before anything is computed: a run writes only its
// result and its own companions (.partial, .checkpoint, .checkpoint.tmp, the XDMF index), and
// replaces only such files of an earlier run. Whatever else sits at one of those paths (the scene
// itself, a directory, a FIFO, a symbolic link, a file of another kind) makes the run stop at once
// with exit 2 and one line naming the path, and is left exactly as it was.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "tests/integration/GyrifyProcess.hpp"

namespace fs = std::filesystem;
using namespace gyrify_test;

namespace {

const char* kScene = R"(geometry:
  width: 4.0
  height: 4.0
  thickness: {base: 0.3, amplitude: 0.1, period: 4.0}
mesh: {cells_x: 16, gray_cells: 2}
growth: {start: 1.0, stop: 1.04, step: 0.02}
)";

int line_count(const std::string& text) {
  int lines = 0;
  for (char c : text) lines += c == '\n';
  return lines;
}

struct Occupied {
  const char* name;
  const char* output;    // the -o given (in the scratch folder)
  const char* occupied;  // the path that is in the way (the output or a companion)
  std::function<void(const fs::path&)> make;
  std::function<bool(const fs::path&)> unchanged;
  const char* why;  // substring of the message
};

void text_file(const fs::path& p) { std::ofstream(p) << "a user's notes\n"; }
bool still_text(const fs::path& p) { return file_bytes(p) == "a user's notes\n"; }

class OccupiedOutput : public ::testing::TestWithParam<Occupied> {};

TEST_P(OccupiedOutput, IsRefusedBeforeComputingAndLeftAlone) {
  const Occupied& o = GetParam();
  const fs::path dir = work_dir() / o.name;
  fs::create_directories(dir);
  const fs::path scene = dir / "scene.yaml";
  std::ofstream(scene) << kScene;
  const fs::path occupied = dir / o.occupied;
  if (o.make) o.make(occupied);
  const ProcessResult r = run("run " + scene.string() + " -o " + (dir / o.output).string() + " --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(line_count(r.output), 1) << r.output;
  EXPECT_NE(r.output.find(occupied.filename().string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(o.why), std::string::npos) << r.output;
  EXPECT_TRUE(o.unchanged(occupied)) << occupied;
  EXPECT_EQ(file_bytes(scene), kScene);
  EXPECT_FALSE(fs::exists(dir / (std::string(o.output) + ".partial")));
}

INSTANTIATE_TEST_SUITE_P(
    Cli, OccupiedOutput,
    ::testing::Values(
        Occupied{"the_scene", "scene.yaml", "scene.yaml", nullptr,
                 [](const fs::path& p) { return file_bytes(p) == kScene; }, "is the run's input"},
        Occupied{"empty_directory", "out.h5", "out.h5", [](const fs::path& p) { fs::create_directory(p); },
                 [](const fs::path& p) { return fs::is_directory(p) && fs::is_empty(p); }, "is a directory"},
        Occupied{"full_directory", "out.h5", "out.h5",
                 [](const fs::path& p) {
                   fs::create_directory(p);
                   text_file(p / "kept");
                 },
                 [](const fs::path& p) { return still_text(p / "kept"); }, "is a directory"},
        Occupied{"fifo", "out.h5", "out.h5", [](const fs::path& p) { ASSERT_EQ(::mkfifo(p.c_str(), 0600), 0); },
                 [](const fs::path& p) { return fs::is_fifo(p); }, "not a regular file"},
        Occupied{"symbolic_link", "out.h5", "out.h5",
                 [](const fs::path& p) {
                   text_file(p.parent_path() / "target");
                   fs::create_symlink(p.parent_path() / "target", p);
                 },
                 [](const fs::path& p) { return fs::is_symlink(p) && still_text(p); }, "symbolic link"},
        Occupied{"text_file", "out.h5", "out.h5", text_file, still_text, "not an HDF5 file"},
        Occupied{"text_as_index", "out.h5", "out.xdmf", text_file, still_text, "not an XDMF file"},
        Occupied{"directory_as_checkpoint", "out.h5", "out.h5.checkpoint",
                 [](const fs::path& p) { fs::create_directory(p); },
                 [](const fs::path& p) { return fs::is_directory(p); }, "is a directory"}),
    [](const auto& info) { return std::string(info.param.name); });

// A missing directory is created; a second run to the same path replaces the first's result
// (a file the program wrote) and its index.
TEST(Cli, MissingOutputDirectoryIsCreatedAndARerunReplacesItsOwnResult) {
  const fs::path dir = work_dir() / "rerun";
  fs::create_directories(dir);
  const fs::path scene = dir / "scene.yaml";
  std::ofstream(scene) << kScene;
  const fs::path out = dir / "new" / "deeper" / "r.h5";
  for (int k = 0; k < 2; ++k) {
    const ProcessResult r = run("run " + scene.string() + " -o " + out.string() + " --quiet");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(fs::is_regular_file(out));
    EXPECT_TRUE(fs::is_regular_file(dir / "new" / "deeper" / "r.xdmf"));
    EXPECT_FALSE(fs::exists(out.string() + ".partial"));
  }
}

// A .partial file another process holds (a reader, as h5py holds an open file, or a writer) is
// neither truncated nor written: the run ends with exit 2 and one line saying so, not HDF5's
// "unable to lock file" text.
TEST(Cli, APartialFileHeldByAnotherProcessIsLeftAlone) {
  const fs::path dir = work_dir() / "held";
  fs::create_directories(dir);
  const fs::path scene = dir / "scene.yaml";
  std::ofstream(scene) << kScene;
  const fs::path partial = dir / "r.h5.partial";
  const std::string bytes = std::string("\x89HDF\r\n\x1a\n", 8) + "held by a reader";
  std::ofstream(partial, std::ios::binary) << bytes;
  for (const int kind : {LOCK_SH, LOCK_EX}) {
    const int fd = open(partial.c_str(), O_RDONLY);
    ASSERT_EQ(flock(fd, kind | LOCK_NB), 0);
    const ProcessResult r = run("run " + scene.string() + " -o " + (dir / "r.h5").string() + " --quiet");
    close(fd);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("r.h5.partial: another process holds this file"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("unable to lock"), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_EQ(file_bytes(partial), bytes);
  }
}

}  // namespace
