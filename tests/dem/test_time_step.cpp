// The critical time step of the linear law, measured: velocity Verlet on a contact of stiffness
// k between two equal spheres of mass m is stable below dt_c = 2 / omega, omega^2 = k / m* with
// the reduced mass m* = m / 2, i.e. dt_c = sqrt(2 m / k) (not 2 sqrt(m / k), which is the limit
// of a sphere on a wall and is sqrt(2) too large for a pair).
#include "dem/system/dem_system.h"
#include "scenes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace dem;

namespace {

constexpr double r = 1e-3, k = 1e5, k_wall = 1e-4 * k; // m, N/m

// Two spheres on the x axis, pressed together by two soft walls (k_wall = 1e-4 k) so that the
// pair contact stays closed: the chain wall - A - B - wall has the modes omega^2 = k_wall / m
// (in phase) and (2 k + k_wall) / m (the pair mode), so its exact limit is
// 2 sqrt(m / (2 k + k_wall)) = sqrt(2 m / k) (1 - 2.5e-5).  Starting from equilibrium with a
// velocity kick of the pair mode, the run is stable when the pair overlap stays within 1e3
// times the kick's amplitude over 4,000 steps: below the limit it stays within
// 1 / sqrt(1 - (omega dt / 2)^2) (< 70 for omega dt / 2 < 1 - 1e-4), above it grows like
// (1 + sqrt(8 eps))^steps for omega dt / 2 = 1 + eps (e^50 at eps = 1e-5).
bool stable(double dt) {
  MaterialTable mats;
  const Material steel = scenes::steel();
  const int ball = mats.add(steel), wall = mats.add(steel);
  PairProperties pp; // frictionless, undamped
  pp.normal_stiffness = k;
  mats.set_pair(ball, ball, pp);
  pp.normal_stiffness = k_wall;
  mats.set_pair(ball, wall, pp);
  mats.set_pair(wall, wall, pp); // no wall-wall contact, but every pair needs a spring
  DemSettings s;
  s.contact_model = ContactModel::linear_spring_dashpot;
  s.time_step = dt;
  s.force_time_step = true;
  DemSystem sys(mats, s);
  // Equilibrium: the wall overlaps d_w and the pair overlap d_p carry the same force.
  const double d_p = 1e-7 * r, overlap_wall = k * d_p / k_wall; // 1e-3 r: within the input limit
  const double xa = -(r - 0.5 * d_p), xb = -xa;
  const double kick = 1e-9; // m/s, pair mode: A and B move apart
  sys.add_particle(Vec3(xa, 0, 0), r, ball, Vec3(-kick, 0, 0));
  sys.add_particle(Vec3(xb, 0, 0), r, ball, Vec3(kick, 0, 0));
  sys.add_wall(PlaneWall::fixed(Vec3(xa - r + overlap_wall, 0, 0), Vec3::UnitX(), wall));
  sys.add_wall(PlaneWall::fixed(Vec3(xb + r - overlap_wall, 0, 0), -Vec3::UnitX(), wall));
  const double m = sys.particles().m[0], omega = std::sqrt((2 * k + k_wall) / m);
  const double amplitude = 2 * kick / omega; // of the pair overlap's oscillation
  try {
    for (int step = 0; step < 4000; ++step) {
      sys.step();
      const ParticleStore &p = sys.particles();
      const double overlap = 2 * r - (p.x[1] - p.x[0]).norm();
      if (std::abs(overlap - d_p) > 1e3 * amplitude)
        return false;
    }
  } catch (const NumericalInstability &) {
    return false;
  }
  return true;
}

} // namespace

TEST(CriticalTimeStep, LinearLawPairMatchesTheReducedMassLimit) {
  MaterialTable mats = MaterialTable::single(scenes::steel(), PairProperties{0.0, 1.0, k, 0.0});
  DemSettings s;
  s.contact_model = ContactModel::linear_spring_dashpot;
  DemSystem probe(mats, s);
  probe.add_particle(Vec3::Zero(), r, 0);
  const double m = probe.particles().m[0];
  const double predicted = probe.critical_time_step();
  EXPECT_NEAR(predicted, std::sqrt(2 * m / k), 1e-15 * predicted);
  // Bisection on the measured stability boundary, bracketing [0.5, 2] x the prediction, to a
  // relative 1e-6 (20 halvings of the bracket).
  double lo = 0.5 * predicted, hi = 2.0 * predicted;
  ASSERT_TRUE(stable(lo));
  ASSERT_FALSE(stable(hi));
  while (hi - lo > 1e-6 * predicted)
    (stable(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
  const double measured = 0.5 * (lo + hi), exact = 2.0 * std::sqrt(m / (2 * k + k_wall));
  std::printf("critical step: predicted %.6e s, measured %.6e s, exact chain limit %.6e s\n", predicted, measured,
              exact);
  // The boundary is sharp to ~1e-4 (see stable()); the single-spring 2 sqrt(m/k) is 41% off.
  EXPECT_NEAR(measured / exact, 1.0, 2e-4);
  EXPECT_NEAR(measured / predicted, 1.0, 2e-4);
  // The automatic step (factor 0.2) is stable with a margin of 5.
  EXPECT_TRUE(stable(0.2 * predicted));
}
