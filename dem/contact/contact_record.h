#pragma once
// The contacts of one force evaluation with their forces, kept only on request (stress
// averages, contact-force statistics): a run that does not ask stores nothing, and the force
// kernels pay one predictable branch per contact.
#include "dem/common_names.h"

#include <cstdint>
#include <vector>

namespace dem {

/// One contact as the force kernel saw it.  Particle-particle: rows i and j (j may be an image
/// row), force `force` on i (N) and -force on j, unit `normal` from j to i; the contact point is
/// x_i - arm_i n = x_j + arm_j n with arm = r - overlap/2 (m), so that arm_i + arm_j = |x_i - x_j|.
/// Particle-wall: j is the wall's index (n_walls() for the cylinder wall), `normal` from the
/// wall to i, arm_j = 0.
struct RecordedContact {
  std::uint32_t i, j;
  bool wall;
  Vec3 force, normal;
  double arm_i, arm_j;
};

using ContactRecord = std::vector<RecordedContact>;

} // namespace dem
