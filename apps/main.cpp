// gyrify: growth-driven folding of a two-layer slab. Always an MPI program (plain `gyrify ...`
// runs on one rank). Subcommands: run, check, stability, sweep (apps/Help.cpp: their usage).
#include <malloc.h>
#include <mpi.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>
#include <vector>

#include <Tpetra_Core.hpp>

#include "apps/Commands.hpp"
#include "apps/Help.hpp"
#include "apps/Provenance.hpp"
#include "apps/StopSignal.hpp"

// Free heap memory is returned to the system only above this much (bytes).
constexpr int kMallocTrimThreshold = 1 << 30;

namespace {

int unknown_command(const std::string& command) {
  std::fprintf(stderr, "gyrify: unknown command '%s'\n%s", command.c_str(), gyrify::usage_of(""));
  return gyrify::kExitUsage;
}

int dispatch(const std::string& command, const std::vector<std::string>& args, bool root) {
  if (command == "run") return gyrify::run_command(args);
  if (command == "check") return gyrify::check_command(args);
  if (command == "stability") return gyrify::stability_command(args);
  if (command == "sweep") return gyrify::sweep_command(args);
  return root ? unknown_command(command) : gyrify::kExitUsage;
}

// Why the folder for temporary files cannot serve (TMPDIR set to a file, a missing or read-only
// folder), or "": Open MPI keeps its session files there and would otherwise end the program
// with its own banner and exit code before gyrify could say anything.
std::string temporary_folder_problem() {
  const char* dir = std::getenv("TMPDIR");
  if (dir == nullptr || *dir == '\0') return "";
  struct stat s {};
  if (::stat(dir, &s) != 0) return std::string("TMPDIR=") + dir + ": " + std::strerror(errno);
  if (!S_ISDIR(s.st_mode)) return std::string("TMPDIR=") + dir + ": is not a directory";
  if (::access(dir, W_OK | X_OK) != 0) return std::string("TMPDIR=") + dir + ": cannot write: " + std::strerror(errno);
  return "";
}

// The one handler of every command: whatever escapes it (a full disk, memory exhausted, a solver
// library's exception) ends in one line and exit 3, never in std::terminate. The process ends at
// once (std::_Exit, after the result file's status was written by the run): a library in a
// failed state (HDF5 after a failed write) must not run its shutdown. A failure on some ranks
// only would leave the others waiting in a collective, so with more than one rank the whole job
// is ended with MPI_Abort and the same exit code.
[[noreturn]] void failed(const char* command, std::string what, bool mpi) {
  for (char& c : what)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  int rank = 0, size = 1;
  if (mpi) {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
  }
  if (size > 1)
    std::fprintf(stderr, "gyrify %s: failed on rank %d: %s\n", command, rank, what.c_str());
  else
    std::fprintf(stderr, "gyrify %s: failed: %s\n", command, what.c_str());
  std::fflush(stdout);
  std::fflush(stderr);
  if (size > 1) MPI_Abort(MPI_COMM_WORLD, gyrify::kExitFailed);
  std::_Exit(gyrify::kExitFailed);
}

template <class Body>
int guarded(const char* command, bool mpi, Body body) {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    failed(command, "out of memory (the scene needs more than this machine gives; gyrify check estimates it)", mpi);
  } catch (const std::exception& e) {
    failed(command, e.what(), mpi);
  } catch (...) {
    failed(command, "an unknown exception", mpi);
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Help first: before MPI and Kokkos read (and answer) the arguments themselves.
  if (gyrify::asks_for_help(argc, argv)) {
    const std::string command = argc > 1 ? argv[1] : "";
    if (!command.empty() && command[0] != '-' && !gyrify::is_command(command)) return unknown_command(command);
    std::fputs(gyrify::usage_of(command), stdout);
    return 0;
  }
  if (const std::string problem = temporary_folder_problem(); !problem.empty()) {
    std::fprintf(stderr, "gyrify: %s (the folder for temporary files; unset it or name a writable folder)\n",
                 problem.c_str());
    return gyrify::kExitUsage;
  }
  // A sweep's driver starts and watches runs (mpirun children): it must not be an MPI process.
  if (argc >= 2 && !std::strcmp(argv[1], "sweep") && !(argc >= 3 && !std::strcmp(argv[2], "task")))
    return guarded("sweep", false,
                   [&] { return gyrify::sweep_command(std::vector<std::string>(argv + 2, argv + argc)); });
  gyrify::install_stop_signals();  // before MPI starts: a run may be stopped at any time
  // Large blocks from the heap, never mmap'd and unmapped: the direct route's factorisation
  // allocates and frees its workspace (hundreds of MB at 200k unknowns) at every Newton iteration,
  // and fresh mappings cost a page fault per page each time (a third of the factorisation time;
  // docs/performance.md).
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, kMallocTrimThreshold);
  Tpetra::ScopeGuard scope(&argc, &argv);
  const bool root = Tpetra::getDefaultComm()->getRank() == 0;
  if (argc < 2) {
    if (root) std::fputs(gyrify::usage_of(""), stderr);
    return gyrify::kExitUsage;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  if (command == "--version") {
    if (root) std::printf("gyrify %s\n", gyrify::git_hash());
    return 0;
  }
  return guarded(command.c_str(), true, [&] { return dispatch(command, args, root); });
}
