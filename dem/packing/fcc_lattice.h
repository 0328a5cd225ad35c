#pragma once
// Face-centred cubic lattice of equal spheres of radius r touching along the face diagonals:
// cube edge a = 2 sqrt(2) r, four spheres per cube at (0,0,0), (0,a/2,a/2), (a/2,0,a/2),
// (a/2,a/2,0), twelve neighbours at 2 r, solid fraction pi/(3 sqrt 2) = 0.7405 (the densest
// packing of equal spheres).  The lattice can be rotated about z: at pi/4 the cube axis stays
// vertical and the face diagonals of the vertical faces lie along x and y.
#include "dem/common_names.h"

#include <cmath>
#include <vector>

namespace dem {

class FccLattice {
public:
  /// radius r (m) > 0; rotation_z (rad) about the z axis; spacing_factor in [0.9, 1.1] scales
  /// the lattice (neighbour distance 2 r spacing_factor): > 1 leaves a gap between neighbours,
  /// < 1 compresses them into overlap.
  explicit FccLattice(double radius, double rotation_z = 0.0, double spacing_factor = 1.0);

  double cube_edge() const { return edge_; }                    ///< a = 2 sqrt(2) r spacing_factor (m)
  double neighbour_distance() const { return edge_ / M_SQRT2; } ///< 2 r spacing_factor (m)

  /// Centres of the lattice spheres lying fully inside the box [lo, hi] (within a rounding
  /// allowance of 1e-9 r), the lattice placed so that one site is at `anchor` (m).
  std::vector<Vec3> fill_box(const Vec3 &lo, const Vec3 &hi, const Vec3 &anchor) const;
  /// As above with a site at lo + (r, r, r): an unrotated lattice then touches the lower faces.
  std::vector<Vec3> fill_box(const Vec3 &lo, const Vec3 &hi) const;

private:
  double radius_, edge_;
  Mat3 rotation_;
};

} // namespace dem
