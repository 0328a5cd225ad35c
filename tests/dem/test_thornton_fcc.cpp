// Thornton (1979): a face-centred cubic array of equal spheres, cube axis vertical, compressed
// axially at constant lateral stress sigma_3, fails when its eight inclined contacts slide and
// its four horizontal ones open:  sigma_1 / sigma_3 = 2 (1 + mu) / (1 - mu)  (2.444, 3.000 and
// 3.714 for mu = 0.1, 0.2, 0.3).  The seed paper's axisymmetric periodic code came within 5%.
//
// The specimen is the 90-degree wedge of the array (face diagonals along x and y, so that z is
// a 4-fold axis of the lattice through a site column; that column is left out, as a sphere on
// the axis would coincide with its own images), 8 layers high, inside a frictionless rigid
// cylinder servo-controlled to sigma_3 and between frictionless platens.  It is consolidated
// at sigma_3 and then sheared by the top platen at a strain rate of 0.02/s (inertial number
// ~3e-5: quasi-static).  The stresses are the specimen's averages from the boundary forces:
// sigma_1 = F_platen / (theta/2 R^2), sigma_3 = F_radial / (theta R H); their ratio
// 2 H F_platen / (R F_radial) does not depend on what area is assigned to the lattice.
//
// A rigid cylinder touches only the outermost spheres of one of the two layer types (their
// radii squared are 4 m r^2 and (4 m + 2) r^2), so sigma_3 reaches the array as point loads on
// a few spheres, and whether the array survives consolidation intact depends on its outline.
// At R = 12.41 r (four sites per quarter on the outermost shell) it does: the coordination
// number goes from 9.95 to 9.32 only (spheres at the outline lose a contact), checked below.
// At R = 10.2, 14.6 or 16.5 r the same consolidation collapses part of the array (Z 4.6-6.7):
// the sheared specimen is then no longer the array of the theory and the peak ratio falls
// 14-18% below it (measured while writing this test).  Measured here,
// interior stress averages (particle stress moments away from the walls) read 6-10% below the
// theory: the deformation is not homogeneous, and the boundary averages are what the
// seed paper and the laboratory report.
#include "dem/system/dem_system.h"
#include "dem/packing/fcc_lattice.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace dem;

