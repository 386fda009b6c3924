// The result file of one run (HDF5). This is the one place that defines its layout; the reader
// below reads it back with the same names (tests, reducer, tools). No Trilinos, no MPI here:
// the caller gathers global data to one rank and only that rank writes.
//
// Layout (global mesh order, independent of the number of ranks):
//   /scene                  string   resolved scene (YAML text)
//   /status                 string   "running" (while the run goes on) | "converged" |
//                                    "failed at theta = ..." | "interrupted at theta = ..."
//   attributes on /         git_hash, ranks, seed, date, build_type, ... (strings), and the
//                           numeric attributes given with set_attribute
//   /mesh/nodes             double   [n_nodes][2]  reference coordinates
//   /mesh/cells             int64    [n_cells][4]  node ids, counter-clockwise
//   /mesh/region            int32    [n_cells]     0 = white matter, 1 = gray matter
//   /steps/<name>           double   [n_steps]     one value per accepted growth step
//                           (theta, newton_iterations, linear_iterations, wall_seconds,
//                            residual_norm, energy, and observables added by later code)
//   /fields/theta           double   [n_stored]
//   /fields/displacement    double   [n_stored][n_nodes][2]
//   /fields/spectrum        double   [n_stored][n_modes]  |h_m|^2 of u_y along the top surface,
//                                    m = 1 .. n_modes (only when the spectrum is computed)
//   /fields/cauchy_stress   double   [n_stored][n_cells][4]  sigma_xx, sigma_yy, sigma_xy, sigma_zz
//   /fields/pressure, /fields/von_mises, /fields/elastic_J, /fields/growth
//                           double   [n_stored][n_cells]  the stress state at each cell's centre
//                                    (StressFields below; written by a run with every field)
//   /bifurcation/<name>     double   [n]           probes of the unfolded branch (theta, and
//                                    negative_eigenvalue: NaN where positive definite)
//   /newton/{step,iteration,residual}  double [n]  ||R||_2 of every iterate of the solve that
//                                    ended each accepted step (iteration 0: its start)
//   /timings/<phase>        double   seconds per phase (attributes would do, datasets are simpler
//                           to read)
// The file is written under "<path>.partial" and renamed to <path> by finish(); a run that dies
// leaves only the .partial file. Every write is refused (std::runtime_error, the file as it was
// last flushed) when the disk or the file-size limit has no room for it (engine/io/FileRoom.hpp).
//
// Every group and dataset of a finished file (and of a checkpoint) carries a checksum, and every
// chunked dataset HDF5's Fletcher32 filter (engine/io/ResultChecksums.hpp).
//
// Checkpoint "<path>.checkpoint": a copy of the .partial file as it was after an accepted step,
// plus what a run needs to continue from there (written atomically: under "<path>.checkpoint.tmp",
// then renamed):
//   attributes checkpoint_theta, checkpoint_increment (the next growth increment),
//              checkpoint_steps (accepted steps so far), checkpoint_cuts (step cuts so far)
//   /checkpoint/displacement  double [2 n_nodes]  the state at checkpoint_theta
//   /checkpoint/spectrum      double [n_modes]    of that state (empty when not computed)
//   checkpoint_previous_theta, /checkpoint/previous_displacement: the accepted state before it
//                             (the secant predictor's; empty when there is none)
// A resumed run copies it back to the .partial file and appends from there, so its result file
// holds exactly what an uninterrupted run's would (docs/sweeps.md).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/io/ScheduleState.hpp"

namespace gyrify {

// A checkpoint: where the schedule stands, and the states to continue from (global node order).
struct RunCheckpoint : ScheduleState {
  std::vector<double> displacement;           // at last_theta, 2 per node
  std::vector<double> spectrum;               // of that state (may be empty)
  double previous_theta = 0.0;                // the accepted growth before last_theta
  std::vector<double> previous_displacement;  // at previous_theta (empty: none)
};

std::string checkpoint_path_for(const std::string& result_path);  // "<path>.checkpoint"

// True while a process has "<result_path>.partial" open for writing (the run's own flock of it,
// ResultFile; independent of HDF5_USE_FILE_LOCKING).
bool result_being_written(const std::string& result_path);

// "" if every group and dataset of the file at `path` (a result, a checkpoint, a view or a phase
// map, finished by this program) reads back and matches the checksum written when it was
// finished; else what is damaged ("/steps/theta: its checksum does not match ...";
// engine/io/ResultChecksums.hpp).
std::string result_file_damage(const std::string& path);

// The stress state of every cell at one stored field, global cell order (docs/observables.md,
// Stress fields; engine/material/CauchyStress.hpp). Units of stress: the moduli's (the scene's E).
struct StressFields {
  std::vector<double> cauchy_stress;  // 4 per cell: sigma_xx, sigma_yy, sigma_xy, sigma_zz
  std::vector<double> pressure;       // 1 per cell: -(sigma_xx + sigma_yy + sigma_zz) / 3
  std::vector<double> von_mises;      // 1 per cell: sqrt(3/2 s : s), s the 3-D deviator
  std::vector<double> elastic_J;      // 1 per cell: J_e = det F_e
  std::vector<double> growth;         // 1 per cell: J_g = det F_g (theta in the gray matter, 1 in the white)

