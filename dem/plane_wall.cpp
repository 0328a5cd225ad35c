#include "plane_wall.h"

#include "error.h"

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

void StressServo::validate(const std::string &who) const {
  require(target_stress > 0.0, who + " target stress (Pa)", target_stress, "> 0");
  require(gain > 0.0 && gain <= 1.0, who + " gain (fraction of the force error per step)", gain, "in (0, 1]");
  require(max_speed > 0.0, who + " maximum speed (m/s)", max_speed, "> 0");
}

double StressServo::speed(double force_error, double stiffness, double dt) const {
  const double v = stiffness > 0.0 ? gain * force_error / (stiffness * dt) : (force_error > 0.0 ? max_speed : -max_speed);
  return std::clamp(v, -max_speed, max_speed);
}

void PlaneWall::set_servo(double area, const StressServo &c) {
  set_area(area);
  c.validate("servo");
  servo_ = c;
  motion_ = Motion::servo;
}

double PlaneWall::normal_stress() const {
  require(area_ > 0.0, "wall area (m^2) for a stress", area_, "> 0");
  return -force_.dot(normal_) / area_;
}

void PlaneWall::advance(double dt) {
  if (motion_ == Motion::fixed)
    return;
  if (motion_ == Motion::servo) {
    velocity_ = servo_.speed(servo_.target_stress * area_ - feedback_.force, feedback_.stiffness, dt) * normal_;
  }
  point_ += dt * velocity_;
}

} // namespace dem
