#include "dem/boundaries/cylinder_wall.h"

#include "dem/common_names.h"

#include <algorithm>
#include <cmath>

namespace dem {

CylinderWall::CylinderWall(double radius, int material)
    : radius_(radius), radius_at_build_(radius), material_(material) {
  require(radius > 0.0 && std::isfinite(radius), "cylinder wall radius R (m)", radius, "> 0 and finite");
  require(material >= 0, "cylinder wall material id", material, ">= 0");
}

CylinderWall CylinderWall::fixed(double radius, int material) { return CylinderWall(radius, material); }

CylinderWall CylinderWall::servo(double radius, int material, const StressServo &c) {
  CylinderWall w(radius, material);
  w.set_servo(c);
  return w;
}

void CylinderWall::set_servo(const StressServo &c) {
  c.validate("cylinder servo");
  servo_ = ServoController(c);
  motion_ = Motion::servo;
}

void CylinderWall::set_servo_target(double stress) {
  require(motion_ == Motion::servo, "servo target of a cylinder that is no servo (Pa)", stress, "a servo wall");
  servo_.set_target(stress);
}

double CylinderWall::radial_stress(double wedge_angle, double height) const {
  require(height > 0.0, "specimen height for the radial stress (m)", height, "> 0");
  return reaction_.normal_force / (wedge_angle * radius_ * height);
}

void CylinderWall::advance(double dt, double wedge_angle, double height) {
  if (motion_ == Motion::fixed)
    return;
  // Too little stress: the wall moves in (dR/dt < 0) to compress the specimen.
  require(height > 0.0, "specimen height for the radial stress (m)", height, "> 0");
  const double target = servo_.control().target_stress * wedge_angle * radius_ * height;
  speed_ = -servo_.speed(target, reaction_, dt);
  radius_ += dt * speed_;
}

} // namespace dem