  bool empty() const { return cauchy_stress.empty(); }
};

struct MeshArrays {
  std::vector<double> nodes;         // 2 per node
  std::vector<std::int64_t> cells;   // nodes_per_cell per cell, in the order of engine/mesh/ElementShape.hpp
  int nodes_per_cell = 4;            // 4 (mesh.order 1) or 9 (mesh.order 2)
  std::vector<std::int32_t> region;  // 1 per cell
};

class ResultFile {
 public:
  // Creates "<path>.partial" (truncating any earlier one).
  explicit ResultFile(const std::string& path);
  // Continues a run: copies "<path>.checkpoint" to "<path>.partial" and opens it for appending,
  // without the checkpoint-only parts (read them with ResultReader::checkpoint() first).
  struct Resume {};
  ResultFile(const std::string& path, Resume);
  ~ResultFile();  // closes; if finish() was not called, the .partial file stays as it is
  ResultFile(const ResultFile&) = delete;
  ResultFile& operator=(const ResultFile&) = delete;

  void write_scene(const std::string& yaml_text);
  void write_provenance(const std::map<std::string, std::string>& attributes);
  void set_attribute(const std::string& name, double value);
  void set_attribute(const std::string& name, const std::string& text);
  void write_mesh(const MeshArrays& mesh);
  // Appends one value per named series under /steps/ (all series must be appended together,
  // with the same set of names at every step); the file is flushed after each call.
  void append_step(const std::map<std::string, double>& values);
  // Appends a displacement field (2 values per node, global order) under /fields/, the spectrum
  // at that step when given (the same length at every call; empty = none), and the stress
  // fields when given (one row per mesh cell; given at every call or at none).
  void append_field(double theta, const std::vector<double>& displacement, const std::vector<double>& spectrum = {},
                    const StressFields& stress = {});
  // The cells (4 per cell) and regions of the seam-cut view for ParaView (engine/io/XdmfIndex.hpp,
  // write_view_file), /viz/cells and /viz/region.
  void write_view_mesh(const std::vector<std::int64_t>& cells, const std::vector<std::int32_t>& region);
  void write_timings(const std::map<std::string, double>& seconds);
  // Appends the residual norms of the solve that ended accepted step `step` under /newton/.
  void append_newton_history(int step, const std::vector<double>& residuals);
  // A whole 1-D series at `path` (e.g. "/bifurcation/theta"), its group created if needed.
  void write_array(const std::string& path, const std::vector<double>& values);
  // A whole 2-D array [rows][cols] (row-major values) at `path`.
  void write_matrix(const std::string& path, std::size_t rows, std::size_t cols, const std::vector<double>& values);
  // An array of any shape (row-major values).
  void write_array(const std::string& path, const std::vector<std::size_t>& dims, const std::vector<double>& values);
  void set_status(const std::string& status);
  // Writes "<path>.checkpoint": the file as it is now plus `state` (see the layout above), through
  // "<path>.checkpoint.tmp", which a failed write removes (the earlier checkpoint stays).
  void write_checkpoint(const RunCheckpoint& state);
  // Flushes and closes "<path>.partial", reopens it to write the checksum of everything it holds
  // as read back (a file that does not read back is not finished: throws), and renames it to
  // <path>; removes "<path>.checkpoint" (the run has ended, converged or failed). Throws, with the
  // status "failed to finish: ..." written, if the .partial file is no longer at its path (its
  // folder moved away during the run).
  void finish();

  const std::string& path() const;

 private:
  void write_checkpoint_copy(const RunCheckpoint& state, const std::string& temporary);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Reads a finished (or .partial) result file back.
class ResultReader {
 public:
  explicit ResultReader(const std::string& path);
  ~ResultReader();
  ResultReader(const ResultReader&) = delete;
  ResultReader& operator=(const ResultReader&) = delete;

  std::string scene() const;
  std::string status() const;
  std::string string_attribute(const std::string& name) const;
  double numeric_attribute(const std::string& name) const;
  bool has(const std::string& dataset_path) const;
  MeshArrays mesh() const;
  std::vector<double> step_series(const std::string& name) const;
  std::vector<double> array(const std::string& path) const;  // write_array, write_matrix (row-major)
  std::vector<double> field_thetas() const;
  std::vector<double> displacement(std::size_t stored_index) const;  // 2 per node
  std::vector<double> spectrum(std::size_t stored_index) const;      // |h_m|^2, m = 1, 2, ...
  StressFields stress(std::size_t stored_index) const;               // empty if the file has none
  std::map<std::string, double> timings() const;
  // The checkpoint-only parts of a "<path>.checkpoint" file (throws if it is not one).
  RunCheckpoint checkpoint() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gyrify
