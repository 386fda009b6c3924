// One simulation through the whole growth schedule, one result file (apps/Simulation.hpp).
// Checkpoints: every output.checkpoint_every steps and when a signal stops the run (between
// steps), rank 0 writes <output>.checkpoint (engine/io/ResultFile.hpp); with resume, the run
// continues from it and appends to the copy of the result file it holds.
//
// The sequence: check the request (output path, memory, --from, --resume) before anything is
// built; build the mesh, the assembler and the solver; write the header; follow the growth
// schedule, recording every accepted step (solvers/run/); then theta_bifurcation and the summary.
#include "apps/Simulation.hpp"

#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include <mpi.h>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_TimeMonitor.hpp>
#include <Tpetra_Core.hpp>
#include <Tpetra_Vector.hpp>

#include "apps/Commands.hpp"
#include "apps/MemoryEstimate.hpp"
#include "apps/ProgressLine.hpp"
#include "apps/Provenance.hpp"
#include "apps/StopSignal.hpp"
#include "engine/contact/SurfaceContactTerm.hpp"
#include "engine/effects/SceneTerms.hpp"
#include "engine/io/OutputPath.hpp"
#include "engine/io/ResultSchema.hpp"
#include "engine/io/XdmfIndex.hpp"
#include "engine/mesh/SeamView.hpp"
#include "engine/observables/OnsetTracker.hpp"
#include "engine/scene/SceneHash.hpp"
#include "solvers/GrowthContinuation.hpp"
#include "solvers/LinearRoute.hpp"
#include "solvers/SlabModelEvaluator.hpp"
#include "solvers/StopRequest.hpp"
#include "solvers/UnfoldedBranch.hpp"
#include "solvers/run/OnsetBracket.hpp"
#include "solvers/run/RunRecorder.hpp"
#include "solvers/run/StepObservers.hpp"
#include "solvers/run/StressProbe.hpp"
#include "solvers/run/SurfaceProbe.hpp"

namespace gyrify {

namespace {

namespace attribute = schema::attribute;

// The Teuchos timer of a phase of schema::timing::phases.
Teuchos::RCP<Teuchos::Time> timer(const char* phase) {
  return Teuchos::TimeMonitor::getNewCounter(schema::timer_name(phase));
}

std::map<std::string, double> timer_totals() {
  std::map<std::string, double> t;
  for (const char* phase : schema::timing::phases) {
    const auto counter = Teuchos::TimeMonitor::lookupCounter(schema::timer_name(phase));
    t[phase] = counter.is_null() ? 0.0 : counter->totalElapsedTime();
  }
  return t;
}

// True on every rank if every rank's check passed (each prints its own problem).
bool all_pass(const Comm& comm, bool passed) {
  int pass = passed, all = 0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, pass, Teuchos::outArg(all));
  return all != 0;
}

// The mesh and the memory the scene needs, checked on every machine of the run before anything
// is allocated (each machine's rank 0 speaks for the processes it holds).
bool fits_here(const Scene& scene, const Comm& comm, double max_memory) {
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, comm.getRank(), MPI_INFO_NULL, &node);
  int ranks_here = 1, rank_here = 0;
  MPI_Comm_size(node, &ranks_here);
  MPI_Comm_rank(node, &rank_here);
  MPI_Comm_free(&node);
  std::string problem;
  if (rank_here == 0) {
    problem = scene_fit_problem(scene, comm.getSize(), ranks_here, max_memory);
    if (!problem.empty()) std::fprintf(stderr, "gyrify run: %s: %s\n", scene.source_path.c_str(), problem.c_str());
  }
  return all_pass(comm, problem.empty());
}

// What the run starts from, once the request has passed its checks.
struct RunStart {
  Scene scene;
  std::vector<double> initial_field;  // empty: the flat state
  std::optional<Resumption> resumption;
};

// --from: the last stored field of another result, and its growth as the start.
bool read_initial_state(const SimulationRequest& a, RunStart& start, bool root) {
  if (a.initial_state.empty()) return true;
  try {
    const ResultReader from(a.initial_state);
    const auto thetas = from.field_thetas();
    if (thetas.empty()) throw std::runtime_error("no stored field");
    start.initial_field = from.displacement(thetas.size() - 1);
    start.scene.growth.start = thetas.back();
    return true;
  } catch (const std::exception& e) {
    if (root) std::fprintf(stderr, "gyrify run: --from %s: %s\n", a.initial_state.c_str(), e.what());
    return false;
  }
}

