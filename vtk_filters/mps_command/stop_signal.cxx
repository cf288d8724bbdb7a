#include "stop_signal.h"

#include <csignal>

namespace {
volatile std::sig_atomic_t received = 0;

// Async-signal-safe: a store to a sig_atomic_t and nothing else.
extern "C" void record_stop_signal(int signal_number) { received = signal_number; }
}  // namespace

void install_stop_signal_handlers() {
  struct sigaction action {};
  action.sa_handler = record_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // a write() in progress finishes instead of failing with EINTR
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int stop_signal_received() { return received; }

const char* stop_signal_name(int signal_number) {
  return signal_number == SIGINT ? "SIGINT" : signal_number == SIGTERM ? "SIGTERM" : "a signal";
}
