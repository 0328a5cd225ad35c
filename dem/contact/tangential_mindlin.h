#pragma once
// Mindlin no-slip tangential stiffness k_t = 8 G* a with a = sqrt(R* delta) the Hertz contact
// radius.  Used incrementally: dF_t = -k_t dxi, so a stiffness change with the overlap only
// affects later increments (the Mindlin-Deresiewicz simplification used by Thornton/TRUBAL).
#include "dem/contact/normal_hertz.h"

namespace dem {

struct MindlinTangential {
  static double stiffness(const PairConstants &c, const NormalResponse &n) { return 8.0 * c.G_eff * n.contact_radius; }
};

} // namespace dem
