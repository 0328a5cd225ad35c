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
#include "fem/output/membrane_fields.h"

#include <string>

namespace fem {

/// Writes `filename`; `fields`: membrane_fields() of its current state (which refreshed the
/// stress cache at the displacement, so the stresses belong to the displacement written).
void write_membrane_vtu(const Membrane &membrane, const MembraneFields &fields, const std::string &filename);

} // namespace fem
