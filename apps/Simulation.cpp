// One simulation through the whole growth schedule, one result file (apps/Simulation.hpp).
// Checkpoints: every output.checkpoint_every steps and when a signal stops the run (between
// steps), rank 0 writes <output>.checkpoint (engine/io/ResultFile.hpp); with resume, the run
// continues from it and appends to the copy of the result file it holds.
#include "apps/Simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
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
#include "engine/assembly/Assembler.hpp"
#include "engine/contact/SurfaceContactTerm.hpp"
#include "engine/io/OutputPath.hpp"
#include "engine/io/ResultFile.hpp"
#include "engine/io/XdmfIndex.hpp"
#include "engine/mesh/RootGather.hpp"
#include "engine/observables/StepObservables.hpp"
#include "engine/observables/SurfaceObservables.hpp"
#include "engine/scene/SceneHash.hpp"
#include "engine/scene/SceneLoader.hpp"
#include "solvers/GrowthContinuation.hpp"
#include "solvers/UnfoldedBranch.hpp"

namespace gyrify {

namespace {

MeshArrays mesh_arrays(const SlabMesh& mesh) {
  MeshArrays m;
  m.nodes.reserve(std::size_t(2 * mesh.num_nodes()));
  for (std::int64_t n = 0; n < mesh.num_nodes(); ++n) {
    const auto p = mesh.node_position(n);
    m.nodes.insert(m.nodes.end(), {p[0], p[1]});
  }
  for (std::int64_t c = 0; c < mesh.num_cells(); ++c) {
    const auto nodes = mesh.cell_nodes(c);
    m.cells.insert(m.cells.end(), nodes.begin(), nodes.end());
    m.region.push_back(std::int32_t(mesh.cell_region(c)));
  }
  return m;
}

std::map<std::string, double> step_values(const StepRecord& r) {
  return {{"theta", r.theta},
          {"increment", r.increment},
          {"newton_iterations", r.outcome.newton_iterations},
          {"linear_iterations", r.outcome.linear_iterations},
          {"pseudo_transient_iterations", r.outcome.pseudo_transient_iterations},
          {"converged_by_pseudo_transient", r.outcome.converged_by_pseudo_transient ? 1.0 : 0.0},
          {"cuts", r.cuts},
          {"wall_seconds", r.wall_seconds},
          {"residual_norm", r.outcome.residual_norm},
          {"energy", r.energy},
          {"min_det_F", r.min_det_F},
          {"negative_eigenvalues", double(r.outcome.negative_eigenvalues)}};
}

std::map<std::string, double> timer_totals() {
  std::map<std::string, double> t;
  for (const char* phase : {"total", "setup", "energy", "assemble residual", "assemble jacobian", "bifurcation",
                            "direct analysis", "direct factorization", "direct solve"}) {
    const auto timer = Teuchos::TimeMonitor::lookupCounter(std::string("gyrify: ") + phase);
    std::string key = phase;
    for (char& ch : key) ch = ch == ' ' ? '_' : ch;
    t[key] = timer.is_null() ? 0.0 : timer->totalElapsedTime();
  }
  return t;
}

// What a resumed run takes over from its checkpoint (read on every rank).
struct Resumption {
  RunCheckpoint state;
  std::vector<double> thetas, curvatures;  // /steps series so far (for theta_c)
  std::vector<double> stored_thetas;       // /fields/theta so far
  std::string resumed_at;                  // earlier resumptions
};

// The checkpoint of `output`, if there is one; throws if it is of another scene.
std::optional<Resumption> read_checkpoint(const std::string& output, const Scene& scene) {
  const std::string path = checkpoint_path_for(output);
  if (!std::filesystem::exists(path)) return std::nullopt;
  const ResultReader ck(path);
  if (canonical_scene_text(parse_scene(ck.scene(), path)) != canonical_scene_text(scene))
    throw std::runtime_error(path + ": the checkpoint is of another scene (remove it to start over)");
  Resumption r;
  r.state.theta = ck.numeric_attribute("checkpoint_theta");
  r.state.increment = ck.numeric_attribute("checkpoint_increment");
  r.state.steps = int(ck.numeric_attribute("checkpoint_steps"));
  r.state.total_cuts = int(ck.numeric_attribute("checkpoint_cuts"));
  r.state.displacement = ck.array("/checkpoint/displacement");
  r.state.spectrum = ck.array("/checkpoint/spectrum");
  r.state.previous_theta = ck.numeric_attribute("checkpoint_previous_theta");
  r.state.previous_displacement = ck.array("/checkpoint/previous_displacement");
  if (scene.observables.wants("curvature") && ck.has("/steps/mean_sq_curvature")) {
    r.thetas = ck.step_series("theta");
    r.curvatures = ck.step_series("mean_sq_curvature");
  }
  r.stored_thetas = ck.field_thetas();
  try {
    r.resumed_at = ck.string_attribute("resumed_at");
  } catch (const std::exception&) {
  }
  return r;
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
  int fits = 1;
  if (rank_here == 0) {
    const std::string problem = scene_fit_problem(scene, comm.getSize(), ranks_here, max_memory);
    if (!problem.empty()) std::fprintf(stderr, "gyrify run: %s: %s\n", scene.source_path.c_str(), problem.c_str());
    fits = problem.empty();
  }
  int all = 0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, fits, Teuchos::outArg(all));
  return all != 0;
}

// The status of a run that an exception stopped; never throws (the disk may be full).
void record_failure(ResultFile& file, const std::string& status) noexcept {
  try {
    file.set_status(status);
  } catch (const std::exception&) {
  }
}

}  // namespace

