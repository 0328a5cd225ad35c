// Particle stress moments M_p = -sum_c (x_c - x_p) (x) f_c from the recorded contacts: the
// analytic value in a compressed FCC lattice (also for spheres whose neighbours are images in
// a wedge), and the exact identity with the boundary forces in a settled box.
#include "dem/system/dem_system.h"
#include "dem/packing/fcc_lattice.h"
#include "scenes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace dem;

namespace {
constexpr double r = 1e-3; // sphere radius (m)

class FccMoments : public ::testing::TestWithParam<int> {};

// An FCC lattice (cube axis vertical, turned pi/4 so that its 4-fold axis through a site
// column is z) squeezed to neighbour distance 2 r s, at rest: every contact carries the Hertz
// force f = 4/3 E* sqrt(r/2) delta^1.5, delta = 2 r (1 - s), and no tangential or viscous
// force; the twelve unit normals of FCC satisfy sum n (x) n = 4 I, so a sphere with all twelve
// neighbours has M = 4 (r - delta/2) f I.  In the wedge (n = 4) the site column on the axis
// is left out (a sphere there would coincide with its own images); spheres next to it and to
// the wedge boundaries get some or all of their neighbours as images.
TEST_P(FccMoments, AreIsotropicAndExactForFullyCoordinatedSpheres) {
  const int n = GetParam();
  const double s = 0.999, delta = 2 * r * (1 - s);
  const Material steel = scenes::steel();
  const double E_star = steel.youngs_modulus / (2 * (1 - steel.poisson_ratio * steel.poisson_ratio));
  const double f = 4.0 / 3.0 * E_star * std::sqrt(0.5 * r) * std::pow(delta, 1.5);
  const Mat3 expected = 4 * (r - 0.5 * delta) * f * Mat3::Identity();

  DemSettings settings;
  settings.wedge_sectors = n;
  DemSystem sys(scenes::one_material(steel, 0.3, 0.5), settings);
  const PeriodicWedge wedge(n);
  const double L = 8 * r, a = 2 * M_SQRT2 * r * s; // cube edge (m)
  // The lattice sites (the axis column left out in a wedge).
  std::vector<Vec3> sites;
  for (const Vec3 &x : FccLattice(r, M_PI / 4, s).fill_box(Vec3(-L, -L, -L), Vec3(L, L, L), Vec3::Zero()))
    if (n == 1 || std::hypot(x.x(), x.y()) > 0.5 * r)
      sites.push_back(x);
  auto is_site = [&](const Vec3 &q) {
    for (const Vec3 &x : sites)
      if ((x - q).norm() < 1e-6 * r)
        return true;
    return false;
  };
  // The twelve neighbour offsets (a/2)(+-1, +-1, 0) and permutations, turned with the lattice.
  const Mat3 turn = Eigen::AngleAxisd(M_PI / 4, Vec3::UnitZ()).toRotationMatrix();
  std::vector<Vec3> offsets;
  for (int u : {-1, 1})
    for (int v : {-1, 1})
      for (const Vec3 &o : {Vec3(u, v, 0), Vec3(u, 0, v), Vec3(0, u, v)})
        offsets.push_back(turn * (0.5 * a * o));

  std::size_t expected_full = 0;
  for (const Vec3 &x : sites) {
    const double phi = std::atan2(x.y(), x.x());
    if (n > 1 && (phi < -1e-9 || phi > wedge.angle() - 1e-9))
      continue; // not in the wedge (phi = theta is the image of phi = 0)
    sys.add_particle(x, r, 0);
    bool all = true;
    for (const Vec3 &o : offsets)
      all = all && is_site(x + o);
    expected_full += all;
  }
  sys.set_record_contacts(true);
  sys.initialize(); // one force evaluation at the initial state

  std::size_t with_images = 0;
  for (const RecordedContact &c : sys.recorded_contacts())
    with_images += !c.wall && c.j >= sys.particles().size();
  // All contacts carry the same normal force, so a sphere's trace tells how many it has.
  const std::vector<Mat3> M = sys.particle_stress_moments();
  std::size_t full = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < M.size(); ++i) {
    if (std::abs(M[i].trace() / expected.trace() - 1.0) > 1e-6)
      continue;
    ++full;
    worst = std::max(worst, (M[i] - expected).norm() / expected.norm());
  }
  std::printf("n = %d: %zu spheres, %zu fully coordinated (%zu expected from the lattice), %zu contacts with "
              "images; worst relative deviation of M from 4 (r - delta/2) f I: %.2e\n",
              n, sys.particles().size(), full, expected_full, with_images, worst);
  EXPECT_EQ(full, expected_full);
  EXPECT_GT(full, sys.particles().size() / 4);
  if (n > 1) {
    EXPECT_GT(with_images, 50u);
  }
  // The overlap delta = 2 r (1 - s) = 2e-3 r is the difference of two lengths of about 2 r, so it
  // carries a relative round-off of ~1e-16 (2 r / delta) = 1e-13, and f (~ delta^1.5) 1.5 times
  // that: 1e-11 leaves a margin of ~30 over the observed 6e-13.
  EXPECT_LT(worst, 1e-11);
}

