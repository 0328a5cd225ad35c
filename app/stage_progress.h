#pragma once
// Progress lines during the preparation and the consolidation, which can take minutes in
// silence (322 s in one run): after the first window, then at most every `interval` seconds of
// wall time.  By time rather than by a count of windows, since a window costs ~0.1 s for 500
// spheres and minutes for 50,000: a few lines a minute whatever the size.
#include <chrono>
#include <cstdint>

namespace app {

class StageProgress {
public:
  explicit StageProgress(double interval_seconds = 5.0) : interval_(interval_seconds) {}
  /// After a window of `stage`: the window's mean stresses relative to their targets minus 1,
  /// the unbalanced force ratio of its last step and the porosity.  Prints to stdout when due.
  void window(const char *stage, std::uint64_t steps, double axial_error, double radial_error, double unbalanced,
              double porosity);

private:
  using Clock = std::chrono::steady_clock;
  double interval_;
  bool printed_ = false;
  Clock::time_point last_;
};

} // namespace app
