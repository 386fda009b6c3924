#include "jobs/LocalRunner.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <map>
#include <sstream>
#include <thread>

#include "engine/files/SafeFiles.hpp"
#include "jobs/PointStatus.hpp"

namespace gyrify {
namespace {

volatile sig_atomic_t g_stop = 0;
extern "C" void on_stop(int) { g_stop = 1; }

std::vector<std::string> launcher() {
  const char* env = std::getenv("GYRIFY_MPIEXEC");
  std::vector<std::string> words;
  std::istringstream in(env && *env ? env : "mpirun");
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

// Starts one point; returns the child's pid.
pid_t start_point(const SweepPoint& p, const SweepSpec& spec, std::size_t count, const LocalRunOptions& o) {
  std::vector<std::string> args = launcher();
  const bool open_mpi = args.size() == 1 && (args[0] == "mpirun" || args[0] == "mpiexec");
  args.insert(args.end(), {"-np", std::to_string(spec.resources.ranks)});
  // Open MPI binds each job's ranks to the first cores: concurrent points would share them.
  if (open_mpi) args.insert(args.end(), {"--bind-to", "none", "--oversubscribe"});
  args.insert(args.end(), {o.program, "sweep", "task", o.sweep_path, "--index", std::to_string(p.index)});
  if (o.retry_failed) args.push_back("--retry-failed");
  const std::string log = point_stem(spec, p.index, count) + ".log";
  const pid_t pid = fork();
  if (pid != 0) return pid;
  // child
  prctl(PR_SET_PDEATHSIG, SIGUSR1);
  // The log, never through a symbolic link, locked while the point runs (the lock lives as long as
  // the open file, which mpirun inherits): a second runner of the same sweep leaves it alone.
  const int fd = open_for_append(log);
  if (fd < 0) {
    std::fprintf(stderr, "gyrify sweep run: %s: %s\n", log.c_str(), std::strerror(errno));
    _exit(schema::kExitUsage);
  }
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) _exit(schema::kExitIncomplete);  // another runner has it
  dup2(fd, STDOUT_FILENO);
  dup2(fd, STDERR_FILENO);
  close(fd);
  if (geteuid() == 0) {  // Open MPI refuses root unless told
    setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
    setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  }
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  execvp(argv[0], argv.data());
  std::fprintf(stderr, "gyrify sweep run: cannot start %s\n", argv[0]);
  _exit(127);
}

std::string clock_text(double seconds) {
  char buf[32];
  const long s = long(seconds + 0.5);
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  return buf;
}

// The counts of a local sweep run.
struct RunnerCounts {
  std::size_t done = 0, failed = 0, elsewhere = 0, skipped = 0;
  std::size_t finished_here = 0, interrupted = 0, broken = 0;
};

// The points to run, in order; the others counted by their state.
std::deque<std::size_t> plan(const SweepSpec& spec, const std::vector<SweepPoint>& points, bool retry_failed,
                             RunnerCounts& c) {
  std::deque<std::size_t> queue;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const PointState state = point_status(point_result(spec, int(i), points.size()), points[i].hash).state;
    if (should_run(state, retry_failed))
      queue.push_back(i);
    else if (state == PointState::done)
      ++c.done;
    else if (state == PointState::running)
      ++c.elsewhere;  // another runner has it
    else
      ++c.failed;
  }
  c.skipped = c.done;
  return queue;
}

// Counts a finished point by its files (and exit code); prints what went wrong, if anything.
// `stopping`: the runner asked its points to stop (a point still loading its libraries then ends
// by the signal itself, before it could catch it).
void reap(const SweepSpec& spec, const std::vector<SweepPoint>& points, std::size_t i, int wait_status, bool stopping,
          bool print, bool on_terminal, RunnerCounts& c) {
  const std::size_t n = points.size();
  const PointStatus s = point_status(point_result(spec, int(i), n), points[i].hash);
  const int code = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : 128 + WTERMSIG(wait_status);
  std::string problem;
  if (s.state == PointState::done)
    ++c.done, ++c.finished_here;
  else if (s.state == PointState::failed)
    ++c.failed, ++c.finished_here, problem = s.detail;
  else if (code == schema::kExitIncomplete)
    ++c.elsewhere;  // its log is another runner's, or its result another process's
  else if (code == schema::kExitInterrupted || (stopping && code == 128 + SIGUSR1))
    ++c.interrupted;  // checkpointed, or stopped while still loading (nothing written): rerun resumes it
  else
    ++c.broken, problem = "ended with exit code " + std::to_string(code) + " and no result (" +
                          point_stem(spec, int(i), n) + ".log)";
  if (print && !problem.empty())
    std::fprintf(stderr, "%spoint %zu (%s): %s\n", on_terminal ? "\r\033[K" : "", i,
                 describe_parameters(points[i]).c_str(), problem.c_str());
}

void draw_progress(const SweepSpec& spec, std::size_t n, const RunnerCounts& c, std::size_t running,
                   std::size_t pending, double elapsed) {
  const std::size_t left = pending + running;
  const std::string eta =
      c.finished_here ? ", ~" + clock_text(elapsed / double(c.finished_here) * double(left)) + " left" : "";
  std::fprintf(stderr, "\r\033[Ksweep %s: %zu/%zu done, %zu running, %zu failed, %zu pending | %s%s", spec.name.c_str(),
               c.done, n, running, c.failed, pending, clock_text(elapsed).c_str(), eta.c_str());
}

// SIGINT and SIGTERM set g_stop: the loop below checkpoints the running points and ends.
void catch_stop_signals() {
  g_stop = 0;
  struct sigaction sa {};
  sa.sa_handler = on_stop;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

}  // namespace

int run_sweep_locally(const SweepSpec& spec, const std::vector<SweepPoint>& points, const LocalRunOptions& o) {
  using clock = std::chrono::steady_clock;
  const std::size_t n = points.size();
  RunnerCounts c;
  std::deque<std::size_t> queue = plan(spec, points, o.retry_failed, c);
  const bool show = !o.quiet && isatty(STDERR_FILENO);
  if (!o.quiet)
    std::fprintf(stderr, "sweep %s: %zu points, %zu done already, %zu to run, %d at a time%s\n", spec.name.c_str(), n,
                 c.done, queue.size(), o.jobs,
                 c.elsewhere ? (", " + std::to_string(c.elsewhere) + " running elsewhere").c_str() : "");
  catch_stop_signals();
  std::map<pid_t, std::size_t> running;
  const auto t0 = clock::now();
  bool stopping = false;
  auto last_draw = clock::now() - std::chrono::seconds(10);
  while ((!stopping && !queue.empty()) || !running.empty()) {  // a stop leaves the queue pending
    if (g_stop && !stopping) {
      stopping = true;
      for (const auto& [pid, i] : running) kill(pid, SIGUSR1);  // checkpoint and exit
      if (!o.quiet)
        std::fprintf(stderr, "\nsweep %s: stopping, %zu running points checkpoint\n", spec.name.c_str(),
                     running.size());
    }
    while (!stopping && !queue.empty() && running.size() < std::size_t(o.jobs)) {
      const std::size_t i = queue.front();
      queue.pop_front();
      running[start_point(points[i], spec, n, o)] = i;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0 && running.count(pid)) {
      const std::size_t i = running[pid];
      running.erase(pid);
      reap(spec, points, i, status, stopping, !o.quiet, show, c);
      continue;
    }
    if (show && clock::now() - last_draw > std::chrono::milliseconds(500)) {
      last_draw = clock::now();
      draw_progress(spec, n, c, running.size(), queue.size(), std::chrono::duration<double>(clock::now() - t0).count());
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  const double elapsed = std::chrono::duration<double>(clock::now() - t0).count();
  if (show) std::fprintf(stderr, "\r\033[K");
  if (!o.quiet)
    std::fprintf(
        stderr,
        "sweep %s: %zu/%zu done (%zu skipped as done before), %zu failed, %zu interrupted, %zu without result, "
        "%zu not started; %.1f s\n",
        spec.name.c_str(), c.done, n, c.skipped, c.failed, c.interrupted, c.broken, queue.size(), elapsed);
  if (c.elsewhere && !o.quiet)
    std::fprintf(stderr, "sweep %s: %zu points are being run by another process; run again when it ends\n",
                 spec.name.c_str(), c.elsewhere);
  if (stopping || c.interrupted) return schema::kExitInterrupted;
  if (c.failed || c.broken) return schema::kExitFailed;
  return c.elsewhere ? schema::kExitIncomplete : schema::kExitConverged;
}

}  // namespace gyrify
