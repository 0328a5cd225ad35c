// Head-on impact of two equal Hertz spheres, against the analytic Hertz solution.
#include "scenes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace dem;

namespace {

struct Impact {
  double max_overlap = 0.0; ///< m
  double duration = 0.0;    ///< s, linear interpolation of the first and last touching instants
  double restitution = 0.0; ///< relative rebound speed / relative impact speed
};

// Spheres of radius r approach at relative speed v; gap of 1% r at the start.
Impact collide(double restitution, double v, double step_factor) {
  const double r = 2.5e-3;
  DemSettings s;
  s.time_step_factor = step_factor;
  DemSystem sys(scenes::one_material(scenes::steel(), 0.3, restitution), s);
  const double gap = 0.01 * r;
  sys.add_particle(Vec3(-r - gap / 2, 0, 0), r, 0, Vec3(0.5 * v, 0, 0));
  sys.add_particle(Vec3(r + gap / 2, 0, 0), r, 0, Vec3(-0.5 * v, 0, 0));
  sys.initialize();
  Impact out;
  double prev_overlap = -gap, t_start = -1.0;
  for (int step = 0; step < 1000000; ++step) {
    sys.step();
    const ParticleStore &p = sys.particles();
    const std::size_t a = p.index_of(0), b = p.index_of(1);
    const double overlap = 2 * r - (p.x[b] - p.x[a]).norm();
    out.max_overlap = std::max(out.max_overlap, overlap);
    const double t = sys.time();
    if (prev_overlap <= 0.0 && overlap > 0.0)
      t_start = t - sys.time_step() * overlap / (overlap - prev_overlap);
    if (prev_overlap > 0.0 && overlap <= 0.0) {
      const double t_end = t - sys.time_step() * overlap / (overlap - prev_overlap);
      out.duration = t_end - t_start;
      out.restitution = (p.v[b] - p.v[a]).x() / v;
      return out;
    }
    prev_overlap = overlap;
  }
  ADD_FAILURE() << "the spheres never separated";
  return out;
}

} // namespace

// Hertz: 1/2 m* v^2 = 8/15 E* sqrt(R*) delta_max^(5/2), and the contact lasts
// t_c = 2 (delta_max / v) int_0^1 dx / sqrt(1 - x^(5/2)) = (4/5) B(2/5, 1/2) delta_max / v.
// At 2% of the Rayleigh time the step is ~1/1000 of the contact: 0.5% is reached with margin
// (the discretisation error is O(dt^2)); at the default 0.2 T_R it is still within 1%.
TEST(HertzImpact, MaxOverlapAndDurationMatchHertz) {
  const Material st = scenes::steel();
  const double r = 2.5e-3, v = 1.0;
  const double m = 4.0 / 3.0 * M_PI * st.density * r * r * r;
  const double m_eff = m / 2, R_eff = r / 2;
  const double E_eff = st.youngs_modulus / (2 * (1 - st.poisson_ratio * st.poisson_ratio));
  const double delta_max = std::pow(15.0 * m_eff * v * v / (16.0 * E_eff * std::sqrt(R_eff)), 0.4);
  const double beta = std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  const double t_c = 0.8 * beta * delta_max / v;
  for (double factor : {0.02, 0.2}) {
    const Impact hit = collide(1.0, v, factor);
    const double tol = factor < 0.1 ? 0.005 : 0.01;
    EXPECT_NEAR(hit.max_overlap / delta_max, 1.0, tol) << "step factor " << factor;
    EXPECT_NEAR(hit.duration / t_c, 1.0, tol) << "step factor " << factor;
    EXPECT_NEAR(hit.restitution, 1.0, tol) << "step factor " << factor;
  }
}

// The viscous damping is calibrated to the requested restitution, independent of the impact
// speed: within 1% for e = 0.3, 0.6, 0.9 at two speeds a decade apart.
TEST(HertzImpact, RestitutionMatchesTheRequestedOne) {
  for (double e : {0.3, 0.6, 0.9})
    for (double v : {0.1, 1.0}) {
      const Impact hit = collide(e, v, 0.02);
      EXPECT_NEAR(hit.restitution / e, 1.0, 0.01) << "e = " << e << ", v = " << v;
    }
}