int run_simulation(const SimulationRequest& request) {
  const RCP<const Comm> comm = Tpetra::getDefaultComm();
  const bool root = comm->getRank() == 0;
  const SimulationRequest& a = request;
  Scene scene = request.scene;
  int writable = 1;
  if (root) {
    std::vector<std::string> inputs = a.inputs;
    inputs.insert(inputs.end(), {scene.source_path, a.initial_state});
    const std::string problem = prepare_output_path(a.output_path, inputs);
    if (!problem.empty()) std::fprintf(stderr, "gyrify run: -o %s\n", problem.c_str());
    writable = problem.empty();
  }
  Teuchos::broadcast(*comm, 0, Teuchos::outArg(writable));
  if (!writable) return kExitUsage;
  if (!fits_here(scene, *comm, a.max_memory)) return kExitUsage;
  std::vector<double> initial_field;
  if (!a.initial_state.empty()) {
    try {
      const ResultReader from(a.initial_state);
      const auto thetas = from.field_thetas();
      if (thetas.empty()) throw std::runtime_error("no stored field");
      initial_field = from.displacement(thetas.size() - 1);
      scene.growth.start = thetas.back();
    } catch (const std::exception& e) {
      if (root) std::fprintf(stderr, "gyrify run: --from %s: %s\n", a.initial_state.c_str(), e.what());
      return kExitUsage;
    }
  }
  std::optional<Resumption> resumption;
  if (a.resume) {
    int ok = 1;
    try {
      resumption = read_checkpoint(a.output_path, scene);
    } catch (const std::exception& e) {
      if (root) std::fprintf(stderr, "gyrify run: --resume: %s\n", e.what());
      ok = 0;
    }
    int all_ok = 0;
    Teuchos::reduceAll(*comm, Teuchos::REDUCE_MIN, ok, Teuchos::outArg(all_ok));
    if (!all_ok) return kExitUsage;
    if (root && !a.quiet)
      std::fprintf(stderr,
                   resumption ? "resuming %s from its checkpoint at theta = %.6g\n"
                              : "%s: no checkpoint, starting from the beginning\n",
                   a.output_path.c_str(), resumption ? resumption->state.theta : 0.0);
    if (resumption) initial_field = resumption->state.displacement;
  }
  install_stop_signals();  // main did already; a library caller may not have

  auto total_timer = Teuchos::TimeMonitor::getNewCounter("gyrify: total");
  std::optional<Teuchos::TimeMonitor> total_tm(std::in_place, *total_timer);
  std::optional<Teuchos::TimeMonitor> setup_tm(std::in_place, *Teuchos::TimeMonitor::getNewCounter("gyrify: setup"));
  const SlabMesh mesh(scene);
  if (!initial_field.empty() && initial_field.size() != std::size_t(2 * mesh.num_nodes())) {
    if (root)
      std::fprintf(stderr, "gyrify run: %s: its mesh differs from this scene's\n",
                   resumption ? "the checkpoint" : a.initial_state.c_str());
    return kExitUsage;
  }
  const DofMap dofs(mesh, comm);
  Assembler assembler(dofs, scene);
  StepSolver solver(assembler, scene);
  const RootGather gather(dofs);
  const RootGather surface_gather(dofs, surface_nodes(mesh));
  const std::size_t surface_size = surface_nodes(mesh).size();
  SurfaceShare share;
  share.part = std::size_t(comm->getRank());
  share.parts = std::size_t(comm->getSize());
  share.sum = [&comm](std::vector<double>& v) {
    std::vector<double> total(v.size());
    Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, int(v.size()), v.data(), total.data());
    v.swap(total);
  };
  std::unique_ptr<ResultFile> file;
  int opened = 1;
  if (root) {
    try {
      if (resumption) {
        RunCheckpoint state;  // already read by every rank
        file = std::make_unique<ResultFile>(a.output_path, state);
      } else {
        file = std::make_unique<ResultFile>(a.output_path);
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "gyrify run: -o %s: %s\n", a.output_path.c_str(), e.what());
      opened = 0;
    }
  }
  Teuchos::broadcast(*comm, 0, Teuchos::outArg(opened));
  if (!opened) return kExitUsage;
  const std::string hash = scene_hash(scene, git_hash());
  if (root && resumption) {
    const auto prov = provenance(comm->getSize());
    char entry[160];
    std::snprintf(entry, sizeof entry, "theta = %.6g (%s, %s ranks)", resumption->state.theta, prov.at("date").c_str(),
                  prov.at("ranks").c_str());
    file->set_attribute("resumed_at",
                        resumption->resumed_at.empty() ? std::string(entry) : resumption->resumed_at + "; " + entry);
    file->set_status("running");
  } else if (root) {
    file->write_scene(resolved_yaml(scene));
    auto prov = provenance(comm->getSize());
    prov["scene_hash"] = hash;
    for (const auto& [name, text] : a.provenance) prov[name] = text;
    prov["scene_path"] = scene.source_path;
    prov["scene_source"] = scene.source_text;
    prov["seed"] = std::to_string(scene.effects.noise.seed);
    prov["initial_state"] = a.initial_state;
    std::string terms;
    for (const auto& t : assembler.term_names()) terms += (terms.empty() ? "" : ",") + t;
    prov["terms"] = terms;
    prov["linear_route"] = solver.direct() ? "direct" : scene.solver.linear.method;  // `auto` resolved
    file->write_provenance(prov);
    file->write_mesh(mesh_arrays(mesh));
    file->set_status("running");
  }
  setup_tm.reset();

  ProgressLine progress(root && !a.quiet, scene.growth.start, scene.growth.stop);
  const ObservablesSpec& wanted = scene.observables;
  int last_stored = -1;
  std::vector<double> spectrum;       // of the last accepted step (rank 0)
  std::vector<double> stored_thetas;  // for the XDMF index
  auto store_field = [&](int index, double theta, const Vector& u) {
    const std::vector<double> field = gather.displacement(u);  // collective
    if (root) file->append_field(theta, field, spectrum);
    stored_thetas.push_back(theta);
    last_stored = index;
  };
  int last_index = -1;  // the last accepted step and its growth
  double last_theta = scene.growth.start;
  std::vector<double> thetas, curvatures;  // for theta_c (rank 0)
  int steps_past_onset = -1;               // -1 until theta_c is reached
  auto count_onset = [&]() {
    if (steps_past_onset >= 0)
      ++steps_past_onset;
    else if (curvatures.back() >= wanted.curvature_threshold)
      steps_past_onset = 0;
  };
  if (resumption) {
    const Resumption& r = *resumption;
    last_index = r.state.steps - 1;
    last_theta = r.state.theta;
    spectrum = r.state.spectrum;
    stored_thetas = r.stored_thetas;
    if (!stored_thetas.empty() && stored_thetas.back() == r.state.theta) last_stored = last_index;
    thetas = r.thetas;
    for (const double c : r.curvatures) {
      curvatures.push_back(c);
      count_onset();
    }
  }
  // Collective: the state after an accepted step, for a later resumption.
  GrowthContinuation continuation(assembler, solver, scene.growth);
  auto write_checkpoint = [&](double theta, double increment, int steps, int cuts, const Vector& u) {
    RunCheckpoint state{theta, increment, steps, cuts, gather.displacement(u), spectrum, 0.0, {}};
    if (const Vector* previous = continuation.previous()) {
      state.previous_theta = continuation.previous_theta();
      state.previous_displacement = gather.displacement(*previous);
    }
    if (root) file->write_checkpoint(state);
  };
  const auto* contact = dynamic_cast<const SurfaceContactTerm*>(assembler.term("contact"));
  auto on_step = [&](const StepRecord& rec, const Vector& u) {
    last_index = rec.index;
    last_theta = rec.theta;
    // Every rank measures the whole surface, each taking its share of the costly loops.
    std::vector<double> surface = surface_gather.displacement(u);  // collective
    surface.resize(2 * surface_size);
    Teuchos::broadcast(*comm, 0, int(surface.size()), surface.data());
    StepObservations obs = observe_surface(mesh, wanted, surface, share);  // collective
    int go_on = 1;
    if (root) {
      auto values = step_values(rec);
      values.merge(obs.series);
      if (contact) values["active_contacts"] = contact->active_pairs();  // node-segment pairs
      if (scene.solver.branch_switching) {
        values["stability_tested"] = rec.stability_tested ? 1.0 : 0.0;
        // 0 where the stiffness was not tested or found positive definite
        values["negative_eigenvalue"] = rec.negative_eigenvalue < 0.0 ? rec.negative_eigenvalue : 0.0;
        values["branch_switched"] = rec.branch_switched ? 1.0 : 0.0;
      }
      file->append_step(values);
      file->append_newton_history(rec.index, rec.outcome.residual_history);
      spectrum = std::move(obs.spectrum);
      if (wanted.wants("curvature")) {
        thetas.push_back(rec.theta);
        curvatures.push_back(values.at("mean_sq_curvature"));
        count_onset();
      }
      const int after = scene.growth.stop_after_onset;
      if (after > 0 && steps_past_onset >= after) go_on = 0;
    }
    Teuchos::broadcast(*comm, 0, Teuchos::outArg(go_on));
    const int every = scene.output.fields_every;
    if (every > 0 && rec.index % every == 0) store_field(rec.index, rec.theta, u);
    const int checkpoint_every = scene.output.checkpoint_every;
    if (checkpoint_every > 0 && rec.index > 0 && rec.index % checkpoint_every == 0)
      write_checkpoint(rec.theta, rec.next_increment, rec.index + 1, rec.total_cuts, u);
    progress.update(rec.index, rec.theta, rec.outcome.newton_iterations, rec.outcome.linear_iterations, rec.cuts,
                    rec.outcome.method);
    return go_on != 0;
  };
  auto should_stop = [&]() {
    int local = stop_signal() != 0, any = 0;
    Teuchos::reduceAll(*comm, Teuchos::REDUCE_MAX, local, Teuchos::outArg(any));
    return any != 0;
  };

  std::unique_ptr<BranchSwitch> branch_switch;
  if (scene.solver.branch_switching) {
    branch_switch = std::make_unique<BranchSwitch>(assembler, solver, scene);
    continuation.set_branch_switch(branch_switch.get());
  }
  RCP<Vector> u = assembler.create_vector();
  if (!initial_field.empty()) gather.scatter(initial_field, *u);
  std::optional<ContinuationStart> start;
  RCP<Vector> previous;
  if (resumption) {
    const RunCheckpoint& c = resumption->state;
    start = ContinuationStart{c.theta, c.increment, c.steps, c.total_cuts};
    if (!c.previous_displacement.empty()) {
      previous = assembler.create_vector();
      gather.scatter(c.previous_displacement, *previous);
      start->previous = previous.get();
      start->previous_theta = c.previous_theta;
    }
  }
  ContinuationResult result;
  try {
    result = continuation.run(*u, on_step, should_stop, start ? &*start : nullptr);
  } catch (const std::exception& e) {
    // The .partial keeps every accepted step, the fields stored and the last checkpoint; its
    // status says what stopped the run (main's handler prints the message and exits 3).
    if (root) record_failure(*file, at_theta("failed after the step", last_theta) + ": " + e.what());
    throw;
  }
  progress.finish(result.status);
  if (stop_signal() && !result.converged) {
    // Interrupted between steps: keep the last accepted state for --resume. The result file
    // stays "<output>.partial" with its status, not a finished file.
    if (result.steps > 0)
      write_checkpoint(result.last_theta, result.next_increment, result.steps, result.total_cuts, *u);
    if (root) {
      file->set_status(result.status);
      std::fprintf(stderr, "%s: %s; checkpoint %s\n", a.output_path.c_str(), result.status.c_str(),
                   result.steps > 0 ? checkpoint_path_for(a.output_path).c_str() : "none (no step was accepted)");
    }
    return kExitInterrupted;
  }
  if (result.steps > 0 && last_stored != last_index) store_field(last_index, last_theta, *u);

  double theta_c = root ? first_crossing(thetas, curvatures, wanted.curvature_threshold) : 0.0;
  Teuchos::broadcast(*comm, 0, Teuchos::outArg(theta_c));
  if (wanted.wants("bifurcation")) {
    // The unfolded branch needs to be followed past the bifurcation only, which comes before
    // the folds are deep enough for theta_c; a quarter of growth beyond theta_c bounds the cost.
    Teuchos::TimeMonitor tm(*Teuchos::TimeMonitor::getNewCounter("gyrify: bifurcation"));
    BifurcationSearch search;
    search.theta_max = std::isfinite(theta_c) ? std::min(scene.growth.stop, theta_c + 0.25) : scene.growth.stop;
    // Probing starts a little before theta_c, on the grid (K is positive definite until then
    // in every case seen; docs/observables.md).
    if (std::isfinite(theta_c))
      search.first_probe =
          scene.growth.start + search.probe * std::floor((theta_c - 0.1 - scene.growth.start) / search.probe);
    if (root && !a.quiet) std::fprintf(stderr, "following the unfolded branch for theta_bifurcation\n");
    // An optional analysis: if it fails, the result is written all the same, with the reason.
    BifurcationEstimate b;
    try {
      b = find_bifurcation(dofs, scene, search);
    } catch (const std::exception& e) {
      b = BifurcationEstimate{};
      b.theta = std::nan("");
      b.reason = std::string("the search failed: ") + e.what();
      b.method = "failed";
      if (root) std::fprintf(stderr, "gyrify run: theta_bifurcation: %s\n", b.reason.c_str());
    }
    if (root) {
      file->set_attribute("theta_bifurcation", b.theta);
      file->set_attribute("theta_bifurcation_reason", b.reason);
      file->set_attribute("bifurcation_eigen_iterations", b.eigen_iterations);
      file->write_array("/bifurcation/theta", b.thetas);
      file->write_array("/bifurcation/negative_eigenvalue", b.eigenvalues);
      file->write_array("/bifurcation/negative_eigenvalue_count", b.negative_counts);
      file->set_attribute("bifurcation_factorizations", b.factorizations);
      file->set_attribute("bifurcation_method", b.method);
    }
  }

  // Time in each enabled term of the run (the slowest rank's), and which effects were on.
  std::map<std::string, double> term_times = assembler.term_seconds();
  for (auto& [name, seconds] : term_times) {
    double slowest = 0.0;
    Teuchos::reduceAll(*comm, Teuchos::REDUCE_MAX, seconds, Teuchos::outArg(slowest));
    seconds = slowest;
  }
  total_tm.reset();
  if (root) {
    const double total = total_timer->totalElapsedTime();
    for (const char* effect : {"noise", "contact"}) {
      const auto it = term_times.find(effect);
      file->set_attribute(std::string("effect_") + effect, it == term_times.end() ? "off" : "on");
      file->set_attribute(std::string("effect_") + effect + "_time_share",
                          it == term_times.end() ? 0.0 : it->second / total);
    }
    if (!result.branch_switch_failure.empty()) {
      file->set_attribute("branch_switching_failure", result.branch_switch_failure);
      std::fprintf(stderr, "gyrify run: branch switching %s\n", result.branch_switch_failure.c_str());
    }
    file->set_attribute("last_converged_theta", result.last_theta);
    file->set_attribute("accepted_steps", result.steps);
    file->set_attribute("step_cuts", result.total_cuts);
    // theta_c: growth at which <C^2> first reaches the threshold (NaN, with the reason, if not).
    file->set_attribute("theta_c", theta_c);
    file->set_attribute("curvature_threshold", wanted.curvature_threshold);
    file->set_attribute("newton_tolerance", solver.tolerance());  // ||R||_2, force units
    file->set_attribute("newton_rel_tolerance", scene.solver.newton.rel_tolerance);
    const bool early = result.converged && scene.growth.stop_after_onset > 0 && steps_past_onset >= 0 &&
                       result.last_theta < scene.growth.stop - 1e-9 * scene.growth.step;
    file->set_attribute("theta_c_reason", !wanted.wants("curvature") ? "curvature not in observables.compute"
                                          : std::isfinite(theta_c)
                                              ? "<C^2> reached the threshold"
                                              : "<C^2> stayed below the threshold up to the last converged step");
    file->set_attribute("stop_reason", !result.converged ? "the schedule did not finish (see /status)"
                                       : early           ? "growth.stop_after_onset steps past theta_c"
                                                         : "growth.stop reached");
    auto timings = timer_totals();
    for (const auto& [name, seconds] : term_times) timings["term_" + name] = seconds;
    file->write_timings(timings);
    file->set_status(result.status);
    file->finish();
    if (!stored_thetas.empty()) {
      const std::string name = std::filesystem::path(a.output_path).filename().string();
      write_xdmf(xdmf_path_for(a.output_path),
                 {name, std::size_t(mesh.num_nodes()), std::size_t(mesh.num_cells()), stored_thetas});
    }
    if (!a.quiet)
      std::printf("%s: %s after %d steps (%d cuts), %.1f s\n", a.output_path.c_str(), result.status.c_str(),
                  result.steps, result.total_cuts, total_timer->totalElapsedTime());
  }
  return result.converged ? kExitConverged : kExitFailed;
}

}  // namespace gyrify
