#pragma once
// The rotational periodic wedge 0 <= phi <= theta about the z axis, theta = 2 pi / n for an
// integer n >= 1 (n = 1: the full cylinder, no periodicity).  The x axis lies on the first
// boundary, the second is inclined at theta.  Copy k of the domain is the wedge turned by
// R^k = R_z(k theta); a particle near the axis or a boundary can touch several copies of a
// neighbour, and of itself.
#include "dem/common_names.h"

#include <vector>

namespace dem {

class PeriodicWedge {
public:
  /// n = sectors >= 1 copies make the full cylinder.
  explicit PeriodicWedge(int sectors = 1);

  int sectors() const { return n_; }
  bool periodic() const { return n_ > 1; }
  double angle() const { return angle_; } ///< theta = 2 pi / n (rad)

  /// R^k = R_z(k theta), for any integer k (taken modulo n).  Each is set from cos(k theta),
  /// sin(k theta) directly, not as a power, so that R^k R^(n-k) = I to round-off.
  const Mat3 &rotation(int k) const { return rotations_[wrap_turn(k)]; }
  /// k modulo n in [0, n).
  int wrap_turn(int k) const { return ((k % n_) + n_) % n_; }

  /// The turn m in [0, n) that brings x into the wedge: R^m x has phi in [0, theta).  0 on the
  /// axis and for n = 1.
  int turn_into(const Vec3 &x) const;
  /// Distance (m) from the projection of x on the xy plane to the sector 0 <= phi <= theta;
  /// 0 inside.
  double sector_distance(const Vec3 &x) const;
  /// The average over the full cylinder of a tensor known in the wedge:
  /// (1/n) sum_k R^k S (R^k)^T.  For n >= 3 it is transversely isotropic about z.
  Mat3 cylinder_average(const Mat3 &s) const;
  /// Appends the turns k in [1, n) whose image R^k x lies closer than reach (m) to the sector.
  void image_turns(const Vec3 &x, double reach, std::vector<int> &turns) const;

private:
  int n_;
  double angle_;
  std::vector<Mat3> rotations_;
};

} // namespace dem
