#pragma once
// The incompressible neo-Hookean membrane with tension-field (wrinkling) relaxation: a membrane
// without bending stiffness cannot carry compression -- it wrinkles instead -- so the energy is
// replaced by its relaxed envelope (Pipkin 1986, Steigmann 1990).
//
// Principal stretches.  C (2x2, orthonormal frame) has eigenvalues c1 >= c2 > 0, c_i = l_i^2,
//   c1,2 = m +- d,  m = (C00 + C11)/2,  d = sqrt(((C00 - C11)/2)^2 + C01^2),  J = det C = c1 c2,
// and eigenprojections (Sylvester's formula, for d > 0)
//   P1 = (C - c2 I) / (c1 - c2) = I/2 + (C - m I) / (2 d),  P2 = I - P1.
// Only c1, d = (c1 - c2)/2 and J are used: no cancellation in m - d, one square root.
// The neo-Hookean W = mu/2 (c1 + c2 + 1/(c1 c2) - 3) has the principal stresses
//   S_i = 2 dW/dc_i = mu (1 - 1/(J c_i)),   S1 - S2 = mu (c1 - c2)/(J c1 c2) >= 0,
// so the minor stress S2 = mu (1 - c1/J^2) is negative exactly when c1 c2^2 < 1, i.e.
// l2 < l1^-1/2: the natural width of the sheet in uniaxial tension l1.
//
// Relaxed energy W_rel (J/m^3), three states:
//   taut      J^2 >= c1 (S2 >= 0):              W_rel = W
//   wrinkled  c1 > 1, J^2 < c1 (l2 < l1^-1/2):   W_rel = W_u(c1) = min over c2 of W
//                                                        = mu/2 (c1 + 2 c1^-1/2 - 3)
//   slack     c1 <= 1:                          W_rel = 0
// Wrinkled: the sheet is in uniaxial tension along n1 at its natural width, the excess width
// taken up by wrinkles, so
//   S_rel  = 2 dW_u/dc1 dc1/dC = s(c1) P1,   s = mu (1 - c1^-3/2)   (dc1/dC = P1),
// equal to the taut S1 and S2 = 0 on the boundary c2 = c1^-1/2, and s(1) = 0 at the slack
// boundary: S_rel is continuous, W_rel is C1.  The tangent CC = 2 dS/dC needs the derivative
// of the eigenprojection, dP1 = (P1 dC P2 + P2 dC P1)/(c1 - c2) (from the perturbed
// eigenvector dn1 = n2 (n2 . dC n1)/(c1 - c2)):
//   CC_rel = 2 s' P1 (x) P1 + 2 s/(c1 - c2) X,   2 s' = 3 mu c1^-5/2,
//   X_abcd = 1/2 (P1_ac P2_bd + P1_ad P2_bc + P2_ac P1_bd + P2_ad P1_bc),
// the second term the stiffness of the wrinkle direction against rotation (in-plane shear).
// It is well defined: a wrinkled state has c2 < c1^-1/2 < c1, so c1 - c2 > c1 - c1^-1/2
// = c1 (1 - c1^-3/2) > 0, and s/(c1 - c2) < mu / c1 stays bounded as c1 -> 1.
//
// Regularisation.  W_rel has no stiffness across the wrinkles (CC_rel_2222 = 0) and none at
// all when slack, which leaves the Newton tangent singular (an axial line of wrinkled nodes,
// a slack patch).  The material is therefore
//   W_eps = (1 - eps) W_rel + eps W,   eps = regularisation,
// exactly the neo-Hookean when taut, and in a relaxed state keeping the fraction eps of the
// neo-Hookean's stress and stiffness: the minor principal stress is eps S2 (the
// neo-Hookean's compression scaled by eps; S_rel and the neo-Hookean S share their
// eigenvectors), the smallest stiffness eps times the taut one.  eps = 1e-3 keeps the
// residual compression at 0.1% of what the plain neo-Hookean carries and multiplies the
// tangent's condition number by ~1e3, harmless for the direct LU; a Newton step that turns a
// wrinkled point taut overshoots by up to 1/eps, which the line search's halvings absorb
// (Membrane/Newton/Maximum line search halvings).  eps lies between two failures on the
// shortened sleeve of the unit tests (TensionField.ShortenedSleeve...; 4 x 8 Q2 cells, 5-10%
// shortening, eight pressures and load-step counts, 40 Newton iterations and 30 halvings per
// load step): eps = 1e-2 stalls Newton in two cases on a near-singular tangent (full steps of
// ~1 m), eps = 1e-4 in five (overshoots of 1e4, stalled line searches); 1e-3 converges in all
// eight, with at most 16 halvings.
//
// Thickness stretch of the relaxed state: taut l3 = 1/(l1 l2); wrinkled l3 = l1^-1/2 (the
// material strip has stretches l1, l1^-1/2, l1^-1/2); slack l3 = 1 (stress free).  It is
// continuous across both boundaries.
#include "fem/material/membrane_material.h"
#include "fem/material/neo_hookean_membrane.h"

namespace fem {

enum class WrinklingState { taut, wrinkled, slack };

class TensionFieldNeoHookeanMembrane final : public MembraneMaterial {
public:
  /// Fraction of the neo-Hookean kept in relaxed states (see the header comment).
  static constexpr double default_regularisation = 1e-3;
  /// A state counts as taut while the neo-Hookean's minor stress S2 >= -taut_tolerance mu:
  /// the stress-free reference state C = I (+ round-off ~1e-16) is on the boundary of all
  /// three states and must take the taut tangent, else the first Newton step from rest would
  /// be 1/eps too long (and the explicit stepper's critical step sqrt(1/eps) too long).  The
  /// stress jump this leaves at the taut/wrinkled boundary is below taut_tolerance mu.
  static constexpr double taut_tolerance = 1e-12;

  explicit TensionFieldNeoHookeanMembrane(double shear_modulus,
                                          double regularisation = default_regularisation);
  MaterialResponse evaluate(const SymmetricTensor<2, 2> &C) const override;
  double thickness_stretch(const SymmetricTensor<2, 2> &C) const override;
  double energy_density(const SymmetricTensor<2, 2> &C) const override;
  /// Which of the three states C is in.
  WrinklingState state(const SymmetricTensor<2, 2> &C) const;

private:
  struct Principal {
    double m, d;  ///< the eigenvalues of C are m +- d
    double c1, J; ///< c1 = m + d, J = det C
  };
  static Principal principal(const SymmetricTensor<2, 2> &C);
  static WrinklingState classify(const Principal &p);

  NeoHookeanMembrane taut_; ///< W, and the regularising part in relaxed states
  double mu_;               ///< shear modulus (Pa)
  double eps_;              ///< regularisation, in [0, 1)
};

} // namespace fem
