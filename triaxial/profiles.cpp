#include "triaxial/profiles.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace triaxial {

namespace {

// The volume (m^3) of a sphere of radius r centred at height zc below the plane z: a cap,
// pi h^2 (3 r - h) / 3 with h = z - (zc - r) clamped to [0, 2 r].
double cap_volume(double zc, double r, double z) {
  const double h = std::clamp(z - (zc - r), 0.0, 2.0 * r);
  return M_PI * h * h * (3.0 * r - h) / 3.0;
}

// The area of the disc of radius a centred at distance d from the axis within radius R (two
// circles' intersection).
double disc_within(double a, double d, double R) {
  if (d >= a + R)
    return 0.0;
  if (d <= std::abs(R - a))
    return M_PI * std::pow(std::min(a, R), 2);
  const double alpha = std::acos(std::clamp((d * d + a * a - R * R) / (2.0 * d * a), -1.0, 1.0));
  const double beta = std::acos(std::clamp((d * d + R * R - a * a) / (2.0 * d * R), -1.0, 1.0));
  const double k = (-d + a + R) * (d + a - R) * (d - a + R) * (d + a + R);
  return a * a * alpha + R * R * beta - 0.5 * std::sqrt(std::max(0.0, k));
}

// The volume (m^3) of a sphere of radius r centred at distance rho from the axis within radius
// R: its discs at heights t = r s integrated along s in [0, 1] (the discs at +t and -t are the
// same) by 8-point Gauss-Legendre on each side of the height where a disc's radius
// r sqrt(1 - s^2) reaches |R - rho|, the circle's touching it: the area is smooth on each.
double cylinder_part(double rho, double r, double R) {
  if (rho + r <= R)
    return 4.0 / 3.0 * M_PI * r * r * r;
  if (rho - r >= R)
    return 0.0;
  static constexpr double x[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                  -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                  0.7966664774136267,  0.9602898564975363};
  static constexpr double w[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066959258227,
                                  0.3626837833783620, 0.3626837833783620, 0.3137066959258227,
                                  0.2223810344533745, 0.1012285362903763};
  const double g = std::abs(R - rho) / r, touch = g < 1.0 ? std::sqrt(1.0 - g * g) : 1.0;
  double v = 0.0;
  for (const auto &[a, b] : {std::pair<double, double>{0.0, touch}, {touch, 1.0}})
    for (int k = 0; k < 8; ++k) {
      const double sk = 0.5 * (a + b) + 0.5 * (b - a) * x[k];
      v += 0.5 * (b - a) * w[k] * 2.0 * disc_within(r * std::sqrt(1.0 - sk * sk), rho, R);
    }
  return v * r;
}

// The bins' edges: `bins` equal ones over [a, b].
std::vector<double> edges(unsigned int bins, double a, double b) {
  std::vector<double> e(bins + 1);
  for (unsigned int k = 0; k <= bins; ++k)
    e[k] = a + (b - a) * k / bins;
  return e;
}

std::size_t bin_of(const std::vector<double> &e, double c) {
  const auto it = std::upper_bound(e.begin() + 1, e.end() - 1, c);
  return static_cast<std::size_t>(it - (e.begin() + 1));
}

// The profile over the bins `e` of the coordinate c(x) (z or the distance from the axis).
// `part(c, r, edge)`: the volume of a sphere of radius r at coordinate c below the edge.
template <class Coordinate, class Part>
Profile profile(const dem::DemSystem &sys, const std::vector<double> &e, const std::vector<double> &volume,
                Coordinate c, Part part) {
  const std::size_t n = e.size() - 1;
  Profile out;
  out.low.assign(e.begin(), e.end() - 1);
  out.high.assign(e.begin() + 1, e.end());
  out.volume = volume;
  std::vector<double> solid(n, 0.0), contacts(n, 0.0), rotation(n, 0.0), count(n, 0.0);
  std::vector<std::array<double, 3>> stress(n, {0.0, 0.0, 0.0});

  const dem::ParticleStore &p = sys.particles();
  // Each particle's particle contacts, an image's counted for its owner (by id).
  std::vector<std::size_t> row_of_id;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t id = static_cast<std::size_t>(p.id[i]);
    if (id >= row_of_id.size())
      row_of_id.resize(id + 1, 0);
    row_of_id[id] = i;
  }
  std::vector<unsigned int> touching(p.size(), 0);
  for (const dem::RecordedContact &rc : sys.recorded_contacts())
    if (!rc.wall) {
      ++touching[row_of_id[static_cast<std::size_t>(p.id[rc.i])]];
      ++touching[row_of_id[static_cast<std::size_t>(p.id[rc.j])]];
    }
  const std::vector<common::Mat3> moments = sys.particle_stress_moments();
  for (std::size_t i = 0; i < p.size(); ++i) {
    // The sphere's volume below (within) each inner edge it straddles; the outer bins reach to
    // infinity.
    const double r = p.r[i], ci = c(p.x[i]);
    double inside = 0.0; // below (within) the last edge passed
    for (std::size_t k = 1; k < n; ++k) {
      const double v = ci + r <= e[k]   ? 4.0 / 3.0 * M_PI * r * r * r
                       : ci - r >= e[k] ? 0.0
                                        : part(ci, r, e[k]);
      solid[k - 1] += v - inside;
      inside = v;
    }
    solid[n - 1] += 4.0 / 3.0 * M_PI * r * r * r - inside;
    const std::size_t b = bin_of(e, ci);
    count[b] += 1.0;
    contacts[b] += touching[i];
    rotation[b] += p.rotation[i].norm();
    const double rho = std::hypot(p.x[i].x(), p.x[i].y());
    const common::Vec3 er =
        rho > 0.0 ? common::Vec3(p.x[i].x() / rho, p.x[i].y() / rho, 0.0) : common::Vec3::UnitX();
    const common::Vec3 et(-er.y(), er.x(), 0.0);
    const common::Mat3 &M = moments[i];
    stress[b][0] += M(2, 2);
    stress[b][1] += er.dot(M * er);
    stress[b][2] += et.dot(M * et);
  }
  for (std::size_t b = 0; b < n; ++b) {
    const double V = volume[b], N = count[b];
    out.porosity.push_back(1.0 - solid[b] / V);
    out.coordination.push_back(N > 0.0 ? contacts[b] / N : std::nan(""));
    out.sigma_zz.push_back(stress[b][0] / V);
    out.sigma_rr.push_back(stress[b][1] / V);
    out.sigma_tt.push_back(stress[b][2] / V);
    out.q.push_back(out.sigma_zz.back() - 0.5 * (out.sigma_rr.back() + out.sigma_tt.back()));
    out.rotation.push_back(N > 0.0 ? rotation[b] / N : std::nan(""));
    out.particles.push_back(N);
  }
  return out;
}

} // namespace

