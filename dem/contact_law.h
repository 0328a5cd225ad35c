#pragma once
// A contact law composed at compile time from a normal part, a tangential stiffness and a
// normal damping part.  The same law serves particle-particle, particle-wall and (later)
// particle-membrane contacts: it sees only the contact geometry (normal, overlap, effective
// radius and mass) and the relative velocity, never what the other body is.
#include "energy_tally.h"
#include "normal_hertz.h"
#include "normal_linear.h"
#include "tangential_linear.h"
#include "tangential_mindlin.h"
#include "vec3.h"
#include "viscous_damping.h"

#include <cmath>

namespace dem {

/// What a contact law needs to know about one contact.
struct ContactKinematics {
  Vec3 normal;   ///< unit normal pointing from the other body to body i
  double overlap;///< delta > 0 (m)
  double R_eff;  ///< R* (m): 1/R* = 1/r_i + 1/r_j, r_i for a plane
  double m_eff;  ///< m* (kg): 1/m* = 1/m_i + 1/m_j, m_i for a wall
  Vec3 v_rel;    ///< velocity of i relative to the other body at the contact point (m/s)
};

/// Brings the stored tangential force into the current tangent plane and turns it with the
/// rigid rotation of the contact pair: the part along the new normal is removed and the
/// magnitude restored (the normal's own rotation), then it is turned by the spin of the pair
/// about the normal, d(theta) = dt (w_i + w_j)/2 . n.  The magnitude is preserved, so a
/// contact rotating as a rigid body carries its force unchanged.
inline void rotate_tangential_history(Vec3 &ft, const Vec3 &n, double twist_angle) {
  const double old2 = ft.squaredNorm();
  if (old2 == 0.0)
    return;
  const double inv_old2 = 1.0 / old2; // needs no geometry: computed while the normal is
  const double c = ft.dot(n);
  Vec3 p = ft - c * n;
  p += twist_angle * n.cross(p);
  // |p|^2 = (old2 - c^2)(1 + twist^2) since n x p is orthogonal to p and as long; the magnitude
  // is restored by s = [(1 - e)(1 + t2)]^(-1/2), e = c^2/old2, t2 = twist^2.  The frame turns
  // by a tiny angle per step (e, t2 ~ dtheta^2), where the series below is exact to round-off
  // (next terms 5/16 e^3, 5/16 t2^3 < 1e-15) and keeps divisions and roots off the critical path.
  const double e = c * c * inv_old2, t2 = twist_angle * twist_angle;
  if (e < 1e-5 && t2 < 1e-5)
    ft = p * ((1.0 + e * (0.5 + 0.375 * e)) * (1.0 - t2 * (0.5 - 0.375 * t2)));
  else if (e < 1.0)
    ft = p / std::sqrt((1.0 - e) * (1.0 + t2));
  else // the force lay along the new normal: no tangential direction is left
    ft.setZero();
}

template <class Normal, class Tangential, class Damping = ViscousNormalDamping> struct ContactLaw {
  static constexpr double normal_exponent = Normal::exponent;
  static constexpr bool needs_springs = Normal::needs_springs;

  /// Elastic normal force and stiffness alone (no damping), for the stress servos of the walls.
  static NormalResponse elastic_normal(const PairConstants &c, double overlap, double R_eff) {
    return Normal::response(c, overlap, R_eff);
  }

  /// Force on body i (N).  `ft` is the tangential force history on i, already rotated into
  /// the current tangent plane; it is updated with the increment -k_t v_t dt and capped at
  /// mu F_n (Coulomb); the slip is booked as friction dissipation mu F_n |slip|.
  template <class Tally>
  static Vec3 force(const PairConstants &c, const ContactKinematics &k, double dt, Vec3 &ft, Tally &tally) {
    const NormalResponse nr = Normal::response(c, k.overlap, k.R_eff);
    const double vn = k.v_rel.dot(k.normal);
    const double gamma = Damping::coefficient(c, nr.stiffness, k.m_eff);
    double fn = nr.force - gamma * vn;
    fn = fn > 0.0 ? fn : 0.0; // a contact never pulls
    tally.normal(Normal::energy(nr, k.overlap));
    tally.damping((nr.force - fn) * vn * dt);

    const double kt = Tangential::stiffness(c, nr);
    const Vec3 vt = k.v_rel - vn * k.normal;
    ft -= (kt * dt) * vt;
    const double cap = c.friction * fn;
    const double ft2 = ft.squaredNorm();
    if (ft2 > cap * cap) {
      // Sliding: the spring would stretch by (|F_trial| - cap)/k_t beyond the cap; that part
      // of the increment is slip, done against the Coulomb force cap.
      const double trial = std::sqrt(ft2);
      tally.friction(cap * (trial - cap) / kt);
      ft *= cap / trial;
    }
    if (kt > 0.0)
      tally.tangential(0.5 * ft.squaredNorm() / kt);
    return fn * k.normal + ft;
  }
};

using HertzMindlinLaw = ContactLaw<HertzNormal, MindlinTangential>;
using LinearSpringDashpotLaw = ContactLaw<LinearNormal, LinearTangential>;

} // namespace dem
