#include "solvers/run/RunRecorder.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "engine/io/ResultSchema.hpp"
#include "engine/observables/StepObservables.hpp"
#include "engine/scene/SceneHash.hpp"
#include "engine/scene/SceneLoader.hpp"
#include "solvers/GrowthContinuation.hpp"
#include "solvers/UnfoldedBranch.hpp"

namespace gyrify {

namespace attribute = schema::attribute;
namespace step = schema::step;

namespace {

MeshArrays mesh_arrays(const SlabMesh& mesh) {
  MeshArrays m;
  m.nodes_per_cell = mesh.nodes_per_cell();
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

std::string theta_c_reason(const Scene& scene, const RunSummary& s) {
  if (!scene.observables.wants(schema::group::curvature)) return "curvature not in observables.compute";
  if (!std::isfinite(s.theta_c)) return "<C^2> stayed below the threshold up to the last converged step";
  const std::string reached = "<C^2> reached the threshold";
  if (!s.onset) return reached + "; theta_c between the steps: " + s.onset_note;
  char text[200];
  std::snprintf(text, sizeof text, "%s; located inside the crossing step by %d re-solves", reached.c_str(),
                s.onset->solves);
  return s.onset->reason.empty() ? std::string(text) : std::string(text) + ", stopped wider: " + s.onset->reason;
}

void write_onset(ResultFile& file, const std::optional<OnsetBracket>& b, double between_steps) {
  const double nan = std::nan("");
  file.set_attribute(attribute::theta_c_low, b ? b->below.theta : nan);
  file.set_attribute(attribute::theta_c_high, b ? b->above.theta : nan);
  file.set_attribute(attribute::theta_c_bracket_solves, b ? b->solves : 0);
  file.set_attribute(attribute::theta_c_between_steps, between_steps);
  if (b) file.set_attribute(attribute::theta_c, b->theta_c);
}

// The bracket a checkpoint carries (record_onset), if it has one.
std::optional<OnsetBracket> read_onset(const ResultReader& ck) {
  try {
    OnsetBracket b;
    b.below.theta = ck.numeric_attribute(attribute::theta_c_low);
    b.above.theta = ck.numeric_attribute(attribute::theta_c_high);
    b.theta_c = ck.numeric_attribute(attribute::theta_c);
    b.solves = int(ck.numeric_attribute(attribute::theta_c_bracket_solves));
    if (!std::isfinite(b.below.theta) || !std::isfinite(b.theta_c)) return std::nullopt;
    return b;
  } catch (const std::exception&) {  // the crossing step was not re-solved before the checkpoint
    return std::nullopt;
  }
}

}  // namespace

std::optional<Resumption> read_resumption(const std::string& output, const Scene& scene) {
  const std::string path = checkpoint_path_for(output);
  if (!std::filesystem::exists(path)) return std::nullopt;
  if (const std::string damage = result_file_damage(path); !damage.empty())
    throw std::runtime_error(path + ": the checkpoint is damaged: " + damage + " (remove it to start over)");
  const ResultReader ck(path);
  if (canonical_scene_text(parse_scene(ck.scene(), path)) != canonical_scene_text(scene))
    throw std::runtime_error(path + ": the checkpoint is of another scene (remove it to start over)");
  if (ck.has(schema::step_path(step::theta)) && !ck.has(schema::step_path(step::descent_iterations)))
    throw std::runtime_error(path +
                             ": the checkpoint's /steps series are named as by an earlier version; remove it to "
                             "start over");
  Resumption r;
  r.state = ck.checkpoint();
  if (scene.observables.wants(schema::group::curvature) && ck.has(schema::step_path(step::mean_sq_curvature))) {
    r.thetas = ck.step_series(step::theta);
    r.curvatures = ck.step_series(step::mean_sq_curvature);
    r.onset = read_onset(ck);
  }
  r.stored_thetas = ck.field_thetas();
  if (!r.stored_thetas.empty() && !ck.has(schema::dataset::field_cauchy_stress))
    throw std::runtime_error(path +
                             ": the checkpoint's fields have no stress fields (an earlier version; remove it "
                             "to start over)");
  try {
    r.resumed_at = ck.string_attribute(attribute::resumed_at);
  } catch (const std::exception&) {  // the first resumption
  }
  return r;
}

std::optional<std::string> finished_status(const std::string& output, const std::string& hash) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(output, ec) || std::filesystem::exists(checkpoint_path_for(output), ec))
    return std::nullopt;
  try {
    const ResultReader result(output);
    const std::string status = result.status();
    if (schema::run_status(status) == schema::RunStatus::running) return std::nullopt;
    if (result.string_attribute(attribute::scene_hash) != hash) return std::nullopt;
    if (!result_file_damage(output).empty()) return std::nullopt;  // damaged: computed again
    return status;
  } catch (const std::exception&) {  // not a result file: the run's own output checks decide
    return std::nullopt;
  }
}

RunRecorder::RunRecorder(const std::string& output, bool resume)
    : file_(resume ? ResultFile(output, ResultFile::Resume{}) : ResultFile(output)) {}

