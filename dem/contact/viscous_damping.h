#pragma once
// Viscous normal damping F_d = -gamma v_n with gamma = eta sqrt(m* S_n): for the linear law
// gamma is the classic 2 zeta sqrt(m* k_n); for Hertz it grows as delta^(1/4) (Tsuji et al.
// 1992), which makes the restitution independent of the impact speed.  eta is calibrated to the
// requested restitution (restitution.h).
#include "dem/contact/contact_parameters.h"

#include <cmath>

namespace dem {

struct ViscousNormalDamping {
  static double coefficient(const PairConstants &c, double normal_stiffness, double m_eff) {
    return c.damping * std::sqrt(m_eff * normal_stiffness);
  }
};

} // namespace dem
