// Thornton's FCC array (thornton_fcc_scene.h) inside a frictionless rigid cylinder
// servo-controlled to sigma_3.  The seed paper's axisymmetric periodic code came within 5% of
// Thornton's peak ratio.  The array is consolidated at sigma_3 and then sheared by the top
// platen at a strain rate of 0.02/s (inertial number ~3e-5: quasi-static).  The stresses are
// the specimen's averages from the boundary forces:
// sigma_1 = F_platen / (theta/2 R^2), sigma_3 = F_radial / (theta R H); their ratio
// 2 H F_platen / (R F_radial) does not depend on what area is assigned to the lattice.
//
// A rigid cylinder touches only the outermost spheres of one of the two layer types, so
// sigma_3 reaches the array as point loads on a few spheres, and whether the array survives
// consolidation intact depends on its outline.
// At R = 12.41 r (four sites per quarter on the outermost shell) it does: the coordination
// number goes from 9.95 to 9.32 only (spheres at the outline lose a contact), checked below.
// At R = 10.2, 14.6 or 16.5 r the same consolidation collapses part of the array (Z 4.6-6.7):
// the sheared specimen is then no longer the array of the theory and the peak ratio falls
// 14-18% below it.  In this test the
// interior stress averages (particle stress moments away from the walls) read 6-10% below the
// theory: the deformation is not homogeneous, and the boundary averages are what the
// seed paper and the laboratory report.
#include "thornton_fcc_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace dem;

namespace {

using thornton::r;
using thornton::sigma3;
constexpr double R_over_r = 12.41; // four sites per quarter on the outermost shell the wall touches

thornton::Peak shear_fcc_wedge(double mu) {
  const thornton::FccScene scene(mu);
  DemSettings settings;
  settings.wedge_sectors = 4;
  settings.local_damping = 0.3; // consolidation only
  DemSystem sys(scene.mats, settings);
  const double theta = sys.wedge().angle(), R0 = R_over_r * r;
  const double rho_max = scene.add_array(sys, R0);
  const auto [bottom, top] = scene.add_platens(sys, 0.5 * theta * R0 * R0);
  sys.set_cylinder_wall(CylinderWall::servo(rho_max + r - scene.delta_wall, scene.wall, thornton::servo()), bottom, top);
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
  thornton::Peak peak;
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
  thornton::print_peak("rigid cylinder", mu, sys.particles().size(), peak);
  return peak;
}

class ThorntonFcc : public ::testing::TestWithParam<double> {};

TEST_P(ThorntonFcc, PeakStressRatioMatchesTheory) {
  const double mu = GetParam();
  const thornton::Peak peak = shear_fcc_wedge(mu);
  EXPECT_LT(peak.sigma3_drift, 0.02);
  EXPECT_GT(peak.strain, 1e-4); // a real peak, not the first sample
  EXPECT_NEAR(peak.ratio / thornton::theory(mu), 1.0, 0.05);
}

INSTANTIATE_TEST_SUITE_P(Wedge, ThorntonFcc, ::testing::Values(0.1, 0.2, 0.3));

} // namespace
