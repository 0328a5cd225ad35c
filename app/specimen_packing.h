#pragma once
// The initial packing of the wedge specimen, from Particles/Source: a seeded random packing
// (PackingGenerator in the WedgeRegion), an FCC lattice, or a CSV/HDF5 file.
#include "triaxial_parameters.h"

#include "dem/io/packing_data.h"
#include "dem/packing/size_distribution.h"

namespace app {

/// The height (m) of the mould the packing is made in: Geometry/Height, or for a generated
/// packing that Preparation/Method = compaction brings to Preparation/Target porosity, the
/// height that compaction at a fixed radius brings down to Geometry/Height,
/// H (1 - n_target) / (1 - n_generated).
double mould_height(const TriaxialParameters &prm);

/// The radius (m) of the mould the packing starts in: Geometry/Radius, or under the membrane
/// the packing file's outer extent max(rho + r) where a sphere reaches past R by more than the
/// input overlap limit (a packing a membrane let bulge, e.g. the final packing of a membrane
/// run): the mould, a stress servo in the consolidation, then closes on it to sigma_3.
double mould_radius(const TriaxialParameters &prm, const dem::PackingData &packing);

/// The size distribution of Particles (classes by number or mass, or a uniform range).
dem::SizeDistribution size_distribution(const ParticleParameters &p);

/// Throws common::InputError naming the entry (or the file and the particle) when the packing
/// cannot be made or does not fit the specimen.
dem::PackingData specimen_packing(const TriaxialParameters &prm);

} // namespace app
