// The progress of a run, shaped for where standard error goes (README, Running a scene):
//  * a terminal: one self-overwriting line (step, theta, Newton and Krylov iterations, cuts,
//    elapsed, estimated time left), redrawn at every step and during the theta_bifurcation
//    search;
//  * anything else (a log file, a SLURM log, a sweep point's log): one plain line every
//    kLineSteps accepted steps or kLineSeconds, whichever comes first (and at step 0 and at
//    growth.stop), one when the
//    theta_bifurcation search starts; the run's summary line (apps/Simulation.cpp) on stdout.
// Silent with --quiet and on every rank but 0.
//
// The time left is learnt from the steps' own cost: the remaining growth at the cost per unit
// growth of the last kWindow steps (past the folding onset a step costs several times one
// before it), plus the theta_bifurcation search to come, estimated as the unfolded branch's
// length (from growth.start to theta_c + kBranchBeyondOnset, solvers/UnfoldedBranch.hpp) at the cheapest cost
// per unit growth seen (the unfolded, pre-onset regime; the bisection adds little).
#pragma once

#include <chrono>
#include <deque>
#include <string>

namespace gyrify {

struct StepRecord;

class ProgressLine {
 public:
  static constexpr int kLineSteps = 25;
  static constexpr double kLineSeconds = 60.0;
  static constexpr int kWindow = 10;

  // `branch`: a theta_bifurcation search follows the schedule.
  ProgressLine(bool enabled, double theta_start, double theta_stop, bool branch);
  void step(const StepRecord& rec);
  // theta_c once it is known (it bounds the search to come).
  void onset(double theta_c) { theta_c_ = theta_c; }
  // The search has started / has bracketed the loss of positive definiteness in (lo, hi).
  void branch_started();
  void branch(double theta_lo, double theta_hi);
  // Ends the live line (a terminal) before the run's summary.
  void finish();
  // "N Newton and K Krylov iterations" of the steps this process solved, for the summary.
  std::string totals() const;

 private:
  enum class Mode { quiet, terminal, log };
  double elapsed() const;
  double window_rate() const;
  double seconds_left(double theta) const;
  void line(const std::string& text, bool forced);

  Mode mode_;
  double start_, stop_, theta_c_;
  bool branch_;
  bool live_ = false;  // a terminal line is drawn and not yet ended
  std::chrono::steady_clock::time_point t0_;
  double last_line_ = 0.0;
  int since_line_ = 0, newton_ = 0, krylov_ = 0;
  std::deque<std::pair<double, double>> window_;  // (growth, seconds) of the last steps
  double cheapest_rate_ = 0.0;                    // seconds per unit growth, over a full window
};

}  // namespace gyrify
