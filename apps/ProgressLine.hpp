// One self-overwriting status line on a terminal for long runs: growth step, theta, Newton and
// Krylov iterations, elapsed and estimated remaining time. Silent with --quiet, when standard
// error is not a terminal, and on every rank but 0.
#pragma once

#include <chrono>
#include <string>

namespace gyrify {

class ProgressLine {
 public:
  ProgressLine(bool enabled, double theta_start, double theta_stop);
  void update(int step, double theta, int newton, int krylov, int cuts, const std::string& method);
  void finish(const std::string& status);

 private:
  bool enabled_;
  double start_, stop_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace gyrify
