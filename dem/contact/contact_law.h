#pragma once
// A contact law composed at compile time from a normal part, a tangential stiffness, a
// normal damping part and an optional rolling resistance.  The same law serves particle-particle, particle-wall and (later)
// particle-membrane contacts: it sees only the contact geometry (normal, overlap, effective
// radius and mass) and the relative velocity, never what the other body is.
#include "dem/contact/energy_tally.h"
#include "dem/contact/normal_hertz.h"
#include "dem/contact/normal_linear.h"
#include "dem/contact/tangential_linear.h"
#include "dem/contact/tangential_mindlin.h"
#include "dem/common_names.h"
#include "dem/contact/viscous_damping.h"

#include <cmath>

namespace dem {

/// What a contact law needs to know about one contact.
struct ContactKinematics {
  Vec3 normal;   ///< unit normal pointing from the other body to body i
  double overlap;///< delta > 0 (m)
  double R_eff;  ///< R* (m): 1/R* = 1/r_i + 1/r_j, r_i for a plane
  double m_eff;  ///< m* (kg): 1/m* = 1/m_i + 1/m_j, m_i for a wall
  Vec3 v_rel;    ///< velocity of i relative to the other body at the contact point (m/s)
  double r_i = 0.0; ///< lever arm of i (m): the force acts at -r_i n from i's centre
  double r_j = 0.0; ///< lever arm of the other body (m), at +r_j n from its centre; 0 for a surface
  // Read by a rolling-resistance part only: the kernels fill them for such a law alone (the
  // initial values of an unread member are dead stores, removed by the compiler).
  Vec3 w_rel = Vec3::Zero(); ///< w_i - w_j (rad/s); w_i for a surface
  double I_eff = 0.0;        ///< I* (kg m^2): 1/I* = 1/I_i + 1/I_j, I_i for a surface (I = 2/5 m r^2)
};

/// What a contact law returns: the force on i (the other body takes -force) and the torques
/// on i and on the other body (N, N m): torque_i + couple on i, torque_j - couple on the other.
/// The couple of a rolling part is kept apart from the torques of the force, and added by the
/// kernels only for a law with rolling (Law::has_rolling): so a pair with mu_r = 0 adds +0 to
/// exactly the same sums as the law without rolling, and the trajectory is the same bit for
/// bit (a sum torque_i + couple would let the compiler fuse the multiply-adds of the force
/// torque differently: -march=native contracts a*b + c into one FMA).  For a surface torque_j
/// is not used.
struct ContactResult {
  Vec3 force;
  Vec3 torque_i;             ///< -r_i n x force
  Vec3 torque_j;             ///< -r_j n x force
  Vec3 couple = Vec3::Zero(); ///< rolling resistance on i (N m); unread without a rolling part
  // The contact's linearisation at this step, for a scheme that linearises it (an external
  // body's ExternalReaction): what the law computed on its way, not asked of it again (three
  // square roots of an external contact's evaluation).  The pair kernels do not read them.
  double normal_stiffness = 0.0;     ///< elastic dF_n/d(delta) (N/m)
  double tangential_stiffness = 0.0; ///< k_t (N/m)
  double normal_damping = 0.0;       ///< gamma of F_d = -gamma v_n (N s/m)
};

// The kernels call a law from three places; returning the torques too, its body grew enough
// for GCC to keep it out of line: a call per contact, and a product -r n x F that can no
// longer be fused (FMA) with the kernel's sum.  Forced inline, as it was inlined before.
#if defined(__GNUC__)
#define DEM_CONTACT_INLINE inline __attribute__((always_inline))
#else
#define DEM_CONTACT_INLINE inline
#endif

/// No rolling resistance: adds nothing and costs nothing (the law's `if constexpr` drops it).
struct NoRolling {
  static constexpr bool active = false;
};

/// Rolling resistance as a constant directional torque (Ai, Chen, Rotter & Ooi 2011, model A):
///   M_r = -mu_r R* F_n w_rel / |w_rel|  on i, -M_r on the other body,
/// with mu_r the pair's rolling friction (PairConstants::rolling_friction, dimensionless) and F_n
/// the normal force after damping (N).  Model A has no rest state: a constant torque that flips
/// with the sign of the spin drives a resting sphere back and forth every step (chatter).  So
/// |M_r| is capped at I* |w_rel| / dt, the torque that stops the relative spin within one step
/// (d w_rel/dt = M_r (1/I_i + 1/I_j) = M_r / I*): at rest the torque is only what holds it
/// there.  Dissipates -M_r . w_rel dt less the work of its own change of the spin, >= 0
/// (booked as rolling dissipation, see add()).  A pair with
/// mu_r = 0, or a contact without relative spin, adds nothing, not even -0.
struct ConstantTorqueRolling {
  static constexpr bool active = true;

