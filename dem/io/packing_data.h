#pragma once
// The particles of a packing as stored in a file: centres and radii, optionally velocities and
// spins (each then one per particle).  Read back by a run as its initial state.
#include "dem/common_names.h"

#include <string>
#include <vector>

namespace dem {

struct PackingData {
  std::vector<Vec3> positions;  ///< centres (m)
  std::vector<double> radii;    ///< m, > 0
  std::vector<Vec3> velocities; ///< m/s: empty, or one per particle
  std::vector<Vec3> spins;      ///< rad/s: empty, or one per particle (given with velocities)

  std::size_t size() const { return positions.size(); }
  bool has_motion() const { return !velocities.empty(); }
  /// Throws InputError naming `source` and the first bad particle: sizes that differ,
  /// non-finite values, r <= 0.
  void validate(const std::string &source) const;
};

} // namespace dem
