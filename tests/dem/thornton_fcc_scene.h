#pragma once
// Thornton's FCC array in a 90-degree wedge, the scene of two validation tests: confined by a
// rigid cylinder (dem/test_thornton_fcc.cpp) and by the membrane
// (coupling/test_thornton_membrane.cpp).  What they share: the lattice, the steel materials and
// the pre-compression to the isotropic state at sigma_3.
//
// Thornton (1979): a face-centred cubic array of equal spheres, cube axis vertical, compressed
// axially at constant lateral stress sigma_3, fails when its eight inclined contacts slide and
// its four horizontal ones open:  sigma_1 / sigma_3 = 2 (1 + mu) / (1 - mu)  (2.444, 3.000 and
// 3.714 for mu = 0.1, 0.2, 0.3).
//
// The specimen is the 90-degree wedge of the array (face diagonals along x and y, so that z is
// a 4-fold axis of the lattice through a site column; that column is left out, as a sphere on
// the axis would coincide with its own images), 8 layers high, between frictionless platens
// (the bottom one at z = 0).  The layers alternate between two types: sites at (2i, 2j) r
// (type A, the first layer) and at (2i + 1, 2j + 1) r (type B); their radii squared are
// 4 m r^2 and (4 m + 2) r^2.
#include "dem/packing/fcc_lattice.h"
#include "dem/system/dem_system.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace thornton {

constexpr double r = 2.5e-3;     // sphere radius (m)
constexpr double sigma3 = 100e3; // lateral stress (Pa)
constexpr int layers = 8;

/// Thornton's peak sigma_1 / sigma_3 for the inter-particle friction mu.
inline double theory(double mu) { return 2 * (1 + mu) / (1 - mu); }

/// The shear's peak of sigma_1 / sigma_3, the axial strain it came at, and the largest
/// departure of the samples' sigma_3 from its target up to then (a fraction).
struct Peak {
  double ratio = 0.0, strain = 0.0, sigma3_drift = 0.0;
};

/// One line: the peak against the theory.
inline void print_peak(const char *boundary, double mu, std::size_t spheres, const Peak &peak) {
  std::printf("%s, mu = %.1f: %zu spheres, peak sigma1/sigma3 = %.4f at axial strain %.2e, Thornton %.4f, error "
              "%+.2f%%; sigma_3 within %.2f%% of the target during shear\n",
              boundary, mu, spheres, peak.ratio, peak.strain, theory(mu), 100 * (peak.ratio / theory(mu) - 1),
              100 * peak.sigma3_drift);
}

/// The platens' (and the rigid cylinder's) stress servo at sigma_3.
inline dem::StressServo servo() {
  dem::StressServo s;
  s.target_stress = sigma3;
  s.gain = 0.05;
  s.max_speed = 0.05;
  return s;
}

/// Steel balls of friction mu on steel walls without friction, and the array pre-compressed.
struct FccScene {
  dem::Material steel{"steel", 7800.0, 210e9, 0.28};
  dem::MaterialTable mats;
  int ball = 0, wall = 0;
  double delta = 0.0;      ///< Hertz overlap of two spheres at sigma_3 (m)
  double delta_wall = 0.0; ///< of a sphere on a platen (m)
  double s = 1.0;          ///< lattice spacing factor 1 - delta / 2r
  double H = 0.0;          ///< the platens' distance (m)

  explicit FccScene(double mu) {
    ball = mats.add(steel);
    wall = mats.add(steel);
    dem::PairProperties balls, walls;
    balls.friction = mu;
    balls.restitution = walls.restitution = 0.5;
    walls.friction = 0.0;
    mats.set_pair(ball, ball, balls);
    mats.set_pair(ball, wall, walls);
    mats.set_pair(wall, wall, walls);

    // Pre-compression to the Hertz overlaps of the isotropic state at sigma_3: each contact of
    // the array carries f = sqrt(2) r^2 sigma_3 (Love-Weber with 6 contacts per sphere of volume
    // 4 sqrt(2) r^3), a sphere on a platen 4 r^2 sigma_3 (one square cell of the layer).
    const double E_star = steel.youngs_modulus / (2 * (1 - steel.poisson_ratio * steel.poisson_ratio));
    auto hertz_overlap = [&](double force, double R_eff) {
      return std::pow(force / (4.0 / 3.0 * E_star * std::sqrt(R_eff)), 2.0 / 3.0);
    };
    delta = hertz_overlap(M_SQRT2 * r * r * sigma3, 0.5 * r);
    delta_wall = hertz_overlap(4 * r * r * sigma3, r);
    s = 1.0 - delta / (2 * r);
    H = (layers - 1) * M_SQRT2 * r * s + 2 * (r - delta_wall);
  }

  /// Adds the sites of the array in the wedge whose spheres lie within the radius R0 (m) and
  /// between the platens; returns the largest distance of a centre from the axis (m).
  double add_array(dem::DemSystem &sys, double R0) const {
    const double theta = sys.wedge().angle();
    double rho_max = 0.0;
    for (const common::Vec3 &x : dem::FccLattice(r, M_PI / 4, s)
                                  .fill_box(common::Vec3(-R0, -R0, -r), common::Vec3(R0, R0, H + r),
                                            common::Vec3(0, 0, r - delta_wall))) {
      const double rho = std::hypot(x.x(), x.y()), phi = std::atan2(x.y(), x.x());
      if (rho > R0 - r || rho < 0.5 * r || x.z() < 0 || x.z() > H || phi < -1e-9 || phi > theta - 1e-9)
        continue;
      sys.add_particle(x, r, ball);
      rho_max = std::max(rho, rho_max);
    }
    return rho_max;
  }

  /// The bottom platen fixed at z = 0 and the top one at z = H, a servo at sigma_3 over `area`
  /// (m^2); returns their indices.
  std::pair<std::size_t, std::size_t> add_platens(dem::DemSystem &sys, double area) const {
    const std::size_t bottom = sys.add_wall(dem::PlaneWall::fixed(common::Vec3::Zero(), common::Vec3::UnitZ(), wall));
    const std::size_t top =
        sys.add_wall(dem::PlaneWall::servo(common::Vec3(0, 0, H), -common::Vec3::UnitZ(), wall, area, servo()));
    return {bottom, top};
  }
};

} // namespace thornton
