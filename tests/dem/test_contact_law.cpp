// Unit tests of the composed contact laws, driven directly through their kinematics.
#include "dem/contact/contact_law.h"
#include "dem/contact/contact_models.h"
#include "dem/contact/restitution.h"
#include "expect_error.h"
#include "scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

using namespace dem;

namespace {
PairConstants steel_pair(double mu) {
  MaterialTable t = scenes::one_material(scenes::steel(), mu, 1.0);
  return PairConstantsTable(t, HertzMindlinLaw::normal_exponent, false)(0, 0);
}

// A steel-steel contact (R* = r/2 of 2.5 mm spheres) held at a fixed overlap, normal along z,
// with its Hertz normal force and Mindlin stiffness.
struct HeldContact {
  ContactKinematics k;
  double fn, kt;
  HeldContact(const PairConstants &c, double overlap) {
    k.normal = Vec3::UnitZ();
    k.overlap = overlap;
    k.R_eff = 1.25e-3;
    k.m_eff = 2.5e-4;
    fn = 4.0 / 3.0 * c.E_eff * std::sqrt(k.R_eff) * std::pow(overlap, 1.5);
    kt = 8.0 * c.G_eff * std::sqrt(k.R_eff * overlap);
  }
};
} // namespace

// Mindlin no-slip: with the overlap held fixed, F_t = -k_t xi with k_t = 8 G* sqrt(R* delta)
// until |F_t| = mu F_n; it then stays at mu F_n while sliding; on reversal it unloads along the
// stored history with the same stiffness, down to -mu F_n.  Exact up to round-off (1e-10).
TEST(MindlinTangential, LoadSlideUnload) {
  const double mu = 0.3;
  const PairConstants c = steel_pair(mu);
  HeldContact held(c, 2e-6);
  ContactKinematics &k = held.k;
  const double fn = held.fn, kt = held.kt;
  const double dt = 1e-7, speed = 1e-3; // 0.1 nm per increment
  const double xi_slip = mu * fn / kt;  // tangential displacement at the onset of sliding
  Vec3 ft = Vec3::Zero();
  NoEnergyTally none;
  double xi = 0.0, xi_turn = 0.0, max_err = 0.0;
  int n_sliding = 0;
  // Load to 3 xi_slip, unload to -3 xi_slip.
  for (int dir : {+1, -1}) {
    k.v_rel = Vec3(dir * speed, 0.0, 0.0);
    const int steps = static_cast<int>(std::round((dir > 0 ? 3.0 : 6.0) * xi_slip / (speed * dt)));
    for (int s = 0; s < steps; ++s) {
      const Vec3 f = HertzMindlinLaw::force(c, k, dt, ft, none).force;
      xi += dir * speed * dt;
      EXPECT_NEAR(f.z(), fn, 1e-10 * fn); // v_rel has no normal part: no damping force
      double expected;
      if (dir > 0)
        expected = -kt * std::min(xi, xi_slip);
      else // unloading from -mu F_n at the turning point with slope k_t, capped at +mu F_n
        expected = std::min(-mu * fn + kt * (xi_turn - xi), mu * fn);
      max_err = std::max(max_err, std::abs(f.x() - expected));
      n_sliding += std::abs(std::abs(f.x()) - mu * fn) < 1e-9 * fn;
    }
    xi_turn = xi;
  }
  EXPECT_LT(max_err, 1e-9 * mu * fn);
  EXPECT_GT(n_sliding, 100); // the cap was reached in both directions
  EXPECT_NEAR(ft.x(), mu * fn, 1e-9 * fn);
}