void RunRecorder::write_header(const Scene& scene, const SlabMesh& mesh,
                               const std::map<std::string, std::string>& provenance) {
  file_.write_scene(resolved_yaml(scene));
  file_.write_provenance(provenance);
  file_.write_mesh(mesh_arrays(mesh));
  file_.set_status(schema::status::running);
}

void RunRecorder::note_resumption(const Resumption& r, const std::map<std::string, std::string>& provenance) {
  char entry[160];
  std::snprintf(entry, sizeof entry, "theta = %.6g (%s, %s ranks)", r.state.last_theta,
                provenance.at(attribute::date).c_str(), provenance.at(attribute::ranks).c_str());
  file_.set_attribute(attribute::resumed_at, r.resumed_at.empty() ? std::string(entry) : r.resumed_at + "; " + entry);
  file_.set_status(schema::status::running);
}

void RunRecorder::append_step(const StepRecord& rec, const StepObservations& obs) {
  file_.append_step(obs.series);
  file_.append_newton_history(rec.index, rec.outcome.residual_history);
}

void RunRecorder::append_field(double theta, const std::vector<double>& field, const std::vector<double>& spectrum,
                               const StressFields& stress) {
  file_.append_field(theta, field, spectrum, stress);
}

void RunRecorder::write_checkpoint(const RunCheckpoint& state) { file_.write_checkpoint(state); }

void RunRecorder::record_bifurcation(const BifurcationEstimate& b) {
  file_.set_attribute(attribute::theta_bifurcation, b.theta);
  file_.set_attribute(attribute::theta_bifurcation_reason, b.reason);
  file_.set_attribute(attribute::theta_bifurcation_low, b.low);
  file_.set_attribute(attribute::theta_bifurcation_high, b.high);
  file_.set_attribute(attribute::bifurcation_eigen_iterations, b.eigen_iterations);
  file_.write_array(schema::dataset::bifurcation_theta, b.thetas);
  file_.write_array(schema::dataset::bifurcation_negative_eigenvalue, b.eigenvalues);
  file_.write_array(schema::dataset::bifurcation_negative_eigenvalue_count, b.negative_counts);
  file_.set_attribute(attribute::bifurcation_factorizations, b.factorizations);
  file_.set_attribute(attribute::bifurcation_method, b.method);
  file_.set_attribute(attribute::theta_bifurcation_eigenvalue, b.mode_eigenvalue);
  file_.set_attribute(attribute::theta_bifurcation_wavelength, b.wavelength);
  if (!b.mode.empty()) file_.write_matrix(schema::dataset::bifurcation_mode, b.mode.size() / 2, 2, b.mode);
}

void RunRecorder::record_onset(const OnsetBracket& bracket) { write_onset(file_, bracket, std::nan("")); }

void RunRecorder::record_summary(const Scene& scene, const ContinuationResult& result, const RunSummary& s) {
  const auto noise = s.term_seconds.find(schema::term::noise), contact = s.term_seconds.find(schema::term::contact);
  const bool noise_on = noise != s.term_seconds.end(), contact_on = contact != s.term_seconds.end();
  file_.set_attribute(attribute::effect_noise, noise_on ? "on" : "off");
  file_.set_attribute(attribute::effect_noise_time_share, noise_on ? noise->second / s.total_seconds : 0.0);
  file_.set_attribute(attribute::effect_contact, contact_on ? "on" : "off");
  file_.set_attribute(attribute::effect_contact_time_share, contact_on ? contact->second / s.total_seconds : 0.0);
  if (!result.branch_switch_failure.empty())
    file_.set_attribute(attribute::branch_switching_failure, result.branch_switch_failure);
  file_.set_attribute(attribute::last_converged_theta, result.last_theta);
  file_.set_attribute(attribute::accepted_steps, result.steps);
  file_.set_attribute(attribute::step_cuts, result.total_cuts);
  file_.set_attribute(attribute::cpu_seconds, s.cpu_seconds);
  file_.set_attribute(attribute::peak_memory_bytes, s.peak_memory_bytes);
  // theta_c: growth at which <C^2> first reaches the threshold (NaN, with the reason, if not).
  file_.set_attribute(attribute::theta_c, s.theta_c);
  write_onset(file_, s.onset, s.theta_c_between_steps);
  file_.set_attribute(attribute::curvature_threshold, scene.observables.curvature_threshold);
  file_.set_attribute(attribute::newton_tolerance, s.newton_tolerance);
  file_.set_attribute(attribute::newton_rel_tolerance, scene.solver.newton.rel_tolerance);
  file_.set_attribute(attribute::theta_c_reason, theta_c_reason(scene, s));
  file_.set_attribute(attribute::stop_reason, !result.converged       ? "the schedule did not finish (see /status)"
                                              : s.stopped_after_onset ? "growth.stop_after_onset steps past theta_c"
                                                                      : "growth.stop reached");
  auto timings = s.timings;
  for (const auto& [name, seconds] : s.term_seconds) timings[schema::timing::term_prefix + name] = seconds;
  file_.write_timings(timings);
  file_.set_status(result.status);
}

void RunRecorder::set_status(const std::string& status) { file_.set_status(status); }

void RunRecorder::record_failure(const std::string& status) noexcept {
  try {
    file_.set_status(status);
  } catch (const std::exception&) {
  }
}

void RunRecorder::finish() { file_.finish(); }

}  // namespace gyrify
