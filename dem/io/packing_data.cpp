#include "dem/io/packing_data.h"

#include "dem/common_names.h"

#include <cmath>

namespace dem {

void PackingData::validate(const std::string &source) const {
  const std::size_t n = positions.size();
  if (radii.size() != n || velocities.size() != spins.size() || (!velocities.empty() && velocities.size() != n))
    throw InputError(source + ": " + std::to_string(n) + " positions, " + std::to_string(radii.size()) + " radii, " +
                     std::to_string(velocities.size()) + " velocities and " + std::to_string(spins.size()) +
                     " spins: must be one radius per position and none or one velocity and spin each");
  for (std::size_t i = 0; i < n; ++i) {
    const bool finite = positions[i].allFinite() && std::isfinite(radii[i]) &&
                        (velocities.empty() || (velocities[i].allFinite() && spins[i].allFinite()));
    if (!finite)
      throw InputError(source + ": particle " + std::to_string(i) + " has a non-finite value");
    require(radii[i] > 0.0, source + ": radius of particle " + std::to_string(i), radii[i], "> 0 (m)");
  }
}

} // namespace dem