// --resume: the checkpoint, read once on every rank.
bool read_checkpoint(const SimulationRequest& a, RunStart& start, const Comm& comm) {
  const bool root = comm.getRank() == 0;
  bool ok = true;
  try {
    start.resumption = read_resumption(a.output_path, start.scene);
  } catch (const std::exception& e) {
    if (root) std::fprintf(stderr, "gyrify run: --resume: %s\n", e.what());
    ok = false;
  }
  if (!all_pass(comm, ok)) return false;
  const auto& r = start.resumption;
  if (root && !a.quiet)
    std::fprintf(
        stderr,
        r ? "resuming %s from its checkpoint at theta = %.6g\n" : "%s: no checkpoint, starting from the beginning\n",
        a.output_path.c_str(), r ? r->state.last_theta : 0.0);
  if (r) start.initial_field = r->state.displacement;
  return true;
}

// Whether a stop signal reached any rank. Collective.
StopPoll stop_requested(const Comm& comm) {
  return [&comm] {
    int local = stop_signal() != 0, any = 0;
    Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, local, Teuchos::outArg(any));
    return any != 0;
  };
}

// --resume on a result of this scene and program version that already converged: says so, and
// the run computes nothing (exit 0). One that failed, or of another version, is run again from
// the beginning. Collective.
bool already_converged(const SimulationRequest& a, const Comm& comm) {
  int done = 0;
  if (comm.getRank() == 0 && a.resume) {
    const auto status = finished_status(a.output_path, scene_hash(a.scene, git_hash()));
    done = status && schema::run_status(*status) == schema::RunStatus::converged;
    if (done && !a.quiet) std::printf("%s: already finished (converged); nothing to resume\n", a.output_path.c_str());
  }
  Teuchos::broadcast(comm, 0, Teuchos::outArg(done));
  return done != 0;
}

// Every check made before anything is built; nullopt (the problem printed) if one fails.
std::optional<RunStart> check_request(const SimulationRequest& a, const Comm& comm) {
  const bool root = comm.getRank() == 0;
  RunStart start{a.scene, {}, std::nullopt};
  std::string problem;
  if (root) {
    std::vector<std::string> inputs = a.inputs;
    inputs.insert(inputs.end(), {a.scene.source_path, a.initial_state});
    problem = prepare_output_path(a.output_path, inputs);
    if (!problem.empty()) std::fprintf(stderr, "gyrify run: -o %s\n", problem.c_str());
  }
  if (!all_pass(comm, problem.empty()) || !fits_here(start.scene, comm, a.max_memory)) return std::nullopt;
  if (!all_pass(comm, read_initial_state(a, start, root))) return std::nullopt;
  if (a.resume && !read_checkpoint(a, start, comm)) return std::nullopt;
  const bool fits =
      start.initial_field.empty() || start.initial_field.size() == std::size_t(2 * mesh_size(start.scene).nodes);
  if (root && !fits)
    std::fprintf(stderr, "gyrify run: %s: its mesh differs from this scene's\n",
                 start.resumption ? "the checkpoint" : a.initial_state.c_str());
  if (!all_pass(comm, fits)) return std::nullopt;
  return start;
}

// One run of the growth schedule from a checked request. Collective.
class GrowthRun {
 public:
  GrowthRun(const SimulationRequest& request, RunStart& start, const RCP<const Comm>& comm);
  int execute();

 private:
  bool open_result();
  std::map<std::string, std::string> header_provenance() const;
  bool on_step(const StepRecord& rec, const Vector& u);
  void locate_onset(const Vector* before, int index, double theta);
  void locate_resumed_onset(const Vector* previous);
  void store_field(int index, double theta, const Vector& u);
  void write_checkpoint(const ScheduleState& at, const Vector& u);
  int interrupted(const ContinuationResult& result, const Vector& u);
  int finish(const ContinuationResult& result, const Vector& u);
  void record_bifurcation(double theta_c);
  void write_view() const;
  bool schedule_ended(const RunCheckpoint* at) const;
  ContinuationResult follow_schedule(Vector& u, const Vector* previous, const RunCheckpoint* resume_at);
  RunSummary summary(double theta_c, const ContinuationResult& result);

