#pragma once
// The unbalanced force ratio of a DEM state: mean_i |F_i| / mean_c |f_c|, the mean net force on
// a particle over the mean contact force (particle and wall contacts) of the last step (local
// damping included in F_i); -> 0 at equilibrium.  Needs the contacts of that step recorded
// (DemSystem::set_record_contacts).
#include "dem/system/dem_system.h"

namespace triaxial {

/// NaN without recorded contacts.
double unbalanced_force_ratio(const dem::DemSystem &sys);

} // namespace triaxial
