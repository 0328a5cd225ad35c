#pragma once
// A rigid, infinite planar wall (a platen or a side of a box) with friction, one of the
// surfaces particles touch (surface.h).  It is fixed, moves at a prescribed velocity, or is a
// stress servo that moves along its normal to bring the normal stress it carries to a target.
// The force the particles exert on it is recorded.
#include "dem/boundaries/stress_servo.h"
#include "dem/common_names.h"

#include <cstdint>
#include <string>
#include <vector>

namespace dem {

class PlaneWall {
public:
  enum class Motion { fixed, velocity, servo };

  /// `normal` points into the particles' side; it is normalised here.
  static PlaneWall fixed(const Vec3 &point, const Vec3 &normal, int material);
  static PlaneWall moving(const Vec3 &point, const Vec3 &normal, int material, const Vec3 &velocity);
  /// A servo wall needs the area (m^2) over which its force is a stress.
  static PlaneWall servo(const Vec3 &point, const Vec3 &normal, int material, double area,
                         const StressServo &control);

  const Vec3 &point() const { return point_; }
  const Vec3 &normal() const { return normal_; }
  const Vec3 &velocity() const { return velocity_; }
  int material() const { return material_; }
  Motion motion() const { return motion_; }
  double area() const { return area_; }
  void set_velocity(const Vec3 &v);
  /// The area (m^2) over which the wall's force is reported as a stress.
  void set_area(double area);
  void set_servo(double area, const StressServo &control);
  /// A servo's new target stress (Pa), its state kept (ServoController::set_target).
  void set_servo_target(double stress);

  /// Force exerted on the wall by the particles in the last force evaluation (N).
  const Vec3 &force() const { return reaction_.force; }
  /// The reaction of the wall's contacts in the last force evaluation.
  const SurfaceReaction &reaction() const { return reaction_; }
  /// Compressive normal stress -F.n / area (Pa); requires an area.
  double normal_stress() const;
  /// Distance the wall has moved since the last neighbour build (m).
  double displacement_since_build() const { return (point_ - point_at_build_).norm(); }

  /// Moves the wall over one step; a servo first sets its normal speed from the last recorded
  /// force and contact stiffness (ServoController::speed).
  void advance(double dt);

  // The surface (surface.h).
  /// Distance from the sphere (centre x, radius r) to the plane (m), < 0 in contact.
  double gap(const Vec3 &x, double r) const { return (x - point_).dot(normal_) - r; }
  SurfaceContact contact(const Vec3 &x, double r) const { return {normal_, -gap(x, r), velocity_, 0}; }
  void set_reaction(const SurfaceReaction &r) { reaction_ = r; }
  // Candidate particles (gap < skin at the last build) and the tangential force history of
  // their contact; maintained by DemSystem.
  std::vector<std::uint32_t> candidates;
  std::vector<Vec3> history;
  void mark_built() { point_at_build_ = point_; }

private:
  PlaneWall(const Vec3 &point, const Vec3 &normal, int material);
  Vec3 point_, normal_, velocity_ = Vec3::Zero(), point_at_build_;
  int material_ = 0;
  Motion motion_ = Motion::fixed;
  double area_ = 0.0;
  SurfaceReaction reaction_;
  ServoController servo_;
};

} // namespace dem
