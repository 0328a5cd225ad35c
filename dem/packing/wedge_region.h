#pragma once
// The periodic wedge 0 <= phi <= theta = 360/n degrees of the vertical cylinder of radius R
// about the z axis, z in [z0, z0 + H], as a PackingRegion: the lateral wall and the two ends
// are boundaries, the two radial planes are periodic (PeriodicWedge), so a sphere near one of
// them meets the rotated images of the spheres near the other, and a sphere near the axis the
// images of several copies.  n = 1 is the full cylinder (no images).
#include "dem/packing/packing_region.h"
#include "dem/periodic/periodic_wedge.h"

namespace dem {

class WedgeRegion final : public PackingRegion {
public:
  WedgeRegion(double radius, double z0, double height, int sectors);

  double volume() const override; ///< theta/2 R^2 H
  /// min(R, H/2): a sphere may straddle the periodic planes, never the walls.
  double inscribed_radius() const override;
  Vec3 lower_corner() const override;
  Vec3 upper_corner() const override;
  Vec3 random_centre(double r, std::mt19937_64 &rng) const override;
  /// Turns the centre into the wedge, then onto the cylinder of radius R - r and z range.
  Vec3 project_inside(const Vec3 &centre, double r) const override;
  double gap(const Vec3 &centre, double r) const override;
  void periodic_images(const Vec3 &centre, double reach, std::vector<PeriodicImage> &images) const override;

  const PeriodicWedge &wedge() const { return wedge_; }

private:
  double radius_, z0_, height_;
  CylinderRegion cylinder_; // the walls: radius, ends (validates R, z0, H)
  PeriodicWedge wedge_;
};

} // namespace dem
