#include "stage_progress.h"

#include <cmath>
#include <cstdio>

namespace app {

namespace {
/// "1 h 02 min", "3 min 05 s", "42 s".
std::string duration(double seconds) {
  char text[32];
  const long s = std::lround(seconds);
  if (s >= 3600)
    std::snprintf(text, sizeof text, "%ld h %02ld min", s / 3600, s / 60 % 60);
  else if (s >= 60)
    std::snprintf(text, sizeof text, "%ld min %02ld s", s / 60, s % 60);
  else
    std::snprintf(text, sizeof text, "%ld s", s);
  return text;
}
} // namespace

void StageProgress::update(const char *stage, std::uint64_t steps, double axial_strain, double ratio,
                           double done, const std::string &detail) {
  if (mode_ == Mode::quiet)
    return;
  const Clock::time_point now = Clock::now();
  if (stage_ != stage) { // a new stage: its clock starts
    end_stage();
    stage_ = stage;
    stage_start_ = last_ = now;
    stage_steps_ = last_steps_ = steps;
    printed_ = false;
  }
  const double since = std::chrono::duration<double>(now - last_).count();
  const double due = mode_ == Mode::terminal ? 0.25 : interval_;
  if ((printed_ || detail.empty()) && since < due)
    return;
  const double elapsed = std::chrono::duration<double>(now - stage_start_).count();
  const double rate = since > 0.0 ? static_cast<double>(steps - last_steps_) / since : 0.0;
  std::string eta = "ETA unknown";
  if (std::isfinite(done) && done >= 0.01) // the start-up ramp's slow first percent would mislead
    eta = "ETA " + duration(elapsed * (1.0 - done) / done);
  char line[512];
  std::snprintf(line, sizeof line,
                "  %s: step %llu, axial strain %.3f%%, sigma_1/sigma_3 %.4f, %.0f steps/s, %s", stage,
                static_cast<unsigned long long>(steps), 100.0 * axial_strain, ratio, rate, eta.c_str());
  if (mode_ == Mode::terminal) {
    std::printf("\r%s\033[K", line);
    std::fflush(stdout);
    open_line_ = true;
  } else {
    std::printf("%s%s%s\n", line, detail.empty() ? "" : "; ", detail.c_str());
  }
  printed_ = true;
  last_ = now;
  last_steps_ = steps;
}

void StageProgress::end_stage() {
  if (open_line_)
    std::printf("\n");
  open_line_ = false;
}

void StageProgress::clear_line() {
  if (open_line_)
    std::printf("\r\033[K");
  open_line_ = false;
}

} // namespace app
