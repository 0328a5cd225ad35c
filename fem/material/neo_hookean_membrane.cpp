#include "fem/material/neo_hookean_membrane.h"

#include "fem/membrane/fem_error.h"

#include <cmath>

namespace fem {

NeoHookeanMembrane::NeoHookeanMembrane(double shear_modulus) : mu_(shear_modulus) {
  require(mu_ > 0.0, "neo-Hookean shear modulus", mu_, "> 0 (Pa)");
}

MaterialResponse NeoHookeanMembrane::evaluate(const SymmetricTensor<2, 2> &C) const {
  const double J = determinant(C);
  require_positive_determinant(J);
  const SymmetricTensor<2, 2> Ci = invert(C);
  MaterialResponse r;
  r.stress = mu_ * (dealii::unit_symmetric_tensor<2>() - Ci / J);
  const double f = 2.0 * mu_ / J;
  for (unsigned int a = 0; a < 2; ++a)
    for (unsigned int b = a; b < 2; ++b)
      for (unsigned int c = 0; c < 2; ++c)
        for (unsigned int d = c; d < 2; ++d)
          r.tangent[a][b][c][d] = f * (Ci[a][b] * Ci[c][d] + 0.5 * (Ci[a][c] * Ci[b][d] + Ci[a][d] * Ci[b][c]));
  return r;
}

double NeoHookeanMembrane::thickness_stretch(const SymmetricTensor<2, 2> &C) const {
  return 1.0 / std::sqrt(determinant(C));
}

double NeoHookeanMembrane::energy_density(const SymmetricTensor<2, 2> &C) const {
  return 0.5 * mu_ * (trace(C) + 1.0 / determinant(C) - 3.0);
}

} // namespace fem
