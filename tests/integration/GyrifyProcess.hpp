// Runs the gyrify program as a separate process from a test (the test itself is not an MPI
// program, so it may start mpirun), in a scratch folder per test process.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace gyrify_test {

namespace fs = std::filesystem;

struct ProcessResult {
  int exit_code;
  std::string output;  // stdout + stderr
};

inline fs::path work_dir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("gyrify_cli_" + std::to_string(getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

inline fs::path write_scene(const std::string& name, const std::string& text) {
  const fs::path p = work_dir() / name;
  std::ofstream(p) << text;
  return p;
}

inline ProcessResult run(const std::string& args, int ranks = 1) {
  std::string cmd = "cd " + work_dir().string() + " && ";
  if (ranks > 1) cmd += "mpirun --allow-run-as-root --oversubscribe -np " + std::to_string(ranks) + " ";
  cmd += std::string(GYRIFY_BINARY) + " " + args + " 2>&1";
  ProcessResult r{0, ""};
  FILE* pipe = popen(cmd.c_str(), "r");
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe)) r.output += buf;
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace gyrify_test
