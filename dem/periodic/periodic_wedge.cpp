#include "dem/periodic/periodic_wedge.h"

#include "dem/common_names.h"

#include <algorithm>
#include <cmath>

namespace dem {

PeriodicWedge::PeriodicWedge(int sectors) : n_(sectors) {
  require(sectors >= 1, "wedge sectors n (wedge angle 360/n degrees)", sectors, ">= 1");
  angle_ = 2.0 * M_PI / n_;
  rotations_.resize(n_);
  for (int k = 0; k < n_; ++k) {
    const double c = std::cos(k * angle_), s = std::sin(k * angle_);
    rotations_[k] << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  }
}

int PeriodicWedge::turn_into(const Vec3 &x) const {
  if (n_ == 1 || (x.x() == 0.0 && x.y() == 0.0))
    return 0;
  double phi = std::atan2(x.y(), x.x());
  if (phi < 0.0)
    phi += 2.0 * M_PI;
  // The sector a point lies in is floor(phi / theta); turning it back by that many sectors
  // brings it to [0, theta).  The clamp guards phi = 2 pi - tiny, which rounds to sector n.
  const int sector = std::min(static_cast<int>(std::floor(phi / angle_)), n_ - 1);
  return wrap_turn(-sector);
}

double PeriodicWedge::sector_distance(const Vec3 &p) const {
  if (n_ == 1)
    return 0.0;
  // theta <= pi for n >= 2, so the sector is the intersection of two half planes: left of the
  // x axis ray (y >= 0) and right of the ray at theta (x sin theta - y cos theta >= 0).
  const double s = std::sin(angle_), c = std::cos(angle_);
  const double above_first = p.y(), below_second = p.x() * s - p.y() * c;
  if (above_first >= 0.0 && below_second >= 0.0)
    return 0.0;
  const double rho = std::hypot(p.x(), p.y());
  // Distance to a ray from the origin: the perpendicular distance where the foot lies on the
  // ray (projection >= 0), the distance to the origin otherwise.
  const double to_first = p.x() >= 0.0 ? std::abs(above_first) : rho;
  const double to_second = p.x() * c + p.y() * s >= 0.0 ? std::abs(below_second) : rho;
  return std::min(to_first, to_second);
}

void PeriodicWedge::image_turns(const Vec3 &x, double reach, std::vector<int> &turns) const {
  for (int k = 1; k < n_; ++k)
    if (sector_distance(rotations_[k] * x) < reach)
      turns.push_back(k);
}

Mat3 PeriodicWedge::cylinder_average(const Mat3 &s) const {
  Mat3 sum = Mat3::Zero();
  for (const Mat3 &R : rotations_)
    sum += R * s * R.transpose();
  return sum / static_cast<double>(n_);
}

} // namespace dem
