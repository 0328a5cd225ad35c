#pragma once
// Incompressible neo-Hookean membrane under plane stress.
//   W = mu/2 (I1 - 3), I1 = tr C + 1/J, J = det C = (lambda1 lambda2)^2, lambda3^2 = 1/J,
// so the through-thickness stretch is eliminated by incompressibility (t = t0 / (l1 l2)).
//   S  = 2 dW/dC = mu (I - J^-1 C^-1)
//   CC = 2 dS/dC = 2 mu J^-1 (C^-1 (x) C^-1 + II_{C^-1}),
//   II_{C^-1}_abcd = 1/2 (Cinv_ac Cinv_bd + Cinv_ad Cinv_bc)   (= -dC^-1/dC)
// Check (long tube, hoop stretch l, axial stretch 1): sigma_hoop = l^2 S_hoop = mu (l^2 - l^-2),
// p R = sigma t with R = l R0, t = t0 / l gives p = (mu t0 / R0)(1 - l^-4).
#include "fem/material/membrane_material.h"

namespace fem {

class NeoHookeanMembrane final : public MembraneMaterial {
public:
  explicit NeoHookeanMembrane(double shear_modulus);
  MaterialResponse evaluate(const SymmetricTensor<2, 2> &C) const override;
  double thickness_stretch(const SymmetricTensor<2, 2> &C) const override;
  double energy_density(const SymmetricTensor<2, 2> &C) const override;

private:
  double mu_; ///< shear modulus (Pa), mu = E / 3
};

} // namespace fem
