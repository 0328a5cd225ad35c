#pragma once
// Progress of the stepping, which can take minutes in silence (322 s in one consolidation): the
// stage, its step count, the axial strain in the stage, sigma_1 / sigma_3, the steps per second
// and, where the stage's length is known (a loading program's path), the time left (from the
// stage's time so far, once 1% of the path is done).
//   terminal (stdout is a terminal): one line per stage, rewritten in place at most 4 times a
//            second, ended when the stage ends;
//   log      (a file or a pipe): a plain line when the stage's first window ends, then at most
//            every `interval` seconds of wall time, with the stage's own figures (a
//            consolidation window's stresses against their targets, the unbalanced force ratio
//            and the porosity; a loading's segment and stresses);
//   quiet    (--quiet): nothing.
// By wall time rather than by a count of steps, since a step costs ~5 us for 500 spheres and
// milliseconds for 50,000: a few lines a minute whatever the size.
#include <chrono>
#include <cstdint>
#include <string>

namespace app {

class StageProgress {
public:
  enum class Mode { terminal, log, quiet };
  StageProgress(Mode mode, double interval_seconds) : mode_(mode), interval_(interval_seconds) {}
  Mode mode() const { return mode_; }
  /// The state after a step of `stage`: `steps` the run's steps, `axial_strain` in the stage,
  /// `ratio` sigma_1 / sigma_3, `done` the fraction of the stage done (NaN: unknown), `detail`
  /// the stage's own figures.  Prints when due.
  void update(const char *stage, std::uint64_t steps, double axial_strain, double ratio, double done,
              const std::string &detail);
  /// The stage ended: the terminal's line is closed (the next line starts below it).
  void end_stage();
  /// Before a line of its own is printed: the terminal's line is cleared first.
  void clear_line();

private:
  using Clock = std::chrono::steady_clock;
  Mode mode_;
  double interval_;
  std::string stage_; // the stage of the line now
  Clock::time_point stage_start_, last_;
  std::uint64_t stage_steps_ = 0, last_steps_ = 0;
  bool printed_ = false, open_line_ = false;
};

} // namespace app
