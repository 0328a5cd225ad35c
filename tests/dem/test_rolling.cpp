// A sphere launched sliding on a frictional wall: Coulomb friction mu m g decelerates it and
// spins it up until the contact point sticks, at t* = 2 v0 / (7 mu g), with v = 5/7 v0.
// Rolling resistance (ConstantTorqueRolling): a rolling sphere's deceleration and rest, and
// mu_r = 0 against the law without it.
#include "scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace dem;

TEST(SlidingSphere, ReachesPureRollingAtTheAnalyticTime) {
  const double r = 2.5e-3, g = 9.81, v0 = 1.0;
  for (double mu : {0.1, 0.3}) {
    DemSettings s;
    s.gravity = Vec3(0, 0, -g);
    DemSystem sys(scenes::one_material(scenes::steel(), mu, 0.5), s);
    // Start at the static Hertz overlap delta = (m g / (4/3 E* sqrt(r)))^(2/3) (R* = r for a
    // plane, 1/E* = 2 (1 - nu^2)/E) so that the normal force starts at m g.
    const Material st = scenes::steel();
    const double m = 4.0 / 3.0 * M_PI * st.density * r * r * r;
    const double E_eff = st.youngs_modulus / (2 * (1 - st.poisson_ratio * st.poisson_ratio));
    const double delta = std::pow(m * g / (4.0 / 3.0 * E_eff * std::sqrt(r)), 2.0 / 3.0);
    sys.add_particle(Vec3(0, 0, r - delta), r, 0, Vec3(v0, 0, 0));
    sys.add_wall(PlaneWall::fixed(Vec3::Zero(), Vec3::UnitZ(), 0));
    sys.initialize();
    const double t_star = 2 * v0 / (7 * mu * g);
    double prev_slip = v0, t_roll = -1, v_roll = 0;
    while (sys.time() < 2 * t_star) {
      sys.step();
      const ParticleStore &p = sys.particles();
      const double slip = p.v[0].x() - r * p.w[0].y(); // contact-point velocity
      if (prev_slip > 0 && slip <= 0) {
        const double frac = prev_slip / (prev_slip - slip);
        t_roll = sys.time() - (1 - frac) * sys.time_step();
        v_roll = p.v[0].x();
        break;
      }
      prev_slip = slip;
    }
    ASSERT_GT(t_roll, 0) << "never rolled, mu = " << mu;
    EXPECT_NEAR(t_roll / t_star, 1.0, 0.01) << "mu = " << mu;
    EXPECT_NEAR(v_roll / v0, 5.0 / 7.0, 0.01 * 5.0 / 7.0) << "mu = " << mu;
  }
}

namespace {
struct RollingRun {
  double distance;  ///< travelled until the velocity first reached zero (m)
  double max_spin;  ///< largest |w| after that, over the rest period (rad/s)
  double late_spin; ///< largest |w| over the second half of the rest period (rad/s)
  double max_creep; ///< largest |x - x_stop| over the rest period (m)
  double balance;   ///< |E_mech + dissipated - E_mech(0)| / E_mech(0) at the end
  double rolling;   ///< rolling dissipation booked / initial kinetic energy
};

// A steel sphere (r = 2.5 mm) rolling without slip (w = v0 / r) at v0 on a fixed plane of the
// same steel under gravity, with friction mu = 0.5 (it never slides: it needs only 5/7 mu_r)
// and rolling friction mu_r; starts at the static Hertz overlap (F_n = m g).
RollingRun roll_to_rest(double mu_r, double v0, double rest_time) {
  const double r = 2.5e-3, g = 9.81;
  DemSettings s;
  s.gravity = Vec3(0, 0, -g);
  s.track_energy = true;
  PairProperties pp;
  pp.friction = 0.5;
  pp.restitution = 0.5;
  pp.rolling_friction = mu_r;
  DemSystem sys(MaterialTable::single(scenes::steel(), pp), s);
  const Material st = scenes::steel();
  const double m = 4.0 / 3.0 * M_PI * st.density * r * r * r;
  const double E_eff = st.youngs_modulus / (2 * (1 - st.poisson_ratio * st.poisson_ratio));
  const double delta = std::pow(m * g / (4.0 / 3.0 * E_eff * std::sqrt(r)), 2.0 / 3.0);
  sys.add_particle(Vec3(0, 0, r - delta), r, 0, Vec3(v0, 0, 0), Vec3(0, v0 / r, 0));
  sys.add_wall(PlaneWall::fixed(Vec3::Zero(), Vec3::UnitZ(), 0));
  sys.initialize();
  const double e0 = sys.energy().mechanical(), kinetic0 = sys.energy().kinetic();
  const ParticleStore &p = sys.particles();
  // Rolling, the sphere needs t = v0 / a = 7 v0 / (5 mu_r g) to stop: 4 times that is a bound.
  const double t_max = 4 * 7 * v0 / (5 * mu_r * g);
  while (p.v[0].x() > 0.0 && sys.time() < t_max)
    sys.step();
  RollingRun out{p.x[0].x(), 0.0, 0.0, 0.0, 0.0, 0.0};
  const double x_stop = p.x[0].x(), t_stop = sys.time();
  while (sys.time() < t_stop + rest_time) {
    sys.step();
    out.max_spin = std::max(out.max_spin, p.w[0].norm());
    if (sys.time() > t_stop + 0.5 * rest_time)
      out.late_spin = std::max(out.late_spin, p.w[0].norm());
    out.max_creep = std::max(out.max_creep, std::abs(p.x[0].x() - x_stop));
  }
  const EnergyBook e = sys.energy();
  out.balance = std::abs(e.balance() - e0) / kinetic0;
  out.rolling = e.rolling_dissipated / kinetic0;
  return out;
}
} // namespace

