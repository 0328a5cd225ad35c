#include "strain_path.h"

#include "dem/boundaries/loading_ramp.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <utility>

namespace triaxial {

std::string Target::describe() const {
  const char *what = "axial strain";
  switch (kind) {
  case Kind::strain:
    break;
  case Kind::strain_change:
    what = "axial strain change";
    break;
  case Kind::deviator:
    what = "deviator (Pa)";
    break;
  case Kind::deviator_fraction:
    what = "deviator fraction";
    break;
  case Kind::stress_ratio:
    what = "stress ratio";
    break;
  }
  char text[64];
  std::snprintf(text, sizeof text, "%s %g", what, value);
  return text;
}

namespace {

/// A stress segment's approach stops when the gap to its target is below stop_fraction of the
/// segment's range and never slows below min_speed of the full speed (a gap closing
/// exponentially would never close); at rest the figure must lie within rest_fraction of the
/// range (a cycle's range is twice its amplitude: 0.5% of the amplitude, half the 1% a cycle
/// is held to), else up to max_nudges slow approaches at nudge_speed of the full speed follow.
constexpr double stop_fraction = 0.005, min_speed = 0.02, rest_fraction = 0.0025, nudge_speed = 0.01;
constexpr double floor_fraction = 5e-4;
constexpr int max_nudges = 3;

/// The controlled quantity of a stress target, from the control averages.
double controlled(const Stages &s, Target::Kind kind) {
  return kind == Target::Kind::stress_ratio ? s.averaged_axial() / s.averaged_radial()
                                            : s.averaged_axial() - s.averaged_radial();
}

/// The stress-target estimate of the travel (m) left: (y* - y) / (dy/dtravel) less the averages'
/// lag, from samples (travel, y) of the segment's last ramp strain.
class TravelLeft {
public:
  TravelLeft(double goal, int direction, double baseline)
      : goal_(goal), direction_(direction), baseline_(baseline) {}
  /// A sample at `travel` (m, along the segment's direction).
  void add(double travel, double y) {
    samples_.emplace_back(travel, y);
    while (samples_.size() > 2 && samples_[1].first <= travel - baseline_)
      samples_.pop_front();
  }
  /// At the controlled value y: 0 once passed; infinity while the tangent is unknown (fewer
  /// than three samples) or points away from the goal.  `lag`: the averages' lag (m of travel).
  double operator()(double y, double lag) const {
    const double gap = direction_ * (goal_ - y), k = slope();
    if (gap <= 0.0)
      return 0.0;
    return k > 0.0 ? gap / k - lag : std::numeric_limits<double>::infinity();
  }
  /// The gap to the goal now (along the direction): the averages' value y moved on by the lag
  /// (m of travel) along the tangent, where it is known.
  double gap(double y, double lag) const {
    const double k = slope();
    return direction_ * (goal_ - y) - (k > 0.0 ? k * lag : 0.0);
  }

private:
  /// dy/dtravel toward the goal over the samples; 0 while unknown (fewer than three samples, a
  /// baseline of round-off) or pointing away.
  double slope() const {
    if (samples_.size() < 3)
      return 0.0;
    const auto &[t0, y0] = samples_.front();
    const auto &[t1, y1] = samples_.back();
    if (!(t1 - t0 > 1e-3 * baseline_))
      return 0.0;
    const double k = direction_ * (y1 - y0) / (t1 - t0);
    return k > 0.0 ? k : 0.0;
  }

