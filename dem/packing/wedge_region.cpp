#include "dem/packing/wedge_region.h"

#include "dem/common_names.h"
#include "dem/packing/uniform01.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace dem {

WedgeRegion::WedgeRegion(double radius, double z0, double height, int sectors)
    : radius_(radius), z0_(z0), height_(height), cylinder_(radius, z0, height), wedge_(sectors) {}

double WedgeRegion::volume() const { return 0.5 * wedge_.angle() * radius_ * radius_ * height_; }

double WedgeRegion::inscribed_radius() const { return std::min(radius_, 0.5 * height_); }

Vec3 WedgeRegion::lower_corner() const {
  // The sector spans phi in [0, theta]: it reaches x < 0 beyond 90 degrees, y < 0 only for n = 1.
  const double t = wedge_.angle();
  const double x_lo = t >= M_PI ? -radius_ : std::min(0.0, radius_ * std::cos(t));
  return {x_lo, wedge_.periodic() ? 0.0 : -radius_, z0_};
}

Vec3 WedgeRegion::upper_corner() const {
  const double t = wedge_.angle();
  return {radius_, t >= 0.5 * M_PI ? radius_ : radius_ * std::sin(t), z0_ + height_};
}

Vec3 WedgeRegion::random_centre(double r, std::mt19937_64 &rng) const {
  require(r > 0.0 && r <= inscribed_radius(), "sphere radius (m)", r,
          "in (0, " + std::to_string(inscribed_radius()) + "], the inscribed radius of the wedge");
  // Uniform over the sector of radius R - r: the radial coordinate has density ~ rho.
  const double rho = (radius_ - r) * std::sqrt(uniform01(rng));
  const double phi = wedge_.angle() * uniform01(rng);
  const double z = z0_ + r + uniform01(rng) * (height_ - 2.0 * r);
  return {rho * std::cos(phi), rho * std::sin(phi), z};
}

Vec3 WedgeRegion::project_inside(const Vec3 &centre, double r) const {
  return cylinder_.project_inside(wedge_.rotation(wedge_.turn_into(centre)) * centre, r);
}

double WedgeRegion::gap(const Vec3 &centre, double r) const { return cylinder_.gap(centre, r); }

void WedgeRegion::periodic_images(const Vec3 &centre, double reach, std::vector<PeriodicImage> &images) const {
  std::vector<int> turns;
  wedge_.image_turns(centre, reach, turns);
  for (int k : turns) {
    PeriodicImage image;
    image.rotation = wedge_.rotation(k);
    images.push_back(image);
  }
}

} // namespace dem
