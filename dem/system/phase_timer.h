#pragma once
// Wall-clock time spent per phase of the time step, for the timing report.
#include <chrono>

namespace dem {

struct PhaseTimes {
  double search = 0.0;      ///< neighbour-list rebuilds and wall candidate lists (s)
  double forces = 0.0;      ///< contact and body forces (s), external boundaries included
  double external = 0.0;    ///< of `forces`: the external boundaries' contacts (the membrane's) (s)
  /// The periodic images made at each rebuild, moved with their owners and their forces folded
  /// back each step (s), taken out of `search` and `forces`; their contacts are in `forces`.
  double images = 0.0;
  double integration = 0.0; ///< velocity Verlet kicks and drift, wall motion (s)
  double total() const { return search + forces + integration + images; }
};

/// Adds the time since construction (or the last lap) to a PhaseTimes member.
class PhaseClock {
public:
  PhaseClock() : last_(std::chrono::steady_clock::now()) {}
  /// Seconds since a time point, for a phase inside another.
  static double since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  }
  void lap(double &into) {
    const auto now = std::chrono::steady_clock::now();
    into += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }

private:
  std::chrono::steady_clock::time_point last_;
};

} // namespace dem
