#include "dem/packing/packing_region.h"

#include "dem/common_names.h"
#include "dem/packing/uniform01.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace dem {

namespace {
void require_fits(double r, double inscribed) {
  require(r > 0.0 && r <= inscribed, "sphere radius (m)", r,
          "in (0, " + std::to_string(inscribed) + "], the inscribed radius of the region");
}
} // namespace

BoxRegion::BoxRegion(const Vec3 &lo, const Vec3 &hi) : lo_(lo), hi_(hi) {
  const char *axis[3] = {"x", "y", "z"};
  for (int d = 0; d < 3; ++d)
    require(std::isfinite(lo[d]) && std::isfinite(hi[d]) && hi[d] > lo[d],
            std::string("box extent along ") + axis[d] + " (m)", hi[d] - lo[d], "> 0 and finite");
}

double BoxRegion::volume() const { return (hi_ - lo_).prod(); }

double BoxRegion::inscribed_radius() const { return 0.5 * (hi_ - lo_).minCoeff(); }

Vec3 BoxRegion::random_centre(double r, std::mt19937_64 &rng) const {
  require_fits(r, inscribed_radius());
  Vec3 c;
  for (int d = 0; d < 3; ++d)
    c[d] = lo_[d] + r + uniform01(rng) * (hi_[d] - lo_[d] - 2.0 * r);
  return c;
}

Vec3 BoxRegion::project_inside(const Vec3 &centre, double r) const {
  const Vec3 margin = Vec3::Constant(r);
  return centre.cwiseMax(lo_ + margin).cwiseMin(hi_ - margin);
}

double BoxRegion::gap(const Vec3 &centre, double r) const {
  return std::min((centre - lo_).minCoeff(), (hi_ - centre).minCoeff()) - r;
}

CylinderRegion::CylinderRegion(double radius, double z0, double height)
    : radius_(radius), z0_(z0), height_(height) {
  require(radius > 0.0 && std::isfinite(radius), "cylinder radius (m)", radius, "> 0 and finite");
  require(std::isfinite(z0), "cylinder base z0 (m)", z0, "finite");
  require(height > 0.0 && std::isfinite(height), "cylinder height (m)", height, "> 0 and finite");
}

double CylinderRegion::volume() const { return M_PI * radius_ * radius_ * height_; }

double CylinderRegion::inscribed_radius() const { return std::min(radius_, 0.5 * height_); }

Vec3 CylinderRegion::random_centre(double r, std::mt19937_64 &rng) const {
  require_fits(r, inscribed_radius());
  // Uniform over the disc of radius R - r: the radial coordinate has density ~ rho, so
  // rho = (R - r) sqrt(u).
  const double rho = (radius_ - r) * std::sqrt(uniform01(rng));
  const double phi = 2.0 * M_PI * uniform01(rng);
  const double z = z0_ + r + uniform01(rng) * (height_ - 2.0 * r);
  return {rho * std::cos(phi), rho * std::sin(phi), z};
}

Vec3 CylinderRegion::project_inside(const Vec3 &centre, double r) const {
  Vec3 c = centre;
  const double rho = std::hypot(c.x(), c.y()), limit = radius_ - r;
  if (rho > limit) {
    c.x() *= limit / rho;
    c.y() *= limit / rho;
  }
  c.z() = std::clamp(c.z(), z0_ + r, z0_ + height_ - r);
  return c;
}

double CylinderRegion::gap(const Vec3 &centre, double r) const {
  const double rho = std::hypot(centre.x(), centre.y());
  return std::min({radius_ - rho, centre.z() - z0_, z0_ + height_ - centre.z()}) - r;
}

} // namespace dem