  template <class Tally>
  DEM_CONTACT_INLINE static void add(const PairConstants &c, const ContactKinematics &k, double fn, double dt,
                                     ContactResult &res, Tally &tally) {
    const double w2 = k.w_rel.squaredNorm();
    if (!(c.rolling_friction > 0.0 && w2 > 0.0))
      return;
    const double w = std::sqrt(w2);
    const double limit = c.rolling_friction * k.R_eff * fn; // N m
    const double stop = k.I_eff * w / dt;                   // N m, stops w_rel within dt
    const double magnitude = limit < stop ? limit : stop;
    res.couple = (-magnitude / w) * k.w_rel;
    // Its work over the step it acts in, while it changes w_rel by magnitude dt / I* (the two
    // half kicks): magnitude (|w_rel| - magnitude dt / (2 I*)) dt.  Booked as M_r . w_rel dt
    // alone, a capped torque (one that stops the spin, 1/2 I* w_rel^2 of kinetic energy) would
    // count twice that, and a packing at rest, capped on most contacts, would drift its books.
    tally.rolling(magnitude * (w - 0.5 * magnitude * dt / k.I_eff) * dt);
  }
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

template <class Normal, class Tangential, class Damping = ViscousNormalDamping, class Rolling = NoRolling>
struct ContactLaw {
  static constexpr double normal_exponent = Normal::exponent;
  static constexpr bool needs_springs = Normal::needs_springs;
  /// Reads w_rel and I_eff of the kinematics: the kernels fill them only then.
  static constexpr bool has_rolling = Rolling::active;

  /// Elastic normal force and stiffness alone (no damping), for the stress servos of the walls.
  static NormalResponse elastic_normal(const PairConstants &c, double overlap, double R_eff) {
    return Normal::response(c, overlap, R_eff);
  }

  /// Force on body i (N) and the torques (N m).  `ft` is the tangential force history on i,
  /// already rotated into the current tangent plane; it is updated with the increment
  /// -k_t v_t dt and capped at mu F_n (Coulomb); the slip is booked as friction dissipation
  /// mu F_n |slip|.  The force acts at the contact point, -r_i n from i and +r_j n from the
  /// other body: torques -r_i n x F on i and -r_j n x F on the other (which takes -F); the
  /// rolling part, if any, sets the couple (from the normal force after damping).
  template <class Tally>
  DEM_CONTACT_INLINE static ContactResult force(const PairConstants &c, const ContactKinematics &k, double dt,
                                                Vec3 &ft, Tally &tally) {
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
    ContactResult res;
    // The rolling part (it branches) comes before the torques: the products -r n x F then meet
    // the kernels' sums in one basic block, which the compiler fuses (FMA) with or without
    // rolling alike (GCC fuses a multiply and an add only within a block).
    if constexpr (Rolling::active)
      Rolling::add(c, k, fn, dt, res, tally);
    res.force = fn * k.normal + ft;
    const Vec3 nxf = k.normal.cross(res.force);
    res.torque_i = -(k.r_i * nxf);
    res.torque_j = -(k.r_j * nxf);
    res.normal_stiffness = nr.stiffness;
    res.tangential_stiffness = kt;
    res.normal_damping = gamma;
    return res;
  }
};

using HertzMindlinLaw = ContactLaw<HertzNormal, MindlinTangential>;
using LinearSpringDashpotLaw = ContactLaw<LinearNormal, LinearTangential>;

namespace detail {
template <class Law, class Rolling> struct WithRolling;
template <class N, class T, class D, class R0, class Rolling> struct WithRolling<ContactLaw<N, T, D, R0>, Rolling> {
  using type = ContactLaw<N, T, D, Rolling>;
};
} // namespace detail
/// `Law` with its rolling part replaced by `Rolling`.
template <class Law, class Rolling> using WithRolling = typename detail::WithRolling<Law, Rolling>::type;

} // namespace dem
