// A sphere launched sliding on a frictional wall: Coulomb friction mu m g decelerates it and
// spins it up until the contact point sticks, at t* = 2 v0 / (7 mu g), with v = 5/7 v0.
#include "scenes.h"

#include <gtest/gtest.h>

#include <cmath>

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
