#include "stages.h"

#include "unbalanced_force.h"

#include "dem/boundaries/loading_ramp.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace triaxial {

const char *stage_name(Stage stage) {
  switch (stage) {
  case Stage::preparation:
    return "preparation";
  case Stage::consolidation:
    return "consolidation";
  case Stage::isotropic:
    return "isotropic";
  case Stage::shear:
    break;
  }
  return "shear";
}

Stages::Stages(dem::DemSystem &sys, std::size_t bottom_platen, std::size_t top_platen,
               LateralBoundary &lateral, double solid_volume, const StageSettings &settings,
               StageObserver &observer)
    : sys_(sys), bottom_(bottom_platen), top_(top_platen), lateral_(lateral), solid_volume_(solid_volume),
      settings_(settings), observer_(observer) {}

void Stages::step(Stage stage, bool record, bool last) {
  lateral_.update();
  sys_.wall(top_).set_area(lateral_.platen_area());
  sys_.wall(bottom_).set_area(lateral_.platen_area());
  sys_.set_record_contacts(record || observer_.record_contacts(stage, last));
  sys_.step();
  const dem::PlaneWall &top = sys_.wall(top_);
  const double a = top.reaction().elastic_force / top.area(), r = lateral_.radial_stress(),
               n = settings_.control_averaging_steps;
  mean_axial_ = averaged_ ? mean_axial_ + (a - mean_axial_) / n : a;
  mean_radial_ = averaged_ ? mean_radial_ + (r - mean_radial_) / n : r;
  averaged_ = true;
  observer_.after_step(stage);
}

template <class Done>
bool Stages::run_windows(Stage stage, std::uint64_t max_steps, Done done, Window &last) {
  const unsigned int window = settings_.window;
  const std::uint64_t start = sys_.steps_done();
  double h0 = height(), v0 = lateral_.volume();
  while (sys_.steps_done() - start + window <= max_steps) {
    double axial = 0.0, radial = 0.0, bottom = 0.0, top_v2 = 0.0, bottom_v2 = 0.0;
    for (unsigned int k = 0; k < window; ++k) {
      step(stage, k + 1 == window);
      axial += axial_stress();
      bottom += sys_.wall(bottom_).normal_stress();
      radial += lateral_.radial_stress();
      top_v2 += sys_.wall(top_).velocity().squaredNorm();
      bottom_v2 += sys_.wall(bottom_).velocity().squaredNorm();
    }
    // The step is known once the system is initialised (its first step).
    const double h = height(), v = lateral_.volume(), window_time = window * sys_.time_step();
    last = Window{axial / window,
                  radial / window,
                  bottom / window,
                  unbalanced_force_ratio(sys_),
                  porosity(),
                  std::max(std::abs(h / h0 - 1.0), std::abs(v / v0 - 1.0)) / window_time,
                  std::sqrt(std::max(top_v2, bottom_v2) / window)};
    h0 = h, v0 = v;
    observer_.after_window(stage, last);
    if (done(last))
      return true;
  }
  return false;
}

Stages::Outcome Stages::compact(double stress, double target_porosity, double porosity_tolerance,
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
  run_windows(
      Stage::preparation, max_steps,
      [&](const Window &w) {
        const bool still = std::abs(w.porosity - previous) < porosity_tolerance &&
                           std::abs(w.axial / stress - 1.0) < settings_.tolerance;
        previous = w.porosity;
        still_windows = still ? still_windows + 1 : 0;
        if (target_porosity > 0.0 && w.porosity <= target_porosity)
          outcome = Outcome::target;
        else if (still_windows >= 3)
          outcome = Outcome::rest;
        return outcome != Outcome::max_steps;
      },
      last);
  return outcome;
}

bool Stages::consolidate(double sigma3, bool lateral_servo, double shear_rate, std::uint64_t max_steps,
                         Window &last, const std::function<bool(const Window &)> &also) {
  dem::StressServo servo = settings_.servo;
  servo.target_stress = sigma3;
  sys_.wall(top_).set_servo(lateral_.platen_area(), servo);
  if (settings_.both_platens)
    sys_.wall(bottom_).set_servo(lateral_.platen_area(), servo);
  if (lateral_servo)
    lateral_.hold(sigma3);
  const std::uint64_t start = sys_.steps_done();
  bool done = wait_at_rest(Stage::consolidation, sigma3, lateral_servo, shear_rate, max_steps, last, also);
  sys_.wall(bottom_).set_velocity(common::Vec3::Zero()); // the loading's pedestal
  if (done && settings_.both_platens)                    // at rest again on it (see the declaration)
    done = wait_at_rest(Stage::consolidation, sigma3, lateral_servo, shear_rate,
                        max_steps - (sys_.steps_done() - start), last, also);
  return done;
}

bool Stages::wait_at_rest(Stage stage, double stress, bool lateral_servo, double shear_rate,
                          std::uint64_t max_steps, Window &last,
                          const std::function<bool(const Window &)> &also) {
  held_stress_ = stress;
  const bool both = sys_.wall(bottom_).motion() == dem::PlaneWall::Motion::servo;
  const double tol = settings_.tolerance, max_rate = settings_.creep_fraction * shear_rate;
  return run_windows(
      stage, max_steps,
      [&](const Window &w) {
        const bool extra = !also || also(w); // every window: `also` may keep a state
        const bool radial_held =
            !lateral_servo || !lateral_.holds_measured_stress() || std::abs(w.radial / stress - 1.0) < tol;
        const bool bottom_held = !both || std::abs(w.bottom / stress - 1.0) < tol;
        const bool top_still = both || w.platen_speed < max_rate * height();
        return std::abs(w.axial / stress - 1.0) < tol && bottom_held && radial_held &&
               w.unbalanced < settings_.unbalanced && w.creep_rate < max_rate && top_still && extra;
      },
      last);
}

void Stages::begin_loading() {
  h0_ = height();
  travel_ = 0.0;
  start_speed_ = -sys_.wall(top_).velocity().z();
  turns_.clear();
  loading_ = true;
}

void Stages::drive(Stage stage, double speed, bool last) {
  sys_.wall(top_).set_velocity(common::Vec3(0, 0, -speed));
  step(stage, false, last);
  travel_ = travel_after(speed);
}

void Stages::servo_confinement(double stress) {
  dem::StressServo servo = settings_.servo;
  servo.target_stress = stress;
  sys_.wall(top_).set_servo(lateral_.platen_area(), servo);
  sys_.wall(bottom_).set_velocity(common::Vec3::Zero());
  lateral_.hold(stress);
}

void Stages::confine(Stage stage, double stress) {
  sys_.wall(top_).set_servo_target(stress);
  lateral_.set_stress(stress);
  step(stage, false);
}

void Stages::end_segment(const std::string &target) {
  turns_.push_back(
      TurningPoint{segment(), sys_.time(), 1.0 - height() / h0_, mean_axial_, mean_radial_, target});
}

} // namespace triaxial
