#pragma once
// St Venant-Kirchhoff membrane under plane stress (S_33 = 0 eliminates E_33):
//   S = lambda' tr(E) I + 2 mu E,  E = (C - I)/2,  lambda' = 2 lambda mu / (lambda + 2 mu)
//     = E nu / (1 - nu^2),  mu = E / (2 (1 + nu));   CC = lambda' I (x) I + 2 mu II.
// Only sensible for moderate strains (it softens in compression); kept as the linear-elastic
// reference for small-strain checks.
#include "fem/material/membrane_material.h"

namespace fem {

class StVenantKirchhoffMembrane final : public MembraneMaterial {
public:
  StVenantKirchhoffMembrane(double youngs_modulus, double poissons_ratio);
  MaterialResponse evaluate(const SymmetricTensor<2, 2> &C) const override;
  double thickness_stretch(const SymmetricTensor<2, 2> &C) const override;
  double energy_density(const SymmetricTensor<2, 2> &C) const override;

private:
  double lambda_; ///< plane-stress Lame constant lambda' (Pa)
  double mu_;     ///< shear modulus (Pa)
  double nu_;     ///< Poisson's ratio, for the thickness change
};

} // namespace fem
