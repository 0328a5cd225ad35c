#pragma once
// The settings of the DEM-membrane coupling (MembraneBoundary), without deal.II: the app's
// parameter declarations read their defaults from here.
namespace coupling {

enum class SchemeKind { stabilised, explicit_dynamic };

/// The automatic hold of the membrane contacts' forces (CouplingParameters::contact_hold): at
/// most this fraction of the same period (the physical specimen: 4 steps of its ~260, which
/// moves the default example's means over 1-3% strain by <= 3.3e-4, eps_v 1.8e-3, against
/// evaluating every step, a round-off control <= 4.5e-4, and cuts the contacts' time by ~63%;
/// README, "The membrane test") ...
inline constexpr double automatic_hold_fraction = 1.0 / 60.0;
/// ... and at most zeta T / (2 pi), zeta the contacts' least damping ratio: the held force lags
/// by half the hold, which takes omega h dt / 4 off the damping ratio, here at most zeta / 4.
inline constexpr double automatic_hold_damping_share = 0.25;

struct CouplingParameters {
  SchemeKind scheme = SchemeKind::stabilised;
  /// DEM steps per exchange; 0 = automatic: a twentieth of the period of a particle on a
  /// membrane contact, 2 pi sqrt(m / k_n), capped by the scheme's stable interval.
  unsigned int interval = 0;
  /// DEM steps the membrane contacts' forces are held between their evaluations (the
  /// particle-membrane contacts only; the particles' own every step); 0 = automatic (see
  /// automatic_hold_fraction), at most the interval; 1 = every step.
  unsigned int contact_hold = 0;
  /// The stabilised scheme re-solves the membrane only when it is out of balance with its new
  /// loads by more than this (relative to the largest nodal load, max norm) or the platens moved.
  double resolve_tolerance = 1e-3;
  /// Largest membrane motion in one interval, as a fraction of the largest contact overlap.
  double max_motion_fraction = 0.5;
  /// The fastest a membrane node moves radially (m/s), as the servo walls' speed limit: an
  /// exchange that would move a node towards or away from the axis by more than
  /// approach_speed * T has its whole increment scaled back to that (the next exchanges carry
  /// on from there; the platens' edge values stay exact): the vacuum draws the membrane onto a
  /// specimen at most this fast.
  double approach_speed = 0.15;
  /// Every membrane node gets the support spring k* = p A_node / (0.1 r) (relaxed where it is),
  /// not only those whose contacts hold them with less (sum_c N_I(xi_c) k_c < k*).  For contacts
  /// sparser than the nodes: a contact is one point spring on its cell's nodes and holds one
  /// combination of them only, the others having no stiffness in a membrane without tension
  /// (no bending stiffness).  The membrane mounted just touching Thornton's FCC array (16
  /// contacts of vanishing overlap on 56 nodes) otherwise had a singular tangent: Newton
  /// increments of 0.35 m, the line search failing.  Off by default: on the tiny specimen's
  /// dense contacts it slowed the membrane enough to lower sigma_radial in shear by ~2-3%.
  bool support_every_node = false;
  /// sigma_radial (and the band's Love-Weber stresses) are measured on the cells whose reference
  /// centres lie within this fraction of the height about mid-height (at least the middle row
  /// or, with an even number of rows, the middle two): away from the platens, whose
  /// sealed edges carry the vacuum on the strips no sphere presses.  0.5: the middle half.
  double measured_height_fraction = 0.5;
  /// The membrane is mounted stretched axially by this factor (its stress-free length is the
  /// specimen's height over it).  1: mounted slack-free.  (Stretched by 1.15, the tension kept
  /// the tiny test specimen creeping under the membrane, its unbalanced force ratio at 0.018
  /// against 0.007 unstretched.)
  double axial_prestretch = 1.0;
};

} // namespace coupling
