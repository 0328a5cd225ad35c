#pragma once
// Overlapping spheres in an input packing file (a particle listed twice, a file assembled by
// hand), found before the DEM is built so that the message names the file and its lines; the
// DEM's own check (DemSystem::initialize) knows particle numbers only.  Pairs across the
// periodic planes of the wedge are left to that check.
#include "dem/io/packing_data.h"

#include <string>

namespace app {

/// Throws common::InputError naming `path`, both particles and their rows (packing_row) for the
/// first pair whose overlap r_i + r_j - |x_i - x_j| exceeds limit * min(r_i, r_j) (limit: the
/// DEM's input_overlap_limit, a fraction of the smaller radius).  Cell grid of cell size 2 r_max:
/// O(N).
void check_packing_overlaps(const std::string &path, const dem::PackingData &packing, double limit);

} // namespace app