  const SimulationRequest& request_;
  RunStart& start_;
  const Scene& scene_;
  RCP<const Comm> comm_;
  bool root_;
  RCP<Teuchos::Time> total_timer_ = timer(schema::timing::total);
  std::optional<Teuchos::TimeMonitor> total_tm_{std::in_place, *total_timer_};
  std::optional<Teuchos::TimeMonitor> setup_tm_{std::in_place, *timer(schema::timing::setup)};
  SlabMesh mesh_;
  DofMap dofs_;
  Assembler assembler_;
  StepSolver solver_;
  RootGather gather_;
  SurfaceProbe probe_;
  StressProbe stress_;
  StepObservers observers_;
  GrowthContinuation continuation_;
  std::unique_ptr<BranchSwitch> branch_switch_;
  std::unique_ptr<RunRecorder> recorder_;  // rank 0
  ProgressLine progress_;
  OnsetTracker onset_;
  std::string onset_note_;             // why theta_c has no bracket (RunSummary::onset_note)
  std::vector<double> spectrum_;       // of the last accepted step (rank 0)
  std::vector<double> stored_thetas_;  // for the XDMF index
  int last_index_ = -1, last_stored_ = -1;
  double last_theta_;
};

GrowthRun::GrowthRun(const SimulationRequest& request, RunStart& start, const RCP<const Comm>& comm)
    : request_(request),
      start_(start),
      scene_(start.scene),
      comm_(comm),
      root_(comm->getRank() == 0),
      mesh_(scene_),
      dofs_(mesh_, comm),
      assembler_(dofs_, scene_, scene_terms(dofs_, scene_)),
      solver_(assembler_, scene_),
      gather_(dofs_),
      probe_(mesh_, dofs_, scene_.observables),
      stress_(assembler_),
      observers_(scene_, solver_.model(), probe_,
                 dynamic_cast<const SurfaceContactTerm*>(assembler_.term(schema::term::contact))),
      continuation_(solver_, scene_.growth),
      progress_(root_ && !request.quiet, scene_.growth.start, scene_.growth.stop,
                scene_.observables.wants(schema::group::bifurcation)),
      onset_(scene_.observables.curvature_threshold,
             scene_.observables.onset_interpolation == OnsetInterpolation::geometric),
      last_theta_(scene_.growth.start) {
  if (scene_.solver.branch_switching) {
    branch_switch_ = std::make_unique<BranchSwitch>(solver_, scene_);
    continuation_.set_branch_switch(branch_switch_.get());
  }
  if (const auto& r = start.resumption) {
    last_index_ = r->state.steps - 1;
    last_theta_ = r->state.last_theta;
    spectrum_ = r->state.spectrum;
    stored_thetas_ = r->stored_thetas;
    if (!stored_thetas_.empty() && stored_thetas_.back() == last_theta_) last_stored_ = last_index_;
    for (std::size_t k = 0; k < r->curvatures.size(); ++k) onset_.add(r->thetas[k], r->curvatures[k]);
    if (r->onset) onset_.set_bracket(*r->onset);
  }
}

std::map<std::string, std::string> GrowthRun::header_provenance() const {
  auto prov = provenance(comm_->getSize());
  prov[attribute::scene_hash] = scene_hash(scene_, git_hash());
  for (const auto& [name, text] : request_.provenance) prov[name] = text;
  prov[attribute::scene_path] = scene_.source_path;
  prov[attribute::scene_source] = scene_.source_text;
  prov[attribute::seed] = std::to_string(scene_.effects.noise.seed);
  prov[attribute::initial_state] = request_.initial_state;
  std::string terms;
  for (const auto& t : assembler_.term_names()) terms += (terms.empty() ? "" : ",") + t;
  prov[attribute::terms] = terms;
  prov[attribute::linear_route] = name_of(linear_method(scene_, dofs_.num_global_dofs()));  // `auto` resolved
  return prov;
}

// Collective: rank 0 opens the result file (new, or continued from the checkpoint) and writes
// its header; false on every rank (the problem printed) if that fails.
bool GrowthRun::open_result() {
  std::string problem;
  if (root_) {
    try {
      const auto& r = start_.resumption;
      recorder_ = std::make_unique<RunRecorder>(request_.output_path, r.has_value());
      if (r)
        recorder_->note_resumption(*r, provenance(comm_->getSize()));
      else
        recorder_->write_header(scene_, mesh_, header_provenance());
    } catch (const std::exception& e) {
      problem = e.what();
      std::fprintf(stderr, "gyrify run: -o %s: %s\n", request_.output_path.c_str(), e.what());
    }
  }
  return all_pass(*comm_, problem.empty());
}

