#include "dem/boundaries/plane_wall.h"

#include "dem/common_names.h"

#include <algorithm>
#include <cmath>

namespace dem {

PlaneWall::PlaneWall(const Vec3 &point, const Vec3 &normal, int material)
    : point_(point), normal_(normal), point_at_build_(point), material_(material) {
  const double len = normal.norm();
  require(len > 0.0 && std::isfinite(len), "wall normal length", len, "> 0 and finite");
  normal_ /= len;
  require(material >= 0, "wall material id", material, ">= 0");
}

PlaneWall PlaneWall::fixed(const Vec3 &point, const Vec3 &normal, int material) {
  return PlaneWall(point, normal, material);
}

PlaneWall PlaneWall::moving(const Vec3 &point, const Vec3 &normal, int material, const Vec3 &velocity) {
  PlaneWall w(point, normal, material);
  w.set_velocity(velocity);
  return w;
}

PlaneWall PlaneWall::servo(const Vec3 &point, const Vec3 &normal, int material, double area,
                           const StressServo &control) {
  PlaneWall w(point, normal, material);
  w.set_servo(area, control);
  return w;
}

void PlaneWall::set_velocity(const Vec3 &v) {
  require(v.allFinite(), "wall velocity", v.norm(), "finite");
  velocity_ = v;
  motion_ = v.isZero(0.0) ? Motion::fixed : Motion::velocity;
}

void PlaneWall::set_area(double area) {
  require(area > 0.0 && std::isfinite(area), "wall area (m^2)", area, "> 0");
  area_ = area;
}

void PlaneWall::set_servo(double area, const StressServo &c) {
  set_area(area);
  c.validate("servo");
  servo_ = ServoController(c);
  motion_ = Motion::servo;
}

void PlaneWall::set_servo_target(double stress) {
  require(motion_ == Motion::servo, "servo target of a wall that is no servo (Pa)", stress, "a servo wall");
  servo_.set_target(stress);
}

double PlaneWall::normal_stress() const {
  require(area_ > 0.0, "wall area (m^2) for a stress", area_, "> 0");
  return -reaction_.force.dot(normal_) / area_;
}

void PlaneWall::advance(double dt) {
  if (motion_ == Motion::fixed)
    return;
  if (motion_ == Motion::servo) {
    velocity_ = servo_.speed(servo_.control().target_stress * area_, reaction_, dt) * normal_;
  }
  point_ += dt * velocity_;
}

} // namespace dem
