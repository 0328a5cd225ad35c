#include "triaxial_stages.h"

#include "unbalanced_force.h"

#include "dem/boundaries/loading_ramp.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace coupling {

const char *stage_name(Stage stage) {
  switch (stage) {
  case Stage::preparation:
    return "preparation";
  case Stage::consolidation:
    return "consolidation";
  case Stage::shear:
    break;
  }
  return "shear";
}

TriaxialStages::TriaxialStages(dem::DemSystem &sys, std::size_t bottom_platen, std::size_t top_platen,
                               LateralBoundary &lateral, double solid_volume, const StageSettings &settings,
                               StageObserver &observer)
    : sys_(sys), bottom_(bottom_platen), top_(top_platen), lateral_(lateral), solid_volume_(solid_volume),
      settings_(settings), observer_(observer) {}

void TriaxialStages::step(Stage stage, bool record, bool last) {
  lateral_.update();
  sys_.wall(top_).set_area(lateral_.platen_area());
  sys_.wall(bottom_).set_area(lateral_.platen_area());
  sys_.set_record_contacts(record || observer_.record_contacts(stage, last));
  sys_.step();
  observer_.after_step(stage);
}

template <class Done>
bool TriaxialStages::run_windows(Stage stage, std::uint64_t max_steps, Done done, Window &last) {
  const unsigned int window = settings_.window;
  const std::uint64_t start = sys_.steps_done();
  double h0 = height(), v0 = lateral_.volume();
  while (sys_.steps_done() - start + window <= max_steps) {
    double axial = 0.0, radial = 0.0, bottom = 0.0;
    for (unsigned int k = 0; k < window; ++k) {
      step(stage, k + 1 == window);
      axial += axial_stress();
      bottom += sys_.wall(bottom_).normal_stress();
      radial += lateral_.radial_stress();
    }
    // The step is known once the system is initialised (its first step).
    const double h = height(), v = lateral_.volume(), window_time = window * sys_.time_step();
    last = Window{axial / window, radial / window, bottom / window, unbalanced_force_ratio(sys_), porosity(),
                  std::max(std::abs(h / h0 - 1.0), std::abs(v / v0 - 1.0)) / window_time};
    h0 = h, v0 = v;
    observer_.after_window(stage, last);
    if (done(last))
      return true;
  }
  return false;
}

TriaxialStages::Outcome TriaxialStages::compact(double stress, double target_porosity, double porosity_tolerance,
                                                std::uint64_t max_steps, Window &last) {
  lateral_.fix();
  dem::StressServo servo = settings_.servo;
  servo.target_stress = stress;
  sys_.wall(top_).set_servo(lateral_.platen_area(), servo);
  // At rest: three windows in a row still (one is not enough: a platen bouncing on a loose
  // packing can meet both by chance).  A frictionless packing creeps for long under a constant
  // stress, its unbalanced force ratio staying ~0.05: the consolidation brings it to rest.
  double previous = porosity();
  int still_windows = 0;
  Outcome outcome = Outcome::max_steps;
  run_windows(Stage::preparation, max_steps, [&](const Window &w) {
    const bool still = std::abs(w.porosity - previous) < porosity_tolerance &&
                       std::abs(w.axial / stress - 1.0) < settings_.tolerance;
    previous = w.porosity;
    still_windows = still ? still_windows + 1 : 0;
    if (target_porosity > 0.0 && w.porosity <= target_porosity)
      outcome = Outcome::target;
    else if (still_windows >= 3)
      outcome = Outcome::rest;
    return outcome != Outcome::max_steps;
  }, last);
  return outcome;
}

bool TriaxialStages::consolidate(double sigma3, bool lateral_servo, double shear_rate, std::uint64_t max_steps,
                                 Window &last, const std::function<bool(const Window &)> &also) {
  dem::StressServo servo = settings_.servo;
  servo.target_stress = sigma3;
  sys_.wall(top_).set_servo(lateral_.platen_area(), servo);
  const bool both = settings_.both_platens;
  if (both)
    sys_.wall(bottom_).set_servo(lateral_.platen_area(), servo);
  if (lateral_servo)
    lateral_.hold(sigma3);
  const double tol = settings_.tolerance, max_rate = settings_.creep_fraction * shear_rate;
  const bool done = run_windows(Stage::consolidation, max_steps, [&](const Window &w) {
    const bool extra = !also || also(w); // every window: `also` may keep a state
    const bool radial_held = !lateral_servo || !lateral_.holds_measured_stress() || std::abs(w.radial / sigma3 - 1.0) < tol;
    const bool bottom_held = !both || std::abs(w.bottom / sigma3 - 1.0) < tol;
    return std::abs(w.axial / sigma3 - 1.0) < tol && bottom_held && radial_held &&
           w.unbalanced < settings_.unbalanced && w.creep_rate < max_rate && extra;
  }, last);
  sys_.wall(bottom_).set_velocity(common::Vec3::Zero()); // the shear's pedestal
  return done;
}

std::uint64_t TriaxialStages::shear_steps(double rate, double ramp_strain, double final_strain) const {
  const double h0 = height(), v = rate * h0, dt = sys_.time_step();
  if (!(v > 0.0))
    throw std::logic_error("TriaxialStages::shear: the strain rate must be > 0");
  const double t_ramp = dem::ramp_time(ramp_strain, rate);
  std::uint64_t steps = 0;
  for (double travel = 0.0; travel < final_strain * h0; ++steps)
    travel += dem::ramp_speed(static_cast<double>(steps) * dt, t_ramp, v) * dt;
  return steps;
}

std::uint64_t TriaxialStages::shear(double rate, double ramp_strain, double final_strain) {
  const std::uint64_t steps = shear_steps(rate, ramp_strain, final_strain);
  const double v = rate * height(), dt = sys_.time_step(), t_ramp = dem::ramp_time(ramp_strain, rate);
  for (std::uint64_t k = 0; k < steps; ++k) {
    sys_.wall(top_).set_velocity(common::Vec3(0, 0, -dem::ramp_speed(static_cast<double>(k) * dt, t_ramp, v)));
    step(Stage::shear, false, k + 1 == steps);
  }
  return steps;
}

} // namespace coupling