INSTANTIATE_TEST_SUITE_P(Stress, FccMoments, ::testing::Values(1, 4));

// A frictional packing squeezed in a closed box with a pressing lid, under gravity: at any step,
// without local damping, the moments of all spheres add up to the moments of the wall forces
// and of the net contact forces on the spheres,
//   sum_p M_p = sum_wall x_c (x) f_c - sum_p x_p (x) (F_p - m_p g),
// where F_p - m_p g is the contact force the kernels summed into particles().f.  This checks the
// pair bookkeeping (each contact once, lever arms adding up to the centre distance) against an
// independent sum.
TEST(StressMoments, AddUpToTheBoundaryForces) {
  DemSettings settings;
  settings.gravity = Vec3(0, 0, -9.81);
  DemSystem sys(scenes::one_material(scenes::steel(), 0.3, 0.5), settings);
  // 4^3 spheres of radii 0.995-1 r on a cubic lattice of spacing 1.99 r, moving at up to 5 cm/s,
  // in a closed box that holds them squeezed: neighbours and walls overlap by up to 0.01 r.
  const double spacing = 1.99 * r;
  scenes::add_lattice(sys, 4, r, spacing, Vec3::Zero(), 0.05, 3, 0.995 * r);
  scenes::add_box_walls(sys, Vec3::Zero(), Vec3::Constant(4 * spacing), 0);
  sys.wall(5).set_velocity(Vec3(0, 0, -0.01)); // the lid (normal -z) presses down
  sys.run(500);
  sys.set_record_contacts(true);
  sys.step();

  const ParticleStore &p = sys.particles();
  Mat3 boundary = Mat3::Zero();
  for (const RecordedContact &c : sys.recorded_contacts())
    if (c.wall)
      boundary += (p.x[c.i] - c.arm_i * c.normal) * c.force.transpose();
  for (std::size_t i = 0; i < p.size(); ++i)
    boundary -= p.x[i] * (p.f[i] - p.m[i] * settings.gravity).transpose();
  Mat3 sum = Mat3::Zero();
  for (const Mat3 &m : sys.particle_stress_moments())
    sum += m;
  std::size_t wall_contacts = 0, pairs = 0;
  double largest = 0.0;
  for (const RecordedContact &c : sys.recorded_contacts()) {
    (c.wall ? wall_contacts : pairs)++;
    largest = std::max(largest, c.force.norm() * r);
  }
  // sum of M_p = -sum_p sum_c (x_c - x_p) f_c; the internal x_c f_c cancel pairwise.
  const double err = (sum + boundary).norm() / largest;
  std::printf("%zu pair and %zu wall contacts; |sum M_p - boundary moments| / (f_max r) = %.2e\n", pairs,
              wall_contacts, err);
  EXPECT_GT(pairs, 60u);
  EXPECT_GT(wall_contacts, 20u);
  // ~300 terms of size up to f_max * 8 r each, summed in doubles: round-off ~1e-13.
  EXPECT_LT(err, 1e-10);
}

TEST(StressMoments, NeedRecordingSwitchedOn) {
  DemSystem sys(scenes::one_material(scenes::steel(), 0.3, 0.5), DemSettings());
  sys.add_particle(Vec3::Zero(), r, 0);
  sys.step();
  EXPECT_THROW(sys.particle_stress_moments(), std::logic_error);
  EXPECT_TRUE(sys.recorded_contacts().empty());
}

} // namespace
