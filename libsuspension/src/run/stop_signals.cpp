// SIGINT/SIGTERM -> a flag (run.hpp, StopSignals). The handler does only async-signal-safe
// work: it stores the signal number; the driver checkpoints between chunks. A second
// signal while the first is being handled restores the default action and re-raises it,
// so an impatient Ctrl-C still ends the process (the last checkpoint stays intact: every
// write is a temporary file and a rename).
#include <suspension/run/run.hpp>

#include <csignal>

namespace suspension::channel {
namespace {
volatile std::sig_atomic_t received_signal = 0;
struct sigaction previous_int, previous_term;

extern "C" void on_stop_signal(int signal_number) {
  if (received_signal != 0) {
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
    return;
  }
  received_signal = signal_number;
}
}  // namespace

StopSignals::StopSignals() {
  received_signal = 0;
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, &previous_int);
  sigaction(SIGTERM, &action, &previous_term);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &previous_int, nullptr);
  sigaction(SIGTERM, &previous_term, nullptr);
}

bool StopSignals::received() { return received_signal != 0; }
int StopSignals::last_signal() { return static_cast<int>(received_signal); }

}  // namespace suspension::channel
