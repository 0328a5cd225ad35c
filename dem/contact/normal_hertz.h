#pragma once
// Hertz normal force between elastic spheres:
//   F_n = 4/3 E* sqrt(R*) delta^(3/2),  S_n = dF_n/d(delta) = 2 E* a,  a = sqrt(R* delta),
//   stored energy U = 8/15 E* sqrt(R*) delta^(5/2) = 2/5 F_n delta.
#include "dem/contact/contact_parameters.h"

#include <cmath>

namespace dem {

struct NormalResponse {
  double force;     ///< elastic normal force (N), >= 0
  double stiffness; ///< tangent stiffness dF/d(delta) (N/m)
  double contact_radius; ///< a (m); 0 for laws without a contact area
};

struct HertzNormal {
  static constexpr double exponent = 1.5; ///< F ~ delta^p, used to calibrate the damping
  static constexpr bool needs_springs = false;

  static NormalResponse response(const PairConstants &c, double overlap, double R_eff) {
    const double a = std::sqrt(R_eff * overlap);
    return {4.0 / 3.0 * c.E_eff * a * overlap, 2.0 * c.E_eff * a, a};
  }
  static double energy(const NormalResponse &n, double overlap) { return 0.4 * n.force * overlap; }
};

} // namespace dem
