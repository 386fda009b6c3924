// `gyrify sweep reduce`: every point's result file into one HDF5 phase map over the base
// thickness T0 and the amplitude A (docs/physics.md, The runs of the study), each cell averaged over the seeds.
//
// Layout (nT = number of T0 values, nA = of the amplitude axis, nS = of seeds):
//   /T0                      [nT]          base thickness [cm]
//   /A, /A_over_T0           [nT][nA]      amplitude [cm] and A/T0 of each cell; the sweep's
//                                          axis (attribute a_axis: "A_over_T0" or "A") is the
//                                          one constant down each column, also in /a_axis [nA]
//   /seed                    [nS]
//   /theta_c                 [nT][nA]      mean over the seeds with a value
//   /theta_c_std             [nT][nA]      sample standard deviation (NaN with fewer than 2)
//   /theta_c_count           [nT][nA]      seeds with a value
//   /theta_c_per_seed        [nT][nA][nS]
//   the same four for theta_bifurcation, wavelength (the last step's mean wavelength [cm]),
//   thickness_ratio (the last step's sulcal / gyral thickness) and folds (the last step's count)
//   /status                  [nT][nA][nS]  0 done, 1 failed, 2 pending (missing), 3 running,
//                                          4 interrupted (attribute status_codes)
//   /point_index             [nT][nA][nS]  the point's index in the manifest (-1: no point)
//   attributes: sweep_path, sweep_text, git_hash, date, points, points_done, points_failed,
//               points_missing, failures (one line per failed point with its reason)
// With a refinement axis (mesh.cells_across, mesh.level or mesh.cells_x, or growth.step; nR values) the datasets
// above are the finest mesh's (or smallest step's), and each quantity also has /<q>_by_resolution [nR][nT][nA] (seed
// means),
// /<q>_per_seed_by_resolution [nR][nT][nA][nS] and its extrapolation to the refined mesh
// (jobs/Extrapolation.hpp) /<q>_extrapolated, _error, _order, _method [nT][nA]; with /resolution
// [nR], /h and /cells [nR][nT][nA] ((T0 - A) / k for cells_across, else L_b / nx, or the growth step; the cell count)
// and /status_by_resolution [nR][nT][nA][nS]. A value is NaN where the point is not done, or where its run did not
// reach it (theta_c when <C^2> never reached the threshold); a failed point keeps the theta_c and theta_bifurcation
// it reached before it failed (the last step's quantities are NaN there). The file is written under .partial and
// renamed.
#pragma once

#include <string>
#include <vector>

#include "jobs/SweepPoints.hpp"

namespace gyrify {

struct PhaseMapSummary {
  std::size_t points = 0, done = 0, failed = 0, missing = 0;
};

// Throws SweepError if the points do not form a T0 x A x seed grid (another key varies).
PhaseMapSummary reduce_phase_map(const SweepSpec& spec, const std::vector<SweepPoint>& points,
                                 const std::string& output_path, const std::string& version, const std::string& date);

}  // namespace gyrify