double sphere_volume_below(double zc, double r, double z) { return cap_volume(zc, r, z); }
double sphere_volume_within(double rho, double r, double R) { return cylinder_part(rho, r, R); }

Profile height_profile(const dem::DemSystem &sys, double z_low, double z_high,
                       const std::vector<double> &area) {
  const std::vector<double> e = edges(static_cast<unsigned int>(area.size()), z_low, z_high);
  std::vector<double> volume(area.size());
  for (std::size_t k = 0; k < area.size(); ++k)
    volume[k] = area[k] * (e[k + 1] - e[k]);
  return profile(
      sys, e, volume, [](const common::Vec3 &x) { return x.z(); }, sphere_volume_below);
}

Profile radial_profile(const dem::DemSystem &sys, unsigned int bins, double R, double z_low, double z_high) {
  const dem::ParticleStore &p = sys.particles();
  double outer = R;
  for (std::size_t i = 0; i < p.size(); ++i)
    outer = std::max(outer, std::hypot(p.x[i].x(), p.x[i].y()) + p.r[i]);
  std::vector<double> e = edges(bins, 0.0, R);
  e.back() = outer;
  const double half_angle = 0.5 * sys.wedge().angle(), H = z_high - z_low;
  std::vector<double> volume(bins);
  for (unsigned int k = 0; k < bins; ++k) // the outermost bin's volume to R: the boundary's
    volume[k] = half_angle * (std::pow(k + 1 == bins ? R : e[k + 1], 2) - e[k] * e[k]) * H;
  return profile(
      sys, e, volume, [](const common::Vec3 &x) { return std::hypot(x.x(), x.y()); }, sphere_volume_within);
}

} // namespace triaxial
