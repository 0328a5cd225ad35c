#pragma once
// Wall-clock time spent per phase of the time step, for the timing report.
#include <chrono>

namespace dem {

struct PhaseTimes {
  double search = 0.0;      ///< neighbour-list rebuilds and wall candidate lists (s)
  double forces = 0.0;      ///< contact and body forces (s), external boundaries included
  double external = 0.0;    ///< of `forces`: the external boundaries' contacts (the membrane's) (s)
  double integration = 0.0; ///< velocity Verlet kicks and drift, wall motion (s)
  double total() const { return search + forces + integration; }
};

/// Adds the time since construction (or the last lap) to a PhaseTimes member.
class PhaseClock {
public:
  PhaseClock() : last_(std::chrono::steady_clock::now()) {}
  void lap(double &into) {
    const auto now = std::chrono::steady_clock::now();
    into += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }

private:
  std::chrono::steady_clock::time_point last_;
};

} // namespace dem
