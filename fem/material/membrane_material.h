#pragma once
// Hyperelastic membrane materials in step-44 style: a material maps the surface right
// Cauchy-Green tensor C (2x2, in an orthonormal frame of the reference tangent plane) to the
// second Piola-Kirchhoff stress S = 2 dW/dC and the tangent CC = 4 d2W/dC dC.  W is the strain
// energy per reference volume; the assembly multiplies by the reference thickness t0.
#include "fem/membrane/membrane_parameters.h"

#include <deal.II/base/symmetric_tensor.h>

#include <memory>

namespace fem {

using dealii::SymmetricTensor;

struct MaterialResponse {
  SymmetricTensor<2, 2> stress;  ///< S (Pa), 2nd Piola-Kirchhoff, plane stress
  SymmetricTensor<4, 2> tangent; ///< CC = 2 dS/dC (Pa)
};

class MembraneMaterial {
public:
  virtual ~MembraneMaterial() = default;
  /// S and CC at C. Throws MaterialBreakdown when det C <= 0 (a collapsed element).
  virtual MaterialResponse evaluate(const SymmetricTensor<2, 2> &C) const = 0;
  /// Thickness stretch lambda_3 = t / t0 at C (plane stress: from S_33 = 0).
  virtual double thickness_stretch(const SymmetricTensor<2, 2> &C) const = 0;
  /// Strain energy per reference volume W(C) (J/m^3), for energy checks.
  virtual double energy_density(const SymmetricTensor<2, 2> &C) const = 0;
};

/// Throws MaterialBreakdown unless J = det C is positive and finite.
void require_positive_determinant(double J);

/// The one registration point from MaterialParameters::model to an implementation.
std::unique_ptr<MembraneMaterial> make_material(const MaterialParameters &parameters);

} // namespace fem
