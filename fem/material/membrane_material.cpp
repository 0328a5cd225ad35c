#include "fem/material/membrane_material.h"

#include "fem/membrane/fem_error.h"
#include "fem/material/neo_hookean_membrane.h"
#include "fem/material/st_venant_kirchhoff_membrane.h"
#include "fem/material/tension_field_neo_hookean.h"

#include <cmath>
#include <sstream>

namespace fem {

void require_positive_determinant(double J) {
  if (J > 0.0 && std::isfinite(J))
    return;
  std::ostringstream s;
  s << "membrane material: det C = " << J << " <= 0 (collapsed or inverted element)";
  throw MaterialBreakdown(s.str());
}

std::unique_ptr<MembraneMaterial> make_material(const MaterialParameters &p) {
  p.validate();
  switch (p.model) {
  case MaterialModel::tension_field_neo_hookean:
    return std::make_unique<TensionFieldNeoHookeanMembrane>(p.shear_modulus());
  case MaterialModel::neo_hookean:
    return std::make_unique<NeoHookeanMembrane>(p.shear_modulus());
  case MaterialModel::st_venant_kirchhoff:
    return std::make_unique<StVenantKirchhoffMembrane>(p.youngs_modulus, p.poissons_ratio);
  }
  throw InputError("Membrane/Material/Model: unknown model");
}

} // namespace fem
