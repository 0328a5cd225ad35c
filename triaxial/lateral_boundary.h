#pragma once
// What confines a triaxial specimen laterally, as the test stages (triaxial_stages.h) see it:
// the rigid cylinder of the DEM-only test (RigidCylinder), the membrane (MembraneBoundary); the
// box example's two side walls too.  Stresses compression positive.
#include <limits>

namespace triaxial {

/// Where the lateral stress is measured: the specimen between the heights z_low and z_high (m),
/// of `volume` (m^3, voids included).  The whole specimen by default.
struct MeasuredBand {
  double z_low = -std::numeric_limits<double>::infinity(), z_high = std::numeric_limits<double>::infinity();
  double volume = 0.0;
};

class LateralBoundary {
public:
  virtual ~LateralBoundary() = default;
  /// The radial (lateral) stress on it from its contact forces, over its current area (Pa),
  /// of the last force evaluation.
  virtual double radial_stress() const = 0;
  /// The specimen's current cross-section (m^2): the area of the platens it carries.
  virtual double platen_area() const = 0;
  /// The volume it encloses between the platens (m^3).
  virtual double volume() const = 0;
  /// The part of the specimen radial_stress() is measured on (the whole specimen unless told).
  virtual MeasuredBand measured_band() const {
    MeasuredBand b;
    b.volume = volume();
    return b;
  }
  /// From now on its radial stress is held at `stress` (Pa) (a stress servo).
  virtual void hold(double stress) = 0;
  /// While held: the stress held moves to `stress` (Pa), called each step of a pressure ramp,
  /// so that the controller's state is kept (no restart transient) and no extra work is done.
  virtual void set_stress(double stress) { hold(stress); }
  /// Whether radial_stress() is what hold() controls, so that a consolidation waits for it to
  /// reach the stress held (a servo wall); false where the stress is applied exactly and the
  /// contacts' figure is a measurement (the membrane: the vacuum is the confinement, and how far
  /// the contacts' pressure lies from it is the membrane's own share and its discretisation,
  /// which no waiting changes).
  virtual bool holds_measured_stress() const { return true; }
  /// From now on it keeps its shape (a mould).
  virtual void fix() = 0;
  /// Before each step (Stages::step): bring what follows the specimen's shape up to
  /// date (e.g. the areas over which side walls report their stresses).
  virtual void update() {}
};

} // namespace triaxial
