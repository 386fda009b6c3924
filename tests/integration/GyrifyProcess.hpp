// Runs the gyrify program as a separate process from a test (the test itself is not an MPI
// program, so it may start mpirun), in a scratch folder per test process.
#pragma once

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace gyrify_test {

namespace fs = std::filesystem;

struct ProcessResult {
  int exit_code;
  std::string output;  // stdout + stderr
};

inline fs::path work_dir() {
  // A new folder of this process's own (mkdtemp, which replaces the template's six X with a
  // unique suffix): a folder left by an earlier process of the same pid is never reused.
  static const fs::path dir = [] {
    std::string name = (fs::temp_directory_path() / ("gyrify_cli_" + std::to_string(getpid()) + "_XXXXXX")).string();
    if (!mkdtemp(name.data())) throw std::runtime_error("cannot create a scratch folder " + name);
    return fs::path(name);
  }();
  return dir;
}

inline fs::path write_scene(const std::string& name, const std::string& text) {
  const fs::path p = work_dir() / name;
  std::ofstream(p) << text;
  return p;
}

// `environment`: assignments put before the command ("TMPDIR=/x").
inline ProcessResult run(const std::string& args, int ranks = 1, const std::string& environment = "") {
  std::string cmd = "cd " + work_dir().string() + " && " + environment + (environment.empty() ? "" : " ");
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

// Starts gyrify in the scratch folder without waiting (stdout + stderr to `log` there); returns
// its pid. For tests that signal a run or a sweep runner.
inline pid_t spawn(const std::vector<std::string>& args, const std::string& log) {
  const pid_t pid = fork();
  if (pid != 0) return pid;
  if (chdir(work_dir().c_str()) != 0) _exit(126);
  FILE* out = std::freopen(log.c_str(), "a", stdout);
  if (out) dup2(fileno(stdout), fileno(stderr));
  std::vector<std::string> words = args;
  words.insert(words.begin(), GYRIFY_BINARY);
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  execv(argv[0], argv.data());
  _exit(127);
}

// Exit code of a spawned process (waits for it); -signal if a signal ended it.
inline int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

// Exit code of a spawned process that must end within `seconds`; if it does not, it is killed
// (with its process group's mpirun children left to their own stop) and -1000 is returned.
inline int wait_exit_within(pid_t pid, double seconds) {
  for (int k = 0; k < int(seconds * 20); ++k) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
    usleep(50000);
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  return -1000;
}

// The whole content of a file ("" if it cannot be read).
inline std::string file_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::string bytes;
  for (char c; in.get(c);) bytes += c;
  return bytes;
}

}  // namespace gyrify_test
