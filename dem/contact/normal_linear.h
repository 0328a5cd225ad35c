#pragma once
// Linear normal spring: F_n = k_n delta, U = 1/2 k_n delta^2.
#include "dem/contact/normal_hertz.h"

namespace dem {

struct LinearNormal {
  static constexpr double exponent = 1.0;
  static constexpr bool needs_springs = true;

  static NormalResponse response(const PairConstants &c, double overlap, double /*R_eff*/) {
    return {c.k_n * overlap, c.k_n, 0.0};
  }
  static double energy(const NormalResponse &n, double overlap) { return 0.5 * n.force * overlap; }
};

} // namespace dem