void GrowthRun::store_field(int index, double theta, const Vector& u) {
  const std::vector<double> field = gather_.displacement(u);             // collective
  const StressFields stress = stress_.observe(u, Growth{theta, index});  // collective
  if (root_) recorder_->append_field(theta, field, spectrum_, stress);
  stored_thetas_.push_back(theta);
  last_stored_ = index;
}

// Collective: the state after an accepted step, for a later resumption.
void GrowthRun::write_checkpoint(const ScheduleState& at, const Vector& u) {
  RunCheckpoint state;
  static_cast<ScheduleState&>(state) = at;
  state.displacement = gather_.displacement(u);
  state.spectrum = spectrum_;
  if (const Vector* previous = continuation_.previous()) {
    state.previous_theta = continuation_.previous_theta();
    state.previous_displacement = gather_.displacement(*previous);
  }
  if (root_) recorder_->write_checkpoint(state);
}

// Collective; false ends the schedule (growth.stop_after_onset).
bool GrowthRun::on_step(const StepRecord& rec, const Vector& u) {
  last_index_ = rec.index;
  last_theta_ = rec.theta;
  StepObservations obs = observers_.observe(rec, u);  // collective
  int flags[3] = {1, 0, 0};  // go on; the threshold was reached at this step; theta_c is reached
  if (root_) {
    recorder_->append_step(rec, obs);
    spectrum_ = std::move(obs.spectrum);
    if (scene_.observables.wants(schema::group::curvature))
      onset_.add(rec.theta, obs.series.at(schema::step::mean_sq_curvature));
    const int after = scene_.growth.stop_after_onset;
    if (after > 0 && onset_.steps_past_onset() >= after) flags[0] = 0;
    flags[1] = onset_.steps_past_onset() == 0 ? 1 : 0;
    flags[2] = onset_.steps_past_onset() >= 0 ? 1 : 0;
  }
  Teuchos::broadcast(*comm_, 0, 3, flags);
  if (flags[2]) continuation_.hold_fine_steps();  // growth.max_step: what follows theta_c in fine steps
  if (flags[1]) locate_onset(continuation_.previous(), rec.index, rec.theta);
  const int every = scene_.output.fields_every;
  if (every > 0 && rec.index % every == 0) store_field(rec.index, rec.theta, u);
  const int checkpoint_every = scene_.output.checkpoint_every;
  if (checkpoint_every > 0 && rec.index > 0 && rec.index % checkpoint_every == 0) write_checkpoint(rec.schedule, u);
  if (root_ && onset_.steps_past_onset() >= 0) progress_.onset(onset_.theta_c());
  progress_.step(rec);
  return flags[0] != 0;
}

// Collective: theta_c located inside the step `index` (to growth `theta`) that has just reached
// the threshold, from the accepted state `before` it (solvers/run/OnsetBracket.hpp). The
// schedule goes on at `theta`. A stop signal inside leaves theta_c between the steps (the run
// stops before its next step).
void GrowthRun::locate_onset(const Vector* before, int index, double theta) {
  if (!(scene_.observables.onset_bracket > 0.0)) {
    onset_note_ = "observables.onset_bracket is 0";
    return;
  }
  if (!before) {
    onset_note_ = "there is no accepted state before the crossing step (its first step, or a branch switch)";
    return;
  }
  double ends[4] = {};
  if (root_) {
    const OnsetEnd below = onset_.end(onset_.onset_index() - 1), above = onset_.end(onset_.onset_index());
    ends[0] = below.theta, ends[1] = below.mean_sq_curvature, ends[2] = above.theta, ends[3] = above.mean_sq_curvature;
  }
  Teuchos::broadcast(*comm_, 0, 4, ends);
  try {
    const OnsetBracket b = bracket_onset(
        solver_, *before, {ends[0], ends[1]}, {ends[2], ends[3]}, index,
        [this](const Vector& v) { return probe_.observe(v).series.at(schema::step::mean_sq_curvature); },
        scene_.observables);
    solver_.model().set_growth(theta, index);
    if (!root_) return;
    onset_.set_bracket(b);
    recorder_->record_onset(b);
  } catch (const StopRequested&) {
    solver_.model().set_growth(theta, index);
    onset_note_ = "its re-solve was stopped by a signal";
  }
}

// Collective: a run resumed from the checkpoint of the step that reached the threshold, whose
// re-solve a stop interrupted, locates theta_c from the state before that step.
void GrowthRun::locate_resumed_onset(const Vector* previous) {
  int pending = root_ && onset_.steps_past_onset() == 0 && !onset_.bracket() && onset_.onset_index() >= 1 && previous &&
                start_.resumption->state.previous_theta == onset_.end(onset_.onset_index() - 1).theta;
  Teuchos::broadcast(*comm_, 0, Teuchos::outArg(pending));
  if (pending) locate_onset(previous, last_index_, last_theta_);
}