// Energy booked by the law: the tangential spring holds |F_t|^2/(2 k_t) = mu F_n onset / 2 when
// sliding, and sliding dissipates mu F_n per unit slip.
TEST(MindlinTangential, FrictionDissipationIsCoulombWork) {
  const double mu = 0.2;
  const PairConstants c = steel_pair(mu);
  HeldContact held(c, 1e-6);
  ContactKinematics &k = held.k;
  k.v_rel = Vec3(0.0, 1e-3, 0.0);
  const double fn = held.fn, kt = held.kt;
  const double dt = 1e-7;
  const int steps = 200000; // 20 um of tangential travel, far beyond the ~0.07 um to the onset
  Vec3 ft = Vec3::Zero();
  EnergyTally e;
  for (int s = 0; s < steps; ++s) {
    e.elastic_tangential = 0.0;
    HertzMindlinLaw::force(c, k, dt, ft, e);
  }
  const double travel = steps * 1e-3 * dt, onset = mu * fn / kt;
  // Sliding dissipates mu F_n (travel - onset), up to the part of one increment (1e-10 m of
  // 2e-5 m) at the onset: tolerance 1e-5.
  const double expected = mu * fn * (travel - onset);
  EXPECT_NEAR(e.friction_dissipated, expected, 1e-5 * expected);
  EXPECT_NEAR(e.elastic_tangential, 0.5 * mu * fn * onset, 1e-9 * mu * fn * onset);
}

// A contact pair rotating rigidly carries its tangential force with it: after turning the
// normal by 90 degrees in 1e4 increments the force has turned by 90 degrees as well, keeps its
// magnitude exactly and stays in the tangent plane.
TEST(TangentialHistory, RotatesWithTheContactFrame) {
  const int n_steps = 10000;
  const double dphi = 0.5 * M_PI / n_steps;
  Vec3 ft(0.0, 0.0, 2.0); // normal along x, force along z
  for (int s = 1; s <= n_steps; ++s) {
    const Vec3 n(std::cos(s * dphi), std::sin(s * dphi), 0.0); // rotation about z
    rotate_tangential_history(ft, n, 0.0);
    ASSERT_NEAR(ft.dot(n), 0.0, 1e-12);
  }
  EXPECT_NEAR(ft.norm(), 2.0, 1e-12);
  EXPECT_NEAR(ft.z(), 2.0, 1e-12); // a rotation about z leaves a z force unchanged

  // Twist about the normal: spinning the pair by 90 degrees about n turns F_t by 90 degrees,
  // to first order per increment (error O(n_steps * dphi^2) ~ 1e-4).
  Vec3 g(1.0, 0.0, 0.0);
  for (int s = 0; s < n_steps; ++s)
    rotate_tangential_history(g, Vec3::UnitZ(), dphi);
  EXPECT_NEAR(g.norm(), 1.0, 1e-12);
  EXPECT_NEAR(g.y(), 1.0, 1e-3);
  EXPECT_NEAR(g.x(), 0.0, 1e-3);
}

// The damping calibration against the exact solution of the clamped linear dashpot
// x'' = -(x + eta x'): it follows the damped oscillation x = e^(-zeta t) sin(w t) / w
// (zeta = eta/2, w = sqrt(1 - zeta^2)) until the force x + eta x' vanishes, at
// w t1 = pi - atan(2 zeta w / (1 - 2 zeta^2)), and leaves with the velocity it has then.
// For Hertz the calibrated eta reproduces the requested e to 1e-9 by the root search.
TEST(Restitution, CalibrationMatchesTheoryAndInverts) {
  for (double eta : {0.02, 0.5, 1.2}) {
    const double zeta = eta / 2, w = std::sqrt(1 - zeta * zeta);
    const double t1 = (M_PI - std::atan2(2 * zeta * w, 1 - 2 * zeta * zeta)) / w;
    const double exact = -std::exp(-zeta * t1) * (std::cos(w * t1) - zeta / w * std::sin(w * t1));
    EXPECT_NEAR(restitution_of_damping(eta, 1.0), exact, 1e-8) << "eta = " << eta;
  }
  EXPECT_NEAR(restitution_of_damping(0.0, 1.5), 1.0, 1e-9);
  for (double e : {0.1, 0.3, 0.6, 0.9}) {
    const double h = damping_for_restitution(e, 1.5, "");
    EXPECT_NEAR(restitution_of_damping(h, 1.5), e, 1e-9);
    EXPECT_GT(h, 0.0);
  }
  // Heavier damping, lower restitution.
  EXPECT_GT(damping_for_restitution(0.3, 1.5, ""), damping_for_restitution(0.6, 1.5, ""));
}

