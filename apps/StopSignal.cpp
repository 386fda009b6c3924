#include "apps/StopSignal.hpp"

#include <csignal>
#include <initializer_list>

namespace gyrify {
namespace {
volatile std::sig_atomic_t g_signal = 0;
extern "C" void on_signal(int sig) { g_signal = sig; }
}  // namespace

void install_stop_signals() {
  for (int sig : {SIGINT, SIGTERM, SIGUSR1}) std::signal(sig, on_signal);
  // A write past the file-size limit (ulimit -f) then fails with EFBIG like one on a full disk,
  // and is reported as such, instead of killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
}

int stop_signal() { return g_signal; }

}  // namespace gyrify
