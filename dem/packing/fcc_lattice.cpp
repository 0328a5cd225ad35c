#include "dem/packing/fcc_lattice.h"

#include "dem/common_names.h"

#include <Eigen/Geometry>

#include <cmath>

namespace dem {

FccLattice::FccLattice(double radius, double rotation_z, double spacing_factor)
    : radius_(radius), edge_(2.0 * M_SQRT2 * radius * spacing_factor),
      rotation_(Eigen::AngleAxisd(rotation_z, Vec3::UnitZ()).toRotationMatrix()) {
  require(radius > 0.0 && std::isfinite(radius), "FCC sphere radius (m)", radius, "> 0 and finite");
  require(std::isfinite(rotation_z), "FCC rotation about z (rad)", rotation_z, "finite");
  require(spacing_factor >= 0.9 && spacing_factor <= 1.1, "FCC spacing factor", spacing_factor,
          "in [0.9, 1.1] (neighbour distance / 2r)");
}

std::vector<Vec3> FccLattice::fill_box(const Vec3 &lo, const Vec3 &hi) const {
  return fill_box(lo, hi, lo + Vec3::Constant(radius_));
}

std::vector<Vec3> FccLattice::fill_box(const Vec3 &lo, const Vec3 &hi, const Vec3 &anchor) const {
  for (int d = 0; d < 3; ++d)
    require(std::isfinite(lo[d]) && std::isfinite(hi[d]) && hi[d] > lo[d], "FCC box extent (m)",
            hi[d] - lo[d], "> 0 and finite along every axis");
  require(anchor.allFinite(), "FCC anchor (m)", anchor.norm(), "finite");
  // Range of cube indices covering the box: the box corners in lattice coordinates, in edges.
  Vec3 cmin = Vec3::Constant(INFINITY), cmax = Vec3::Constant(-INFINITY);
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 p(corner & 1 ? hi.x() : lo.x(), corner & 2 ? hi.y() : lo.y(), corner & 4 ? hi.z() : lo.z());
    const Vec3 u = rotation_.transpose() * (p - anchor) / edge_;
    cmin = cmin.cwiseMin(u);
    cmax = cmax.cwiseMax(u);
  }
  const Eigen::Vector3i first = (cmin.array().floor() - 1).cast<int>(),
                        last = (cmax.array().ceil() + 1).cast<int>();
  const Vec3 basis[4] = {{0.0, 0.0, 0.0}, {0.0, 0.5, 0.5}, {0.5, 0.0, 0.5}, {0.5, 0.5, 0.0}};
  // Sites exactly tangent to a face must not be lost to rounding of the rotation.
  const Vec3 inner_lo = lo + Vec3::Constant(radius_ * (1.0 - 1e-9));
  const Vec3 inner_hi = hi - Vec3::Constant(radius_ * (1.0 - 1e-9));
  std::vector<Vec3> centres;
  for (int k = first.z(); k <= last.z(); ++k)
    for (int j = first.y(); j <= last.y(); ++j)
      for (int i = first.x(); i <= last.x(); ++i)
        for (const Vec3 &b : basis) {
          const Vec3 c = anchor + rotation_ * ((Vec3(double(i), double(j), double(k)) + b) * edge_);
          if ((c.array() >= inner_lo.array()).all() && (c.array() <= inner_hi.array()).all())
            centres.push_back(c);
        }
  return centres;
}

} // namespace dem
