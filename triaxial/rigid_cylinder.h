#pragma once
// The rigid lateral cylinder of a DEM-only wedge specimen (dem::CylinderWall) as a
// LateralBoundary: rho = R about z between the platens, fixed or a radial stress servo.
#include "lateral_boundary.h"

#include "dem/system/dem_system.h"

namespace triaxial {

class RigidCylinder : public LateralBoundary {
public:
  /// The cylinder wall of `sys`; `servo` gives the gain, speed limit and averaging of hold().
  RigidCylinder(dem::DemSystem &sys, const dem::StressServo &servo) : sys_(sys), servo_(servo) {}
  double radial_stress() const override { return sys_.radial_stress(); }
  double platen_area() const override; ///< theta/2 R^2
  double volume() const override { return platen_area() * sys_.specimen_height(); }
  void hold(double stress) override;
  void set_stress(double stress) override { sys_.cylinder_wall().set_servo_target(stress); }
  void fix() override { sys_.cylinder_wall().set_fixed(); }

private:
  dem::DemSystem &sys_;
  dem::StressServo servo_;
};

} // namespace triaxial