int GrowthRun::execute() {
  if (const std::string why = mesh_problem(mesh_); !why.empty()) {  // the same refusal as gyrify check's
    if (root_) std::fprintf(stderr, "gyrify run: %s: mesh: %s\n", scene_.source_path.c_str(), why.c_str());
    return kExitUsage;
  }
  if (!open_result()) return kExitUsage;
  setup_tm_.reset();
  RCP<Vector> u = assembler_.create_vector(), previous;
  if (!start_.initial_field.empty()) gather_.scatter(start_.initial_field, *u);
  const RunCheckpoint* resume_at = start_.resumption ? &start_.resumption->state : nullptr;
  if (resume_at && !resume_at->previous_displacement.empty()) {
    previous = assembler_.create_vector();
    gather_.scatter(resume_at->previous_displacement, *previous);
  }
  if (resume_at) locate_resumed_onset(previous.get());
  const ContinuationResult result = follow_schedule(*u, previous.get(), resume_at);
  progress_.finish();
  if (schema::run_status(result.status) == schema::RunStatus::interrupted) return interrupted(result, *u);
  return finish(result, *u);
}

// The growth schedule, from the start or from the checkpoint. A failure is recorded in the
// .partial, which keeps every accepted step, the fields stored and the last checkpoint (main's
// handler prints the message and exits 3). Collective.
ContinuationResult GrowthRun::follow_schedule(Vector& u, const Vector* previous, const RunCheckpoint* resume_at) {
  if (schedule_ended(resume_at)) {  // only what follows the schedule is left (theta_bifurcation)
    ContinuationResult result;
    static_cast<ScheduleState&>(result) = *resume_at;
    result.converged = true;
    result.status = schema::status::converged;
    return result;
  }
  int onset_reached = resume_at && root_ && onset_.steps_past_onset() >= 0;
  Teuchos::broadcast(*comm_, 0, Teuchos::outArg(onset_reached));
  if (onset_reached) continuation_.hold_fine_steps();
  try {
    return continuation_.run(
        u, [this](const StepRecord& rec, const Vector& v) { return on_step(rec, v); }, stop_requested(*comm_),
        resume_at, previous, resume_at ? resume_at->previous_theta : 0.0);
  } catch (const std::exception& e) {
    if (root_) recorder_->record_failure(at_theta(schema::status::failed_after, last_theta_) + ": " + e.what());
    throw;
  }
}

// Whether a resumed run's schedule had already ended at its checkpoint (growth.stop_after_onset
// reached; the checkpoint was then written by a stop in the theta_bifurcation search): it must
// not grow another step. Collective.
bool GrowthRun::schedule_ended(const RunCheckpoint* at) const {
  const int after = scene_.growth.stop_after_onset;
  int ended = at && after > 0 && root_ && onset_.steps_past_onset() >= after;
  Teuchos::broadcast(*comm_, 0, Teuchos::outArg(ended));
  return ended != 0;
}

// Interrupted between steps: keep the last accepted state for --resume. The result file stays
// "<output>.partial" with its status, not a finished file.
int GrowthRun::interrupted(const ContinuationResult& result, const Vector& u) {
  if (result.steps > 0) write_checkpoint(result, u);
  if (root_) {
    recorder_->set_status(result.status);
    std::fprintf(stderr, "%s: %s; checkpoint %s\n", request_.output_path.c_str(), result.status.c_str(),
                 result.steps > 0 ? checkpoint_path_for(request_.output_path).c_str() : "none (no step was accepted)");
  }
  return kExitInterrupted;
}

// Rank 0, after the result is finished: the ParaView view file and its XDMF index
// (engine/io/XdmfIndex.hpp). Optional: a failure is reported in one line and costs the result
// nothing.
void GrowthRun::write_view() const {
  // An earlier run's view would show that run's fields: gone first (checked as this program's
  // files by prepare_output_path).
  remove_own_temporary(view_path_for(request_.output_path));
  remove_own_temporary(xdmf_path_for(request_.output_path));
  if (stored_thetas_.empty()) return;
  try {
    const SeamView view = seam_view(mesh_);
    const bool mode = write_view_file(request_.output_path, view.source, view.reference, view.cells);
    const std::string name = std::filesystem::path(view_path_for(request_.output_path)).filename().string();
    write_xdmf(xdmf_path_for(request_.output_path), {name, view.source.size(), std::size_t(mesh_.num_cells()),
                                                     mesh_.nodes_per_cell(), stored_thetas_, mode});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gyrify run: the ParaView view was not written (%s is complete): %s\n",
                 request_.output_path.c_str(), e.what());
  }
}

