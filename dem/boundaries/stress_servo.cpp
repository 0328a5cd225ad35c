#include "dem/boundaries/stress_servo.h"

#include "dem/common_names.h"

#include <algorithm>

namespace dem {

void StressServo::validate(const std::string &who) const {
  require(target_stress > 0.0, who + " target stress (Pa)", target_stress, "> 0");
  require(gain > 0.0 && gain <= 1.0, who + " gain (fraction of the force error per step)", gain, "in (0, 1]");
  require(max_speed > 0.0, who + " maximum speed (m/s)", max_speed, "> 0");
  require(averaging_steps == 0.0 || averaging_steps >= 1.0, who + " averaging steps", averaging_steps,
          "0 (hold the elastic force) or >= 1");
}

void ServoController::set_target(double stress) {
  require(stress > 0.0, "servo target stress (Pa)", stress, "> 0");
  control_.target_stress = stress;
}

double ServoController::speed(double target_force, const SurfaceReaction &reaction, double dt) {
  const double k = reaction.stiffness;
  if (control_.averaging_steps > 0.0 && k > 0.0)
    integral_ = std::clamp(integral_ + (target_force - reaction.normal_force) / control_.averaging_steps,
                           -0.5 * target_force, 0.5 * target_force);
  const double error = target_force + integral_ - reaction.elastic_force, vmax = control_.max_speed;
  const double v = k > 0.0 ? control_.gain * error / (k * dt) : (error > 0.0 ? vmax : -vmax);
  return std::clamp(v, -vmax, vmax);
}

} // namespace dem
