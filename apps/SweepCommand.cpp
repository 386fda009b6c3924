// gyrify sweep expand|run|status|reduce|task SWEEP.yaml: sweeps over scene keys (jobs/).
// All but `task` are plain processes that start, watch or read runs; `task` is one MPI run of
// one point (apps/Simulation.hpp), what a SLURM array task or the local runner starts.
#include <limits.h>
#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <optional>

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Core.hpp>

#include "apps/Commands.hpp"
#include "apps/Help.hpp"
#include "apps/Provenance.hpp"
#include "apps/Simulation.hpp"
#include "engine/files/SafeFiles.hpp"
#include "engine/io/OutputPath.hpp"
#include "engine/io/ResultFile.hpp"
#include "jobs/LocalRunner.hpp"
#include "jobs/PhaseMap.hpp"
#include "jobs/PointStatus.hpp"
#include "jobs/SlurmScript.hpp"
#include "jobs/SweepPoints.hpp"

namespace gyrify {
namespace {

namespace fs = std::filesystem;

struct SweepArguments {
  std::string action, sweep_path, output;
  int jobs = 1, index = -1;
  bool dry_run = false, retry_failed = false, quiet = false, all = false;
};

std::optional<SweepArguments> parse(const std::vector<std::string>& args) {
  SweepArguments a;
  if (args.empty()) return std::nullopt;
  a.action = args[0];
  for (std::size_t k = 1; k < args.size(); ++k) {
    const std::string& s = args[k];
    auto value = [&]() -> std::string {
      if (k + 1 >= args.size()) throw std::runtime_error(s + " needs a value");
      return args[++k];
    };
    auto count = [&]() {
      const std::string text = value();
      int n = 0;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
      if (ec != std::errc() || end != text.data() + text.size() || n < 0)
        throw std::runtime_error(s + " " + text + ": expected a whole number >= 0");
      return n;
    };
    if (s == "-j" || s == "--jobs")
      a.jobs = count();
    else if (s == "--index")
      a.index = count();
    else if (s == "-o" || s == "--output")
      a.output = value();
    else if (s == "--dry-run")
      a.dry_run = true;
    else if (s == "--retry-failed")
      a.retry_failed = true;
    else if (s == "--quiet" || s == "-q")
      a.quiet = true;
    else if (s == "--all")
      a.all = true;
    else if (!s.empty() && s[0] == '-')
      throw std::runtime_error("unknown option " + s);
    else if (a.sweep_path.empty())
      a.sweep_path = s;
    else
      throw std::runtime_error("more than one sweep given");
  }
  if (a.sweep_path.empty()) throw std::runtime_error("no sweep file given");
  if (a.jobs < 1) throw std::runtime_error("-j must be at least 1");
  return a;
}

std::string this_program() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  return n > 0 ? std::string(buf, std::size_t(n)) : std::string("gyrify");
}

std::string now_utc() {
  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return date;
}

int expand(const SweepArguments& a, const SweepSpec& spec, const std::vector<SweepPoint>& points) {
  const std::string script =
      slurm_array_script(spec, points.size(), this_program(), fs::absolute(a.sweep_path).lexically_normal().string(),
                         fs::current_path().string());
  const fs::path script_path = fs::path(spec.output) / "sweep.sbatch";
  if (a.dry_run) {
    std::printf("%zu points (%s of %zu axes); would write %s/manifest.yaml, %s/points/*.yaml and %s:\n\n",
                points.size(), spec.combine.c_str(), spec.axes.size(), spec.output.c_str(), spec.output.c_str(),
                script_path.c_str());
    std::fputs(script.c_str(), stdout);
    std::printf("\n");
    for (const SweepPoint& p : points)
      std::printf("%6d  %s  %s\n", p.index, p.hash.c_str(), describe_parameters(p).c_str());
    std::printf("\nsubmit with: sbatch %s\n", script_path.c_str());
    return 0;
  }
  write_manifest(spec, points, git_hash());
  write_file_replacing(script_path.string(), script, 0755);
  std::printf("%zu points: %s/manifest.yaml, %s/points/, %s\nsubmit with: sbatch %s\n", points.size(),
              spec.output.c_str(), spec.output.c_str(), script_path.c_str(), script_path.c_str());
  return 0;
}

int status(const SweepArguments& a, const SweepSpec& spec, const std::vector<SweepPoint>& points) {
  std::map<PointState, int> counts;
  std::string lines;
  for (const SweepPoint& p : points) {
    const PointStatus s = point_status(point_result(spec, p.index, points.size()), p.hash);
    ++counts[s.state];
    if (a.all || s.state != PointState::done) {
      char line[512];
      std::snprintf(line, sizeof line, "%6d  %-11s  %s%s%s\n", p.index, state_name(s.state),
                    describe_parameters(p).c_str(), s.detail.empty() ? "" : "  | ", s.detail.c_str());
      lines += line;
    }
  }
  std::printf("sweep %s: %zu points: %d done, %d failed, %d running, %d interrupted, %d pending\n", spec.name.c_str(),
              points.size(), counts[PointState::done], counts[PointState::failed], counts[PointState::running],
              counts[PointState::interrupted], counts[PointState::pending]);
  std::fputs(lines.c_str(), stdout);
  return 0;
}

int reduce(const SweepArguments& a, const SweepSpec& spec, const std::vector<SweepPoint>& points) {
  const std::string out = a.output.empty() ? (fs::path(spec.output) / "phase_map.h5").string() : a.output;
  if (const std::string problem = prepare_output_path(out, {spec.path}); !problem.empty()) {
    std::fprintf(stderr, "gyrify sweep reduce: %s\n", problem.c_str());
    return kExitUsage;
  }
  const PhaseMapSummary s = reduce_phase_map(spec, points, out, git_hash(), now_utc());
  std::printf("%s: %zu points, %zu done, %zu failed, %zu missing\n", out.c_str(), s.points, s.done, s.failed,
              s.missing);
  return 0;
}

// One point as one MPI run; collective.
int task(const SweepArguments& a, const SweepSpec& spec, const std::vector<SweepPoint>& points) {
  const auto comm = Tpetra::getDefaultComm();
  const bool root = comm->getRank() == 0;
  if (a.index < 0 || std::size_t(a.index) >= points.size()) {
    if (root)
      std::fprintf(stderr, "gyrify sweep task: --index %d: the sweep has points 0 to %zu\n", a.index,
                   points.size() - 1);
    return kExitUsage;
  }
  const SweepPoint& p = points[std::size_t(a.index)];
  const std::string result = point_result(spec, p.index, points.size());
  int decision = 0;  // 0 run, 1 already done, 2 failed before (no retry), 3 running elsewhere
  if (root) {
    const PointStatus s = point_status(result, p.hash);
    if (!should_run(s.state, a.retry_failed))
      decision = s.state == PointState::done ? 1 : s.state == PointState::failed ? 2 : 3;
    else if (s.state == PointState::pending && fs::exists(checkpoint_path_for(result)))
      fs::remove(checkpoint_path_for(result));  // of an earlier definition of the point
    if (decision)
      std::fprintf(stderr, "point %d (%s): %s%s%s\n", p.index, describe_parameters(p).c_str(), state_name(s.state),
                   s.detail.empty() ? "" : ": ", s.detail.c_str());
  }
  Teuchos::broadcast(*comm, 0, Teuchos::outArg(decision));
  if (decision == 1) return kExitConverged;
  if (decision == 2) return kExitFailed;
  if (decision == 3) return kExitIncomplete;
  if (root) fs::create_directories(fs::path(result).parent_path());
  SimulationRequest request;
  request.scene = p.scene;
  request.output_path = result;
  request.resume = true;
  request.quiet = a.quiet;  // off a terminal: plain progress lines in the task's log (apps/ProgressLine.hpp)
  request.provenance = {{schema::attribute::sweep_path, fs::absolute(spec.path).lexically_normal().string()},
                        {schema::attribute::sweep_index, std::to_string(p.index)},
                        {schema::attribute::sweep_parameters, describe_parameters(p)}};
  request.inputs = {spec.path};
  return run_simulation(request);
}

}  // namespace

