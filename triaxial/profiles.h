#pragma once
// Profiles of the specimen along its height and its radius: how the boundaries make it
// non-uniform.  Per bin (compression positive, SI):
//   porosity     1 - V_solid / V_bin, each sphere's volume split among the bins its parts lie in:
//                by planes exactly (spherical caps), by cylinders to ~1e-7 of its volume (its
//                discs' intersections with the circle, integrated along the axis)
//   coordination the mean number of particle contacts of the particles whose centres lie in it
//   sigma_zz, sigma_rr, sigma_tt  the Love-Weber stress of those particles over V_bin (their
//                stress moments, DemSystem::particle_stress_moments, in cylindrical components
//                at each particle's centre: e_r . M e_r, e_theta . M e_theta, M_zz)
//   q            sigma_zz - (sigma_rr + sigma_tt) / 2
//   rotation     the mean |int w dt| of those particles (ParticleStore::rotation; rad)
//   particles    how many centres lie in it
// Height bins split [z_low, z_high] (the platens) into equal slices, each of the cross-section
// given (the membrane's bulge makes them differ); radial bins split [0, R] into annuli of equal
// width over the height, the outermost reaching out to the farthest sphere.  A particle whose
// centre lies beyond the first or last edge counts in that bin.  Needs the contacts of the last
// step recorded.
#include "dem/system/dem_system.h"

#include <vector>

namespace triaxial {

struct Profile {
  std::vector<double> low, high; ///< the bins' edges (m): z, or the distance from the axis
  std::vector<double> volume;    ///< m^3, of the wedge
  std::vector<double> porosity, coordination, sigma_zz, sigma_rr, sigma_tt, q, rotation, particles;
  std::size_t size() const { return low.size(); }
};

/// The volume (m^3) of a sphere of radius r centred at height zc below the plane z (exact).
double sphere_volume_below(double zc, double r, double z);
/// The volume (m^3) of a sphere of radius r centred at distance rho from the axis within radius
/// R (its discs' intersections with the circle of radius R, integrated along the axis).
double sphere_volume_within(double rho, double r, double R);

/// `area[k]`: the wedge's cross-section (m^2) of height bin k, area.size() bins.
Profile height_profile(const dem::DemSystem &sys, double z_low, double z_high,
                       const std::vector<double> &area);
/// `bins` annuli out to the lateral boundary's radius R (m), between the platens.
Profile radial_profile(const dem::DemSystem &sys, unsigned int bins, double R, double z_low, double z_high);

} // namespace triaxial