// A rebound not resolved within the calibration horizon is reported, never taken as e = 0:
// the undamped impact lasts pi (linear) and ~3.2 (Hertz) dimensionless times, so it has not
// ended at 2 and has at 4.
TEST(Restitution, UnresolvedReboundIsAnErrorNamingThePair) {
  EXPECT_TRUE(std::isnan(restitution_of_damping(0.0, 1.0, 2.0)));
  EXPECT_NEAR(restitution_of_damping(0.0, 1.0, 4.0), 1.0, 1e-8);
  EXPECT_TRUE(std::isnan(restitution_of_damping(0.5, 1.5, 2.0)));
  // The smallest accepted e calibrates (eta ~ 200); below it the pair is named.
  const double eta = damping_for_restitution(min_restitution, 1.5, "pair (steel, latex): ");
  EXPECT_NEAR(restitution_of_damping(eta, 1.5), min_restitution, 1e-9);
  try {
    damping_for_restitution(0.5 * min_restitution, 1.5, "pair (steel, latex): ");
    ADD_FAILURE() << "no error";
  } catch (const InputError &e) {
    EXPECT_NE(std::string(e.what()).find("pair (steel, latex): coefficient of restitution e"), std::string::npos)
        << e.what();
  }
}

// The registry of contact models (contact_models.h): every keyword names its model and back,
// and an unknown keyword is refused with the allowed ones listed.
TEST(ContactModels, KeywordsRoundTrip) {
  int n = 0;
  for_each_contact_model([&](auto m) {
    using M = decltype(m);
    ++n;
    EXPECT_EQ(contact_model_from_keyword(M::keyword), M::model);
    EXPECT_STREQ(contact_model_keyword(M::model), M::keyword);
    EXPECT_STREQ(contact_model_keyword(contact_model_from_keyword(M::keyword)), M::keyword);
    const std::string doc = contact_model_documentation();
    EXPECT_NE(doc.find(std::string(M::keyword) + ": " + M::documentation), std::string::npos) << doc;
  });
  EXPECT_EQ(n, 2);
  EXPECT_EQ(contact_model_keywords("|"), "hertz_mindlin|linear");
  EXPECT_EQ(contact_model_from_keyword("hertz_mindlin"), ContactModel::hertz_mindlin);
  EXPECT_EQ(contact_model_from_keyword("linear"), ContactModel::linear_spring_dashpot);
  // The dispatch reaches each model's own law.
  EXPECT_EQ(with_contact_law(ContactModel::hertz_mindlin, false, [](auto law) { return decltype(law)::normal_exponent; }),
            1.5);
  EXPECT_EQ(with_contact_law(ContactModel::linear_spring_dashpot, true,
                             [](auto law) { return decltype(law)::normal_exponent + decltype(law)::has_rolling; }),
            2.0);
}

TEST(ContactModels, UnknownKeywordListsTheAllowedOnes) {
  expect_input_error([] { contact_model_from_keyword("hertz"); },
                     {"unknown contact model 'hertz'", "hertz_mindlin", "linear"});
  expect_input_error([] { contact_model_from_keyword(""); }, {"must be one of hertz_mindlin, linear"});
}

