#pragma once
// SIGINT / SIGTERM during the stepping.  The handler only records the signal (a sig_atomic_t,
// nothing else is async-signal-safe enough); TriaxialRun checks it once per step (one load, a
// negligible cost beside a step's ~0.1-10 ms), finishes the current history row and throws
// RunInterrupted, and the run then writes the packing reached and summary.json marked
// "interrupted": true.  The program exits with 128 + the signal (130 for SIGINT, 143 for
// SIGTERM), as a shell reports a command killed by it.  The handlers reset themselves
// (SA_RESETHAND): a second signal stops the program at once.
namespace app {

/// Thrown by the stepping loop after the current history row when a signal arrived.
struct RunInterrupted {};

/// Installs the handlers for SIGINT and SIGTERM.
void catch_interrupts();
/// 0, or the signal received since catch_interrupts().
int interrupt_signal();
/// The exit code of a run stopped by `signal`: 128 + signal.
constexpr int interrupted_exit_code(int signal) { return 128 + signal; }

} // namespace app