void GrowthRun::record_bifurcation(double theta_c) {
  Teuchos::TimeMonitor tm(*timer(schema::timing::bifurcation));
  if (root_) progress_.branch_started();
  const BifurcationEstimate b = estimate_bifurcation(dofs_, scene_, theta_c, [this](double lo, double hi) {
    if (root_) progress_.branch(lo, hi);
  });
  progress_.finish();
  if (!root_) return;
  if (b.method == schema::bifurcation_method::failed)
    std::fprintf(stderr, "gyrify run: theta_bifurcation: %s\n", b.reason.c_str());
  recorder_->record_bifurcation(b);
}

RunSummary GrowthRun::summary(double theta_c, const ContinuationResult& result) {
  RunSummary s;
  s.theta_c = theta_c;
  if (root_) {
    s.theta_c_between_steps = onset_.theta_c_between_steps();
    s.onset = onset_.bracket();
    s.onset_note = onset_note_;
  }
  s.newton_tolerance = solver_.tolerance();
  s.stopped_after_onset = result.converged && scene_.growth.stop_after_onset > 0 && onset_.steps_past_onset() >= 0 &&
                          result.last_theta < scene_.growth.stop - 1e-9 * scene_.growth.step;
  // Time in each enabled term of the run (the slowest rank's).
  s.term_seconds = assembler_.term_seconds();
  for (auto& [name, seconds] : s.term_seconds) {
    double slowest = 0.0;
    Teuchos::reduceAll(*comm_, Teuchos::REDUCE_MAX, seconds, Teuchos::outArg(slowest));
    seconds = slowest;
  }
  // What the run cost the machine: CPU time summed over the ranks, the largest resident set.
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double cpu = double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                     1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  const double rss = 1024.0 * double(usage.ru_maxrss);  // Linux: kilobytes
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_SUM, cpu, Teuchos::outArg(s.cpu_seconds));
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_MAX, rss, Teuchos::outArg(s.peak_memory_bytes));
  total_tm_.reset();
  s.total_seconds = total_timer_->totalElapsedTime();
  s.timings = timer_totals();
  return s;
}

int GrowthRun::finish(const ContinuationResult& result, const Vector& u) {
  if (result.steps > 0 && last_stored_ != last_index_) store_field(last_index_, last_theta_, u);
  double theta_c = root_ ? onset_.theta_c() : 0.0;
  Teuchos::broadcast(*comm_, 0, Teuchos::outArg(theta_c));
  if (scene_.observables.wants(schema::group::bifurcation)) {
    try {
      record_bifurcation(theta_c);
    } catch (const StopRequested&) {  // the schedule is done; --resume searches again
      progress_.finish();
      ContinuationResult stopped = result;
      stopped.converged = false;
      stopped.status = at_theta(schema::status::interrupted, result.last_theta) + " (theta_bifurcation search)";
      return interrupted(stopped, u);
    }
  }
  const RunSummary s = summary(theta_c, result);
  if (root_) {
    if (!result.branch_switch_failure.empty())
      std::fprintf(stderr, "gyrify run: branch switching %s\n", result.branch_switch_failure.c_str());
    recorder_->record_summary(scene_, result, s);
    recorder_->finish();
    write_view();
    if (!request_.quiet)
      std::printf("%s: %s after %d steps (%d cuts; %s), %.1f s\n", request_.output_path.c_str(), result.status.c_str(),
                  result.steps, result.total_cuts, progress_.totals().c_str(), s.total_seconds);
  }
  return result.converged ? kExitConverged : kExitFailed;
}

}  // namespace

int run_simulation(const SimulationRequest& request) {
  const RCP<const Comm> comm = Tpetra::getDefaultComm();
  if (already_converged(request, *comm)) return kExitConverged;
  std::optional<RunStart> start = check_request(request, *comm);
  if (!start) return kExitUsage;
  install_stop_signals();                           // main did already; a library caller may not have
  const StopPollScope poll(stop_requested(*comm));  // the solvers' phases poll it
  GrowthRun run(request, *start, comm);
  return run.execute();
}

}  // namespace gyrify
