#include "interrupt.h"

#include <csignal>

namespace app {

namespace {
volatile std::sig_atomic_t received = 0;

extern "C" void record_signal(int signal) { received = signal; }
} // namespace

void catch_interrupts() {
  struct sigaction action {};
  action.sa_handler = record_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART | SA_RESETHAND;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int interrupt_signal() { return received; }

} // namespace app