  double goal_;
  int direction_;
  double baseline_;
  std::deque<std::pair<double, double>> samples_;
};

/// A segment to the commanded travel `goal` (m): the ramp up, the fall landing on it.
void strain_segment(Stages &stages, const LoadingContext &c, double goal, bool last) {
  const double dt = stages.time_step(), v_full = c.strain_rate * stages.loading_height();
  const double t_ramp = dem::ramp_time(c.ramp_strain, c.strain_rate);
  const int direction = goal > stages.commanded_travel() ? 1 : -1;
  const double v0 = direction * stages.take_start_speed();
  bool falling = false;
  double v_fall = 0.0, t_fall = 0.0;
  std::uint64_t k_fall = 0;
  for (std::uint64_t k = 0;; ++k) {
    double v = dem::ramp_speed(static_cast<double>(k) * dt, t_ramp, v0, v_full);
    if (!falling) {
      const double remaining = direction * (goal - stages.commanded_travel());
      if (last && !(remaining > 0.0))
        break;
      if (!last && remaining <= 0.5 * v * t_ramp && k > 0)
        falling = true, k_fall = k, v_fall = v, t_fall = remaining > 0.0 ? 2.0 * remaining / v : t_ramp;
    }
    if (falling) {
      const double t = static_cast<double>(k - k_fall) * dt;
      if (t >= t_fall)
        break;
      v = 0.5 * v_fall * (1.0 + std::cos(M_PI * t / t_fall));
    }
    // Whether the loop ends after this step (its contacts are then recorded): the checks above
    // with the travel and time of the next step.
    const double speed = direction * v;
    const bool ends = falling ? static_cast<double>(k + 1 - k_fall) * dt >= t_fall
                              : last && !(direction * (goal - stages.travel_after(speed)) > 0.0);
    stages.drive(Stage::shear, speed, ends);
  }
}

/// One approach from rest toward the stress figure `goal` at speeds up to v_cap (reached over
/// t_up), steered as the header says, ending at rest within `tolerance` of it: the fall takes
/// T v / v_full (the ramp's mean deceleration), at least shortest_fall T: a quarter of the ramp
/// for the first approach (longer than the specimen's ringing), a sixteenth for a nudge at 1% of
/// the full speed (a longer fall travels on into the stiff response about a turn: q = 0 was
/// missed by 2.6 kPa with a quarter, by 0.3 kPa with a sixteenth; a stop within the nudge's own
/// ramp rings: deviator cycles then missed by 1.5% of their amplitude, against 0.5%).  False if
/// the commanded strain left [-limit_strain, limit_strain] first.
bool approach(Stages &stages, const LoadingContext &c, Target::Kind kind, double goal, double tolerance,
              double v_cap, double t_up, double shortest_fall, double limit_strain) {
  const double dt = stages.time_step(), h0 = stages.loading_height(), n = stages.averaging_steps();
  const double t_ramp = dem::ramp_time(c.ramp_strain, c.strain_rate), v_full = c.strain_rate * h0;
  const double tau = t_ramp / M_PI, v_min = std::min(min_speed * v_full, v_cap);
  const double max_deceleration = M_PI * v_full / t_ramp; // twice the ramp's largest acceleration
  const int direction = goal > controlled(stages, kind) ? 1 : -1;
  const double start = stages.commanded_travel(), v0 = direction * stages.take_start_speed();
  TravelLeft left(goal, direction, c.ramp_strain * h0);
  bool falling = false;
  double v_fall = 0.0, t_fall = 0.0, v_last = v0;
  std::uint64_t k_fall = 0;
  for (std::uint64_t k = 0;; ++k) {
    double v = 0.0;
    if (!falling) {
      const double y = controlled(stages, kind), lag = n * v_last * dt;
      if (k % static_cast<std::uint64_t>(n) == 0)
        left.add(direction * (stages.commanded_travel() - start), y);
      if (left.gap(y, lag) <= tolerance) {
        falling = true, k_fall = k, v_fall = v_last;
        t_fall = std::max(t_ramp * v_last / v_full, shortest_fall * t_ramp);
      } else {
        v = std::min(dem::ramp_speed(static_cast<double>(k) * dt, t_up, v0, v_cap),
                     std::max({left(y, lag) / tau, v_min, v_last - max_deceleration * dt}));
      }
    }
    if (falling) {
      const double t = static_cast<double>(k - k_fall) * dt;
      if (t >= t_fall)
        return true;
      v = 0.5 * v_fall * (1.0 + std::cos(M_PI * t / t_fall));
    }
    if (std::abs(stages.commanded_strain()) >= limit_strain)
      return false;
    const double speed = direction * v;
    const bool ends = (falling && static_cast<double>(k + 1 - k_fall) * dt >= t_fall) ||
                      std::abs(stages.travel_after(speed) / h0) >= limit_strain;
    stages.drive(Stage::shear, speed, ends);
    v_last = v;
  }
}

/// A segment to the stress figure `goal`: the approach; then, the platen at rest for 3 n steps
/// (the averages catch up: e^-3), a slow approach again while the figure misses by more than
/// the tolerance (the specimen relaxes when the platen stops: by 0.5-1% of a cycle's range on
/// the tiny case), at most max_nudges times.  The turn is the figure at the end of that: what
/// the specimen carries where the platen reverses; it relaxes further if held (stress
/// relaxation at a fixed strain: the next segment starts at once, as in a test whose platen
/// reverses when its load cell reads the target).  The tolerance at rest is rest_fraction of
/// the range, and never below floor_fraction of the confining stress (or of a ratio of 1): a
/// short segment has no scale of its own above the averages' noise.
bool stress_segment(Stages &stages, const LoadingContext &c, Target::Kind kind, double goal,
                    double limit_strain) {
  const double range = std::abs(goal - controlled(stages, kind)),
               v_full = c.strain_rate * stages.loading_height();
  const double t_ramp = dem::ramp_time(c.ramp_strain, c.strain_rate);
  const double scale = kind == Target::Kind::stress_ratio ? 1.0 : c.confining_stress;
  const double at_rest = std::max(rest_fraction * range, floor_fraction * scale);
  double v_cap = v_full, t_up = t_ramp, tolerance = stop_fraction * range;
  for (int attempt = 0;; ++attempt) {
    if (!approach(stages, c, kind, goal, tolerance, v_cap, t_up, attempt == 0 ? 0.25 : 1.0 / 16.0,
                  limit_strain))
      return false;
    const auto rest_steps = static_cast<std::uint64_t>(3.0 * stages.averaging_steps());
    for (std::uint64_t k = 0; k < rest_steps; ++k)
      stages.drive(Stage::shear, 0.0, k + 1 == rest_steps);
    if (std::abs(goal - controlled(stages, kind)) <= at_rest || attempt == max_nudges)
      return true;
    v_cap = nudge_speed * v_full, t_up = nudge_speed * t_ramp; // the ramp's acceleration
    tolerance = at_rest;
  }
}

} // namespace

bool run_segment(Stages &stages, const LoadingContext &c, const Target &target, double limit_strain,
                 bool last) {
  const double h0 = stages.loading_height(), start = stages.commanded_travel();
  bool reached = true;
  switch (target.kind) {
  case Target::Kind::strain:
  case Target::Kind::strain_change: {
    const double goal = target.kind == Target::Kind::strain ? target.value * h0 : start + target.value * h0;
    if (goal != start)
      strain_segment(stages, c, goal, last);
    break;
  }
  case Target::Kind::deviator_fraction:
    reached = stress_segment(stages, c, Target::Kind::deviator,
                             target.value * controlled(stages, Target::Kind::deviator), limit_strain);
    break;
  case Target::Kind::deviator:
  case Target::Kind::stress_ratio:
    reached = stress_segment(stages, c, target.kind, target.value, limit_strain);
    break;
  }
  if (!last && reached)
    stages.end_segment(target.describe());
  return reached;
}

} // namespace triaxial
