#pragma once
// The deformed membrane as a .vtu file (ParaView: "Warp By Vector" with `displacement`),
// written through deal.II's DataOut with the curved (manifold) geometry.  Fields:
//   displacement (m, nodal vector)
//   stretch_1, stretch_2    principal in-plane stretches (cell averages)
//   thickness               t = t0 lambda_3 (m)
//   stress_1, stress_2      principal Cauchy membrane stresses sigma_i = lambda_i^2 S_i / J (Pa)
//   contact_pressure        the particles' contact pressure (Pa): the nodal one of
//                           membrane_fields.h interpolated and averaged over the cell
#include "fem/membrane/membrane.h"

#include <string>

namespace fem {

/// Writes `filename`; `contact_forces`: the particles' contact forces per raw dof (N), or empty.
/// Refreshes the stress cache at the current displacement first (one residual assembly), so
/// the stresses belong to the displacement written.
void write_membrane_vtu(Membrane &membrane, const std::string &filename,
                        const dealii::Vector<double> &contact_forces);

} // namespace fem
