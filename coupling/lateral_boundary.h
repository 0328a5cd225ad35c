#pragma once
// What confines a triaxial specimen laterally, as the test stages (triaxial_stages.h) see it:
// the rigid cylinder of the DEM-only test (RigidCylinder) now, the membrane next; the box
// example's two side walls too.  Stresses compression positive.
namespace coupling {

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
  /// From now on its radial stress is held at `stress` (Pa) (a stress servo).
  virtual void hold(double stress) = 0;
  /// From now on it keeps its shape (a mould).
  virtual void fix() = 0;
  /// Before each step (TriaxialStages::step): bring what follows the specimen's shape up to
  /// date (e.g. the areas over which side walls report their stresses).
  virtual void update() {}
};

} // namespace coupling