// The rolling part alone, on a held contact spinning at w about y: the couple is
// -mu_r R* F_n w/|w| on i (its opposite on j), unless that would reverse the spin within the
// step (then I* |w| / dt); force and lever torques are those of the law without rolling,
// exactly.  The couple and its booked dissipation to 1e-12 (round-off).
TEST(ConstantTorqueRolling, TorqueAndItsCap) {
  PairConstants c = steel_pair(0.3);
  c.rolling_friction = 0.1;
  HeldContact held(c, 2e-6);
  ContactKinematics &k = held.k;
  k.v_rel = Vec3::Zero();
  k.r_i = k.r_j = 2.5e-3;
  k.I_eff = 1e-9;
  using Rolling = WithRolling<HertzMindlinLaw, ConstantTorqueRolling>;
  const double dt = 1e-7, limit = 0.1 * k.R_eff * held.fn;
  for (double w : {10.0, 1e-6}) { // a fast spin (the full torque), a creeping one (the cap)
    k.w_rel = Vec3(0.0, w, 0.0);
    Vec3 ft0 = Vec3::Zero(), ft1 = Vec3::Zero();
    NoEnergyTally none;
    EnergyTally e;
    const ContactResult plain = HertzMindlinLaw::force(c, k, dt, ft0, none);
    const ContactResult rolled = Rolling::force(c, k, dt, ft1, e);
    const double expected = std::min(limit, k.I_eff * w / dt);
    EXPECT_EQ(rolled.force, plain.force);
    EXPECT_EQ(rolled.torque_i, plain.torque_i);
    EXPECT_EQ(rolled.torque_j, plain.torque_j);
    EXPECT_NEAR(rolled.couple.y(), -expected, 1e-12 * limit) << "w = " << w; // -couple on j
    EXPECT_EQ(rolled.couple.x(), 0.0);
    EXPECT_EQ(rolled.couple.z(), 0.0);
    // Booked: its work while it changes w by expected dt / I* (capped: 1/2 I* w^2, all of it).
    const double work = expected * (w - 0.5 * expected * dt / k.I_eff) * dt;
    EXPECT_NEAR(e.rolling_dissipated, work, 1e-12 * work) << "w = " << w;
    if (expected < limit) {
      EXPECT_NEAR(work, 0.5 * k.I_eff * w * w, 1e-12 * work);
    }
  }
  EXPECT_LT(k.I_eff * 1e-6 / dt, limit); // the second case was capped
}

// The linearisation force() returns with the force (ContactResult's stiffnesses, what an
// external body's coupling linearises the contact with) against the Hertz-Mindlin formulas,
// S_n = dF_n/d(delta) = 2 E* sqrt(R* delta), k_t = 8 G* sqrt(R* delta), gamma = eta sqrt(m* S_n),
// to round-off (1e-12 relative), and the stiffness bit for bit against the walls' elastic
// normal response (the stress servos' stiffness).
TEST(ContactLaw, ForceReturnsItsLinearisation) {
  const PairConstants c = PairConstantsTable(scenes::one_material(scenes::steel(), 0.3, 0.6),
                                             HertzMindlinLaw::normal_exponent, false)(0, 0);
  ASSERT_GT(c.damping, 0.0);
  HeldContact held(c, 2e-6);
  ContactKinematics &k = held.k;
  k.v_rel = Vec3(0.01, 0.0, -0.02);
  Vec3 ft = Vec3::Zero();
  NoEnergyTally none;
  const ContactResult res = HertzMindlinLaw::force(c, k, 1e-7, ft, none);
  const double root = std::sqrt(k.R_eff * k.overlap), S_n = 2.0 * c.E_eff * root;
  EXPECT_NEAR(res.normal_stiffness, S_n, 1e-12 * S_n);
  EXPECT_NEAR(res.tangential_stiffness, held.kt, 1e-12 * held.kt);
  const double gamma = c.damping * std::sqrt(k.m_eff * S_n);
  EXPECT_NEAR(res.normal_damping, gamma, 1e-12 * gamma);
  EXPECT_EQ(res.normal_stiffness, HertzMindlinLaw::elastic_normal(c, k.overlap, k.R_eff).stiffness);
}
