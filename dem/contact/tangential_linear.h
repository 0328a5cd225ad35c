#pragma once
// Linear tangential spring of constant stiffness k_t (N/m), used incrementally.
#include "dem/contact/normal_hertz.h"

namespace dem {

struct LinearTangential {
  static double stiffness(const PairConstants &c, const NormalResponse & /*n*/) { return c.k_t; }
};

} // namespace dem
