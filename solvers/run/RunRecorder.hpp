// What a run writes into its result file (engine/io/ResultFile.hpp, names from
// engine/io/ResultSchema.hpp): the header (scene, provenance, mesh), one row per accepted step,
// the stored fields and checkpoints, theta_bifurcation, and the summary of how the run ended.
// Only rank 0 holds a recorder; gathering the data to it is the caller's (collective) part.
// Also reads back what a resumed run takes over from its checkpoint.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/io/ResultFile.hpp"
#include "engine/mesh/SlabMesh.hpp"
#include "engine/observables/OnsetTracker.hpp"
#include "engine/scene/Scene.hpp"

namespace gyrify {

struct StepRecord;
struct StepObservations;
struct ContinuationResult;
struct BifurcationEstimate;

// What a resumed run takes over from the checkpoint of its output (read once, on every rank).
struct Resumption {
  RunCheckpoint state;
  std::vector<double> thetas, curvatures;  // the /steps series so far (for theta_c)
  std::optional<OnsetBracket> onset;       // theta_c's bracket, once the crossing step was re-solved
  std::vector<double> stored_thetas;       // /fields/theta so far
  std::string resumed_at;                  // the earlier resumptions
};
// The checkpoint of `output`, if there is one; throws if it is damaged (result_file_damage), of
// another scene, or holds stored fields without their stress fields (of an earlier version).
std::optional<Resumption> read_resumption(const std::string& output, const Scene& scene);
// The /status of `output` when it is a finished result (no checkpoint beside it, not "running")
// whose scene_hash is `hash` (this scene and program version, engine/scene/SceneHash.hpp) and
// that reads back undamaged: what --resume answers without computing anything. nullopt otherwise.
std::optional<std::string> finished_status(const std::string& output, const std::string& hash);

// How a finished run ended, besides the continuation's result.
struct RunSummary {
  double theta_c = 0.0;
  double theta_c_between_steps = 0.0;
  std::optional<OnsetBracket> onset;           // theta_c's bracket (none: theta_c between the steps)
  std::string onset_note;                      // why theta_c has no bracket ("" when it has one or is NaN)
  bool stopped_after_onset = false;            // growth.stop_after_onset ended it early
  double newton_tolerance = 0.0;               // ||R||_2 (force units) the steps met
  std::map<std::string, double> term_seconds;  // per enabled assembly term (slowest rank)
  std::map<std::string, double> timings;       // per phase (schema::timing::phases)
  double total_seconds = 0.0;
  double cpu_seconds = 0.0;        // user + system time, summed over the ranks
  double peak_memory_bytes = 0.0;  // the largest resident set of any rank
};

class RunRecorder {
 public:
  // Opens "<output>.partial": new, or (resume) continued from "<output>.checkpoint". Throws.
  RunRecorder(const std::string& output, bool resume);

  void write_header(const Scene& scene, const SlabMesh& mesh, const std::map<std::string, std::string>& provenance);
  // A resumed run: its entry appended to the resumption history (the header is the checkpoint's).
  void note_resumption(const Resumption& resumption, const std::map<std::string, std::string>& provenance);
  // One accepted step: its values under /steps/ (solvers/run/StepObservers.hpp) and its Newton
  // history under /newton/.
  void append_step(const StepRecord& rec, const StepObservations& obs);
  void append_field(double theta, const std::vector<double>& field, const std::vector<double>& spectrum,
                    const StressFields& stress);
  void write_checkpoint(const RunCheckpoint& state);
  void record_bifurcation(const BifurcationEstimate& estimate);
  // theta_c's bracket as soon as it is known (a checkpoint after it carries it to a resumption).
  void record_onset(const OnsetBracket& bracket);
  void record_summary(const Scene& scene, const ContinuationResult& result, const RunSummary& summary);
  void set_status(const std::string& status);
  // The status of a run that an exception stopped; never throws (the disk may be full).
  void record_failure(const std::string& status) noexcept;
  // Renames the .partial file to the output (engine/io/ResultFile.hpp).
  void finish();

 private:
  ResultFile file_;
};

}  // namespace gyrify