namespace {

constexpr double r = 2.5e-3;     // sphere radius (m)
constexpr double sigma3 = 100e3; // lateral stress (Pa)
constexpr int layers = 8;
constexpr double R_over_r = 12.41; // four sites per quarter on the outermost shell the wall touches

struct Peak {
  double ratio = 0.0, strain = 0.0, sigma3_drift = 0.0;
};

Peak shear_fcc_wedge(double mu) {
  const Material steel{"steel", 7800.0, 210e9, 0.28};
  MaterialTable mats;
  const int ball = mats.add(steel), wall = mats.add(steel);
  PairProperties balls, walls;
  balls.friction = mu;
  balls.restitution = walls.restitution = 0.5;
  walls.friction = 0.0;
  mats.set_pair(ball, ball, balls);
  mats.set_pair(ball, wall, walls);
  mats.set_pair(wall, wall, walls);

  // Pre-compression to the Hertz overlaps of the isotropic state at sigma_3: each contact of the
  // array carries f = sqrt(2) r^2 sigma_3 (Love-Weber with 6 contacts per sphere of volume
  // 4 sqrt(2) r^3), a sphere on a platen 4 r^2 sigma_3 (one square cell of the layer).
  const double E_star = steel.youngs_modulus / (2 * (1 - steel.poisson_ratio * steel.poisson_ratio));
  auto hertz_overlap = [&](double force, double R_eff) {
    return std::pow(force / (4.0 / 3.0 * E_star * std::sqrt(R_eff)), 2.0 / 3.0);
  };
  const double delta = hertz_overlap(M_SQRT2 * r * r * sigma3, 0.5 * r);
  const double delta_wall = hertz_overlap(4 * r * r * sigma3, r);
  const double s = 1.0 - delta / (2 * r);
  const double H = (layers - 1) * M_SQRT2 * r * s + 2 * (r - delta_wall);

  DemSettings settings;
  settings.wedge_sectors = 4;
  settings.local_damping = 0.3; // consolidation only
  DemSystem sys(mats, settings);
  const double theta = sys.wedge().angle(), R0 = R_over_r * r;
  double rho_max = 0.0;
  for (const Vec3 &x : FccLattice(r, M_PI / 4, s)
                           .fill_box(Vec3(-R0, -R0, -r), Vec3(R0, R0, H + r), Vec3(0, 0, r - delta_wall))) {
    const double rho = std::hypot(x.x(), x.y()), phi = std::atan2(x.y(), x.x());
    if (rho > R0 - r || rho < 0.5 * r || x.z() < 0 || x.z() > H || phi < -1e-9 || phi > theta - 1e-9)
      continue;
    sys.add_particle(x, r, ball);
    rho_max = std::max(rho, rho_max);
  }
  StressServo servo;
  servo.target_stress = sigma3;
  servo.gain = 0.05;
  servo.max_speed = 0.05;
  const std::size_t bottom = sys.add_wall(PlaneWall::fixed(Vec3::Zero(), Vec3::UnitZ(), wall));
  const std::size_t top =
      sys.add_wall(PlaneWall::servo(Vec3(0, 0, H), -Vec3::UnitZ(), wall, 0.5 * theta * R0 * R0, servo));
  sys.set_cylinder_wall(CylinderWall::servo(rho_max + r - delta_wall, wall, servo), bottom, top);
  sys.initialize();
  const double z_array = sys.coordination_number();
  sys.run(20000);
  EXPECT_NEAR(sys.radial_stress(), sigma3, 0.01 * sigma3);
  // Thornton's result is for the intact array: consolidation may open only the few contacts of
  // spheres at the outline (9.95 -> 9.32 here), not collapse it (< 7 at other radii, see above).
  EXPECT_GT(sys.coordination_number(), 0.9 * z_array);

  // Shear: the top platen moves down at 0.02 H0 per second, the wall keeps sigma_3.
  sys.set_local_damping(0.0);
  const double H0 = sys.specimen_height(), rate = 0.02, strain_end = 4e-3;
  sys.wall(top).set_velocity(Vec3(0, 0, -rate * H0));
  const int window = 200; // steps averaged per sample (0.1 ms)
  const long samples = std::lround(strain_end / (rate * sys.time_step() * window));
  Peak peak;
  for (long k = 0; k < samples; ++k) {
    double s1 = 0.0, s3 = 0.0;
    for (int q = 0; q < window; ++q) {
      sys.step();
      const double Rw = sys.cylinder_wall().radius();
      s1 += sys.wall(top).force().dot(-sys.wall(top).normal()) / (0.5 * theta * Rw * Rw);
      s3 += sys.radial_stress();
    }
    peak.sigma3_drift = std::max(peak.sigma3_drift, std::abs(s3 / window / sigma3 - 1.0));
    if (s1 / s3 > peak.ratio)
      peak = {s1 / s3, 1.0 - sys.specimen_height() / H0, peak.sigma3_drift};
  }
  std::printf("mu = %.1f: %zu spheres, peak sigma1/sigma3 = %.4f at axial strain %.2e, Thornton %.4f, error "
              "%+.2f%%; sigma_3 within %.2f%% of the target during shear\n",
              mu, sys.particles().size(), peak.ratio, peak.strain, 2 * (1 + mu) / (1 - mu),
              100 * (peak.ratio / (2 * (1 + mu) / (1 - mu)) - 1), 100 * peak.sigma3_drift);
  return peak;
}

class ThorntonFcc : public ::testing::TestWithParam<double> {};

TEST_P(ThorntonFcc, PeakStressRatioMatchesTheory) {
  const double mu = GetParam(), theory = 2 * (1 + mu) / (1 - mu);
  const Peak peak = shear_fcc_wedge(mu);
  EXPECT_LT(peak.sigma3_drift, 0.02);
  EXPECT_GT(peak.strain, 1e-4); // a real peak, not the first sample
  EXPECT_NEAR(peak.ratio / theory, 1.0, 0.05);
}

INSTANTIATE_TEST_SUITE_P(Wedge, ThorntonFcc, ::testing::Values(0.1, 0.2, 0.3));

} // namespace
