#include "apps/ProgressLine.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "solvers/GrowthContinuation.hpp"
#include "solvers/UnfoldedBranch.hpp"

namespace gyrify {

namespace {

std::string seconds(double s) {
  char text[32];
  if (!std::isfinite(s)) return "?";
  if (s < 600.0)
    std::snprintf(text, sizeof text, "%.0f s", s);
  else
    std::snprintf(text, sizeof text, "%.1f min", s / 60.0);
  return text;
}
}  // namespace

ProgressLine::ProgressLine(bool enabled, double theta_start, double theta_stop, bool branch)
    : mode_(!enabled                ? Mode::quiet
            : isatty(STDERR_FILENO) ? Mode::terminal
                                    : Mode::log),
      start_(theta_start),
      stop_(theta_stop),
      theta_c_(std::numeric_limits<double>::quiet_NaN()),
      branch_(branch),
      t0_(std::chrono::steady_clock::now()) {}

double ProgressLine::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

// Seconds per unit growth over the window (NaN while it holds no growth).
double ProgressLine::window_rate() const {
  double growth = 0.0, spent = 0.0;
  for (const auto& [dg, dt] : window_) growth += dg, spent += dt;
  return growth > 0.0 ? spent / growth : std::numeric_limits<double>::quiet_NaN();
}

double ProgressLine::seconds_left(double theta) const {
  const double recent = window_rate();
  if (!std::isfinite(recent)) return recent;
  double left = std::max(stop_ - theta, 0.0) * recent;
  if (branch_) {
    const double end = std::isfinite(theta_c_) ? std::min(stop_, theta_c_ + kBranchBeyondOnset) : stop_;
    const double rate = cheapest_rate_ > 0.0 ? cheapest_rate_ : recent;
    left += std::max(end - start_, 0.0) * rate;
  }
  return left;
}

void ProgressLine::line(const std::string& text, bool forced) {
  if (mode_ == Mode::terminal) {
    std::fprintf(stderr, "\r%-100s", text.c_str());
    live_ = true;
  } else if (mode_ == Mode::log && (forced || since_line_ >= kLineSteps || elapsed() - last_line_ >= kLineSeconds)) {
    std::fprintf(stderr, "%s\n", text.c_str());
    since_line_ = 0;
    last_line_ = elapsed();
  }
  std::fflush(stderr);
}

void ProgressLine::step(const StepRecord& rec) {
  if (mode_ == Mode::quiet) return;
  ++since_line_;
  newton_ += rec.outcome.newton_iterations, krylov_ += rec.outcome.linear_iterations;
  window_.emplace_back(rec.increment, rec.wall_seconds);
  if (int(window_.size()) > kWindow) window_.pop_front();
  if (int(window_.size()) == kWindow) {
    const double rate = window_rate();
    if (std::isfinite(rate) && (cheapest_rate_ == 0.0 || rate < cheapest_rate_)) cheapest_rate_ = rate;
  }
  char text[200];
  std::snprintf(text, sizeof text, "step %4d  theta %.4f  Newton %2d  Krylov %4d  cuts %d%s  elapsed %s  left ~%s",
                rec.index, rec.theta, rec.outcome.newton_iterations, rec.outcome.linear_iterations, rec.cuts,
                rec.outcome.last_stage == SolveStage::newton ? "" : " (descent)", seconds(elapsed()).c_str(),
                seconds(seconds_left(rec.theta)).c_str());
  line(text, rec.index == 0 || rec.theta >= stop_ - 1e-9);  // the first and the last always
}

void ProgressLine::branch_started() {
  if (mode_ == Mode::quiet) return;
  finish();
  line("theta_bifurcation: following the unfolded branch, elapsed " + seconds(elapsed()), true);
}

void ProgressLine::branch(double theta_lo, double theta_hi) {
  if (mode_ == Mode::quiet) return;
  char text[200];
  std::snprintf(text, sizeof text, "theta_bifurcation: positive definite to %.4f, probed %.4f  elapsed %s", theta_lo,
                theta_hi, seconds(elapsed()).c_str());
  line(text, false);
}

void ProgressLine::finish() {
  if (live_) std::fprintf(stderr, "\n");
  live_ = false;
  std::fflush(stderr);
}

std::string ProgressLine::totals() const {
  return std::to_string(newton_) + " Newton and " + std::to_string(krylov_) + " Krylov iterations";
}

}  // namespace gyrify
