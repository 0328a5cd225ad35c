#include "fem/material/tension_field_neo_hookean.h"

#include "fem/membrane/fem_error.h"

#include <cmath>

namespace fem {

TensionFieldNeoHookeanMembrane::TensionFieldNeoHookeanMembrane(double shear_modulus, double regularisation)
    : taut_(shear_modulus), mu_(shear_modulus), eps_(regularisation) {
  require(eps_ >= 0.0 && eps_ < 1.0, "tension-field regularisation", eps_, "in [0, 1)");
}

TensionFieldNeoHookeanMembrane::Principal
TensionFieldNeoHookeanMembrane::principal(const SymmetricTensor<2, 2> &C) {
  const double m = 0.5 * (C[0][0] + C[1][1]), h = 0.5 * (C[0][0] - C[1][1]);
  const double d = std::sqrt(h * h + C[0][1] * C[0][1]);
  return {m, d, m + d, determinant(C)};
}

WrinklingState TensionFieldNeoHookeanMembrane::classify(const Principal &p) {
  // S2 = mu (1 - c1 / J^2) >= -taut_tolerance mu.
  if (p.c1 <= (1.0 + taut_tolerance) * p.J * p.J)
    return WrinklingState::taut;
  return p.c1 > 1.0 ? WrinklingState::wrinkled : WrinklingState::slack;
}

WrinklingState TensionFieldNeoHookeanMembrane::state(const SymmetricTensor<2, 2> &C) const {
  return classify(principal(C));
}

MaterialResponse TensionFieldNeoHookeanMembrane::evaluate(const SymmetricTensor<2, 2> &C) const {
  MaterialResponse r = taut_.evaluate(C); // throws MaterialBreakdown unless det C > 0
  const Principal p = principal(C);
  const WrinklingState s = classify(p);
  if (s == WrinklingState::taut)
    return r;
  r.stress *= eps_;
  r.tangent *= eps_;
  if (s == WrinklingState::slack)
    return r;

  // Wrinkled: S_rel = sigma P1, CC_rel = 3 mu c1^-5/2 P1 (x) P1 + 2 sigma/(c1 - c2) X, with
  // c1 - c2 = 2 d > 0 (header): two divisions and a square root beyond the classification.
  const double half_inv_d = 0.5 / p.d, c1_m52 = 1.0 / (p.c1 * p.c1 * std::sqrt(p.c1));
  // P1 and P2 as plain arrays: the 4th-order loop below reads them 90 times.
  const double P1_00 = 0.5 + half_inv_d * (C[0][0] - p.m), P1_01 = half_inv_d * C[0][1];
  const double P1[2][2] = {{P1_00, P1_01}, {P1_01, 1.0 - P1_00}};
  const double P2[2][2] = {{1.0 - P1_00, -P1_01}, {-P1_01, P1_00}};
  const double w = 1.0 - eps_;
  const double sigma = mu_ * (1.0 - c1_m52 * p.c1);
  const double axial = w * 3.0 * mu_ * c1_m52, rotation = w * sigma * half_inv_d;
  for (unsigned int a = 0; a < 2; ++a)
    for (unsigned int b = a; b < 2; ++b) {
      r.stress[a][b] += w * sigma * P1[a][b];
      for (unsigned int c = 0; c < 2; ++c)
        for (unsigned int d = c; d < 2; ++d)
          r.tangent[a][b][c][d] +=
              axial * P1[a][b] * P1[c][d] + rotation * (P1[a][c] * P2[b][d] + P1[a][d] * P2[b][c] +
                                                        P2[a][c] * P1[b][d] + P2[a][d] * P1[b][c]);
    }
  return r;
}

double TensionFieldNeoHookeanMembrane::thickness_stretch(const SymmetricTensor<2, 2> &C) const {
  const Principal p = principal(C);
  switch (classify(p)) {
  case WrinklingState::taut:
    return 1.0 / std::sqrt(p.J);
  case WrinklingState::wrinkled:
    return 1.0 / std::sqrt(std::sqrt(p.c1)); // l1^-1/2
  case WrinklingState::slack:
    break;
  }
  return 1.0;
}

double TensionFieldNeoHookeanMembrane::energy_density(const SymmetricTensor<2, 2> &C) const {
  const double W = taut_.energy_density(C);
  const Principal p = principal(C);
  switch (classify(p)) {
  case WrinklingState::taut:
    return W;
  case WrinklingState::wrinkled:
    return (1.0 - eps_) * 0.5 * mu_ * (p.c1 + 2.0 / std::sqrt(p.c1) - 3.0) + eps_ * W;
  case WrinklingState::slack:
    break;
  }
  return eps_ * W;
}

} // namespace fem
