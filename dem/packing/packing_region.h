#pragma once
// The regions a packing generator can fill, behind one small interface: what the generator
// needs to place spheres fully inside, keep them there while it relaxes overlaps, and measure
// how far a sphere protrudes.
//
// Periodic regions (the wedge 0 <= phi <= theta about z, with rotational periodicity) plug in
// through periodic_images(): the generator treats the images of a sphere near a periodic
// boundary as extra obstacles, and project_inside() maps a sphere that crossed a periodic
// boundary back into the fundamental domain.  The box and the cylinder have no images.
#include "dem/common_names.h"

#include <random>
#include <vector>

namespace dem {

/// A periodic copy of a sphere: image centre = rotation * centre + translation.
struct PeriodicImage {
  Mat3 rotation = Mat3::Identity();
  Vec3 translation = Vec3::Zero();
};

class PackingRegion {
public:
  virtual ~PackingRegion() = default;

  virtual double volume() const = 0; ///< m^3
  /// Radius of the largest sphere that fits inside (m).
  virtual double inscribed_radius() const = 0;
  /// Corners of an axis-aligned box containing the region (m).
  virtual Vec3 lower_corner() const = 0;
  virtual Vec3 upper_corner() const = 0;

  /// A centre uniformly distributed over the positions where a sphere of radius r (m) lies
  /// fully inside; r <= inscribed_radius().
  virtual Vec3 random_centre(double r, std::mt19937_64 &rng) const = 0;
  /// The nearest centre at which a sphere of radius r lies fully inside (the centre itself if it
  /// does); a periodic region also maps the centre into its fundamental domain.
  virtual Vec3 project_inside(const Vec3 &centre, double r) const = 0;
  /// Signed clearance (m) between a sphere and the nearest non-periodic boundary: > 0 inside,
  /// < 0 by the depth the sphere protrudes.
  virtual double gap(const Vec3 &centre, double r) const = 0;

  /// Appends the images of a centre that lie within `reach` (m) of the region.  Regions without
  /// periodic boundaries have none.
  virtual void periodic_images(const Vec3 & /*centre*/, double /*reach*/,
                               std::vector<PeriodicImage> & /*images*/) const {}
};

/// The axis-aligned box [lo, hi].
class BoxRegion final : public PackingRegion {
public:
  BoxRegion(const Vec3 &lo, const Vec3 &hi);

  double volume() const override;
  double inscribed_radius() const override;
  Vec3 lower_corner() const override { return lo_; }
  Vec3 upper_corner() const override { return hi_; }
  Vec3 random_centre(double r, std::mt19937_64 &rng) const override;
  Vec3 project_inside(const Vec3 &centre, double r) const override;
  double gap(const Vec3 &centre, double r) const override;

private:
  Vec3 lo_, hi_;
};

/// The vertical cylinder of radius R about the z axis through (0, 0), z in [z0, z0 + H].
class CylinderRegion final : public PackingRegion {
public:
  CylinderRegion(double radius, double z0, double height);

  double volume() const override; ///< pi R^2 H
  double inscribed_radius() const override;
  Vec3 lower_corner() const override { return {-radius_, -radius_, z0_}; }
  Vec3 upper_corner() const override { return {radius_, radius_, z0_ + height_}; }
  Vec3 random_centre(double r, std::mt19937_64 &rng) const override;
  Vec3 project_inside(const Vec3 &centre, double r) const override;
  double gap(const Vec3 &centre, double r) const override;

private:
  double radius_, z0_, height_;
};

} // namespace dem
