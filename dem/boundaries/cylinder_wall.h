#pragma once
// The rigid lateral wall of a DEM-only triaxial specimen: the inside of the vertical cylinder
// rho = R about the z axis, fixed or a radial stress servo (R moves to bring the radial stress
// to a target).  Frictional or frictionless through the pair properties of its material.
//
// A sphere touches it when rho + r > R; the normal points inwards, -rho_hat, and the overlap is
// delta = rho + r - R.  The contact is treated as flat (R* = r): the wall's curvature 1/R
// would give 1/R* = 1/r - 1/R, an error of r/R in R* (1/R* of a concave surface), i.e. below
// 1/20 for a specimen 20 radii wide; all other contacts use the same law (ContactLaw::force).
#include "dem/boundaries/plane_wall.h"
#include "dem/common_names.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace dem {

class CylinderWall {
public:
  enum class Motion { fixed, servo };

  static CylinderWall fixed(double radius, int material);
  /// The servo moves the wall radially at dR/dt = -ServoController::speed(target radial
  /// force, radial force, its elastic part and stiffness, dt).
  static CylinderWall servo(double radius, int material, const StressServo &control);

  /// Switches between stages: the servo from now on, or fixed at the current radius.
  void set_servo(const StressServo &control);
  void set_fixed() { motion_ = Motion::fixed, speed_ = 0.0; }
  /// A servo's new target stress (Pa), its state kept (ServoController::set_target).
  void set_servo_target(double stress);

  double radius() const { return radius_; }
  int material() const { return material_; }
  Motion motion() const { return motion_; }
  double radial_speed() const { return speed_; } ///< dR/dt (m/s)

  /// Sum over the contacts of the outward radial force on the wall (N), last evaluation.
  double radial_force() const { return reaction_.normal_force; }
  const SurfaceReaction &reaction() const { return reaction_; }
  /// Radial stress over the lateral area of the wedge of angle theta (rad) and height H (m):
  /// sigma_r = F_r / (theta R H) (Pa).
  double radial_stress(double wedge_angle, double height) const;
  /// Moves the wall over one step; a servo first sets its speed from the stress of the last
  /// force evaluation over the wedge of angle theta and height H.
  void advance(double dt, double wedge_angle, double height);
  double displacement_since_build() const { return std::abs(radius_ - radius_at_build_); }

  // The surface (surface.h).
  /// Distance from the sphere (centre x, radius r) to the wall (m), < 0 in contact.
  double gap(const Vec3 &x, double r) const { return radius_ - std::hypot(x.x(), x.y()) - r; }
  /// The normal -rho_hat and the surface velocity -dR/dt n are formed only in contact.
  SurfaceContact contact(const Vec3 &x, double r) const {
    const double rho = std::hypot(x.x(), x.y());
    SurfaceContact c;
    c.overlap = rho + r - radius_;
    if (c.overlap > 0.0) {
      c.normal = Vec3(-x.x() / rho, -x.y() / rho, 0.0);
      c.velocity = -speed_ * c.normal;
    }
    return c;
  }
  void set_reaction(const SurfaceReaction &r) { reaction_ = r; }
  // Candidate particles (gap < skin at the last build) and their tangential histories;
  // maintained by DemSystem.
  std::vector<std::uint32_t> candidates;
  std::vector<Vec3> history;
  void mark_built() { radius_at_build_ = radius_; }

private:
  CylinderWall(double radius, int material);
  double radius_, radius_at_build_;
  int material_;
  Motion motion_ = Motion::fixed;
  ServoController servo_;
  double speed_ = 0.0;
  SurfaceReaction reaction_;
};

} // namespace dem