// Rolling without slip against a rolling torque M = mu_r r m g (R* = r, F_n = m g): with the
// friction force F on the contact point, m a = F and I a / r = -r F - M with I = 2/5 m r^2, so
// a = -M r / (I + m r^2) = -(5/7) mu_r g.  The sphere stops after s = v0^2 / (2 a): the
// deceleration measured over that distance, a = v0^2 / (2 s), is within 1% of (5/7) mu_r g
// (measured: 1.000000 of it for mu_r = 0.02 and 0.05, v0 = 0.05 m/s).
// It then stays at rest, without chatter.  When it stops, the Mindlin spring holds the
// decelerating force (5/7) mu_r m g and vibrates (k_t ~ 8e5 N/m: about 40,000 rad/s, velocity
// amplitude ~1e-5 m/s, |w| up to ~4e-3 rad/s from w0 = 20 rad/s); the capped torque (at most
// what stops the spin within the step) damps that vibration out instead of flipping every
// step, which would keep |w| near mu_r R* F_n dt / I* ~ 3e-4 rad/s for ever.  Bounds, over
// 0.05 s after the stop: |w| < 1e-2 rad/s (measured 5.5e-5 and 4.3e-3), over its second half
// |w| < 1e-12 rad/s (measured 1.4e-16 and 4.8e-16), the centre within 1e-9 m of where it
// stopped (measured 1.2e-10 and 4.0e-10 m: the spring's vibration).  The books balance to 1% of
// the initial kinetic energy (measured 3e-6 and 7e-6), all of it booked as rolling
// dissipation (more than 95%; measured 1.00000).
TEST(RollingResistance, ConstantTorqueDeceleratesAtFiveSeventhsMuRG) {
  const double g = 9.81, v0 = 0.05;
  for (double mu_r : {0.02, 0.05}) {
    const RollingRun run = roll_to_rest(mu_r, v0, 0.05);
    const double a = v0 * v0 / (2 * run.distance), expected = 5.0 / 7.0 * mu_r * g;
    EXPECT_NEAR(a / expected, 1.0, 0.01) << "mu_r = " << mu_r;
    EXPECT_LT(run.max_spin, 1e-2) << "mu_r = " << mu_r;
    EXPECT_LT(run.late_spin, 1e-12) << "mu_r = " << mu_r;
    EXPECT_LT(run.max_creep, 1e-9) << "mu_r = " << mu_r;
    EXPECT_LT(run.balance, 0.01) << "mu_r = " << mu_r;
    EXPECT_GT(run.rolling, 0.95) << "mu_r = " << mu_r;
    std::printf("mu_r = %.2f: a / (5/7 mu_r g) = %.6f; at rest max |w| %.3e rad/s, second half %.3e rad/s, "
                "creep %.3e m; balance %.2e, rolling dissipation %.6f of E_k0\n",
                mu_r, a / expected, run.max_spin, run.late_spin, run.max_creep, run.balance, run.rolling);
  }
}

// With mu_r = 0 the law with rolling resistance moves the spheres exactly as the law without
// it (bit for bit): a frictional, damped box of 125 spheres under gravity, once with the plain
// law and once with the rolling law, selected by a third material that nothing is made of
// (DemSystem takes the rolling law when any pair has mu_r > 0).
TEST(RollingResistance, ZeroRollingFrictionIsTheLawWithoutRolling) {
  auto run = [](double unused_mu_r) {
    const double r = 2.5e-3, spacing = 2.02 * r;
    DemSettings s;
    s.gravity = Vec3(0, 0, -9.81);
    MaterialTable t;
    const int steel = t.add(scenes::steel()), other = t.add(scenes::steel());
    PairProperties pp;
    pp.friction = 0.3;
    pp.restitution = 0.6;
    t.set_pair(steel, steel, pp);
    t.set_pair(steel, other, pp);
    pp.rolling_friction = unused_mu_r;
    t.set_pair(other, other, pp);
    DemSystem sys(t, s);
    scenes::add_lattice(sys, 5, r, spacing, Vec3::Zero(), 0.3, 11);
    scenes::add_box_walls(sys, Vec3::Zero(), Vec3::Constant(5 * spacing), steel);
    sys.run(20000);
    return sys.particles();
  };
  const ParticleStore a = run(0.0), b = run(0.1);
  ASSERT_EQ(a.size(), b.size());
  double moved = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.id[i], b.id[i]);
    for (int d = 0; d < 3; ++d) {
      EXPECT_EQ(a.x[i][d], b.x[i][d]) << "particle row " << i;
      EXPECT_EQ(a.v[i][d], b.v[i][d]) << "particle row " << i;
      EXPECT_EQ(a.w[i][d], b.w[i][d]) << "particle row " << i;
    }
    moved = std::max(moved, a.w[i].norm());
  }
  EXPECT_GT(moved, 0.0); // the spheres did spin: torques were exercised
}
