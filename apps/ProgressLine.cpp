#include "apps/ProgressLine.hpp"

#include <unistd.h>

#include <cstdio>

namespace gyrify {

ProgressLine::ProgressLine(bool enabled, double theta_start, double theta_stop)
    : enabled_(enabled && isatty(STDERR_FILENO)),
      start_(theta_start),
      stop_(theta_stop),
      t0_(std::chrono::steady_clock::now()) {}

void ProgressLine::update(int step, double theta, int newton, int krylov, int cuts, const std::string& method) {
  if (!enabled_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  const double done = (theta - start_) / std::max(stop_ - start_, 1e-300);
  const double left = done > 1e-6 ? elapsed * (1.0 - done) / done : 0.0;
  std::fprintf(stderr, "\rstep %4d  theta %.4f  Newton %2d  Krylov %4d  cuts %d%s  elapsed %6.1f s  left ~%6.1f s ",
               step, theta, newton, krylov, cuts, method == "newton" ? "" : " (pseudo-transient)", elapsed, left);
  std::fflush(stderr);
}

void ProgressLine::finish(const std::string& status) {
  if (!enabled_) return;
  std::fprintf(stderr, "\n%s\n", status.c_str());
}

}  // namespace gyrify
