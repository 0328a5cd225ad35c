#include "fem/material/st_venant_kirchhoff_membrane.h"

#include "fem/membrane/fem_error.h"

#include <algorithm>
#include <cmath>

namespace fem {

StVenantKirchhoffMembrane::StVenantKirchhoffMembrane(double E, double nu)
    : lambda_(E * nu / (1.0 - nu * nu)), mu_(E / (2.0 * (1.0 + nu))), nu_(nu) {
  require(E > 0.0, "St Venant-Kirchhoff Young's modulus", E, "> 0 (Pa)");
  require(nu >= 0.0 && nu < 1.0, "St Venant-Kirchhoff Poisson's ratio", nu, "in [0, 1)");
}

MaterialResponse StVenantKirchhoffMembrane::evaluate(const SymmetricTensor<2, 2> &C) const {
  require_positive_determinant(determinant(C));
  const SymmetricTensor<2, 2> I = dealii::unit_symmetric_tensor<2>();
  const SymmetricTensor<2, 2> E = 0.5 * (C - I);
  MaterialResponse r;
  r.stress = lambda_ * trace(E) * I + 2.0 * mu_ * E;
  r.tangent = lambda_ * outer_product(I, I) + 2.0 * mu_ * dealii::identity_tensor<2>();
  return r;
}

double StVenantKirchhoffMembrane::thickness_stretch(const SymmetricTensor<2, 2> &C) const {
  // S_33 = 0 in 3-D SVK: E_33 = -nu/(1-nu) (E_11 + E_22); lambda_3 = sqrt(1 + 2 E_33).
  const double E33 = -nu_ / (1.0 - nu_) * 0.5 * (trace(C) - 2.0);
  return std::sqrt(std::max(0.0, 1.0 + 2.0 * E33));
}

double StVenantKirchhoffMembrane::energy_density(const SymmetricTensor<2, 2> &C) const {
  const SymmetricTensor<2, 2> E = 0.5 * (C - dealii::unit_symmetric_tensor<2>());
  return 0.5 * lambda_ * trace(E) * trace(E) + mu_ * (E * E);
}

} // namespace fem