int sweep_command(const std::vector<std::string>& args) {
  std::optional<SweepArguments> a;
  try {
    a = parse(args);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gyrify sweep: %s\n%s", e.what(), usage_of("sweep"));
    return kExitUsage;
  }
  if (!a) {
    std::fputs(usage_of("sweep"), stderr);
    return kExitUsage;
  }
  const bool is_task = a->action == "task";
  const bool root = !is_task || Tpetra::getDefaultComm()->getRank() == 0;
  try {
    const SweepSpec spec = load_sweep(a->sweep_path);
    const std::vector<SweepPoint> points = expand_sweep(spec, git_hash());
    const bool writes = a->action != "status" && !(a->action == "expand" && a->dry_run);
    const bool one = is_task && a->index >= 0 && std::size_t(a->index) < points.size();  // a task's own files
    if (const std::string problem = writes ? sweep_paths_problem(spec, points.size(), one ? a->index : -1) : "";
        !problem.empty())
      throw SweepError(problem);
    if (a->action == "expand") return expand(*a, spec, points);
    if (a->action == "status") return status(*a, spec, points);
    if (a->action == "reduce") return reduce(*a, spec, points);
    if (is_task) return task(*a, spec, points);
    if (a->action == "run") {
      write_manifest(spec, points, git_hash());
      LocalRunOptions o;
      o.jobs = a->jobs;
      o.retry_failed = a->retry_failed;
      o.quiet = a->quiet;
      o.program = this_program();
      o.sweep_path = fs::absolute(a->sweep_path).lexically_normal().string();
      return run_sweep_locally(spec, points, o);
    }
    std::fprintf(stderr, "gyrify sweep: unknown action '%s'\n%s", a->action.c_str(), usage_of("sweep"));
    return kExitUsage;
  } catch (const SweepError& e) {  // the sweep file: nothing was computed
    if (root) std::fprintf(stderr, "gyrify: %s\n", e.what());
    return kExitUsage;
  } catch (const std::exception& e) {
    // A failure while computing or writing: a task's goes to main's handler (one line, exit 3,
    // and MPI_Abort with more ranks, whose other ranks would wait in a collective otherwise).
    if (is_task) throw;
    std::fprintf(stderr, "gyrify sweep %s: failed: %s\n", a->action.c_str(), e.what());
    return kExitFailed;
  }
}

}  // namespace gyrify
