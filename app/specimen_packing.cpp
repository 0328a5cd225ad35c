#include "specimen_packing.h"

#include "packing_file.h"
#include "packing_overlaps.h"

#include "common/error.h"
#include "dem/packing/fcc_lattice.h"
#include "dem/packing/packing_generator.h"
#include "dem/packing/wedge_region.h"
#include "dem/system/dem_settings.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

namespace app {

dem::SizeDistribution size_distribution(const ParticleParameters &p) {
  if (p.size_kind == SizeKind::uniform)
    return dem::SizeDistribution::uniform(p.min_diameter, p.max_diameter);
  return p.basis == FractionBasis::mass ? dem::SizeDistribution::by_mass(p.diameters, p.fractions)
                                        : dem::SizeDistribution::by_number(p.diameters, p.fractions);
}

namespace {

dem::PackingData generated(const TriaxialParameters &prm,
                           const std::shared_ptr<const dem::WedgeRegion> &region) {
  dem::PackingSpec spec;
  spec.region = region;
  spec.sizes = size_distribution(prm.particles);
  spec.target_porosity = prm.particles.porosity;
  spec.seed = prm.numerics.seed;
  spec.threads = static_cast<int>(prm.numerics.threads);
  dem::Packing packing;
  try {
    packing = dem::PackingGenerator(spec).run();
  } catch (const common::InputError &e) {
    // The generator speaks of its own spec ("target porosity"); the user set Particles entries.
    std::ostringstream s;
    s << "Particles/Source = generation at Particles/Porosity = " << prm.particles.porosity
      << " in the Geometry wedge failed: " << e.what();
    throw common::InputError(s.str());
  }
  dem::PackingData p;
  p.positions = packing.centres;
  p.radii = packing.radii;
  return p;
}

// FCC with the cube axis vertical and a site on the z axis: the lattice is then invariant under
// quarter turns about z, so it is periodic in a wedge of 90, 180 or 360 degrees.  A site at
// distance rho from the axis is 2 rho sin(theta/2) from its own image: closer than 2 r, it would
// overlap it, so such sites (on the axis) are left out.  Sites on the boundary phi = theta are
// the images of those on phi = 0 and are left out too.
dem::PackingData lattice(const TriaxialParameters &prm, const dem::WedgeRegion &region) {
  const double r = 0.5 * prm.particles.diameters.front(), theta = prm.geometry.wedge_angle();
  const unsigned int n = prm.geometry.n_sectors();
  if (n != 1 && n != 2 && n != 4)
    throw common::InputError(
        "Particles/Source = lattice needs Geometry/Number of sectors 1, 2 or 4 (an FCC lattice is "
        "periodic under quarter turns about its cube axis only); it is " +
        std::to_string(n));
  const double eps = 1e-9 * r;
  dem::PackingData p;
  for (const common::Vec3 &x : dem::FccLattice(r).fill_box(
           region.lower_corner(), region.upper_corner(), common::Vec3(0, 0, region.lower_corner().z() + r))) {
    const double phi = std::atan2(x.y(), x.x()), rho = std::hypot(x.x(), x.y());
    const bool inside_wedge = n == 1 || (phi >= -eps && phi < theta - eps);
    const bool clear_of_images = n == 1 || 2.0 * rho * std::sin(0.5 * theta) >= 2.0 * r - eps;
    if (inside_wedge && clear_of_images && region.gap(x, r) >= -eps) {
      p.positions.push_back(x);
      p.radii.push_back(r);
    }
  }
  return p;
}

dem::PackingData from_file(const std::string &path, const TriaxialParameters &prm) {
  const dem::PackingData p = read_packing_file(path);
  // A sphere may straddle the periodic planes (its image covers the other side), not a wall:
  // r <= z <= H - r and, in a rigid cylinder, rho + r <= R, up to the overlap the DEM accepts in
  // an input packing (a packing saved under stress touches its walls with the contact overlaps;
  // the DEM then checks every overlap against the same limit).  Under the membrane the lateral
  // surface is the membrane's: a packing it let bulge past R starts in a mould fitted to it
  // (mould_radius).
  const double R = prm.geometry.radius, H = prm.geometry.height;
  const double allowance = dem::DemSettings().input_overlap_limit;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const common::Vec3 &x = p.positions[i];
    const double r = p.radii[i], eps = allowance * r, rho = std::hypot(x.x(), x.y());
    const bool radial = !prm.lateral.membrane() && rho + r > R + eps;
    if (radial || x.z() - r < -eps || x.z() + r > H + eps) {
      std::ostringstream s;
      s << path << ": particle " << i << " (" << packing_row(path, i) << ") at (" << x.x() << ", " << x.y()
        << ", " << x.z() << ") m crosses the " << (radial ? "cylinder" : "platens")
        << " of the specimen (Geometry): ";
      if (radial)
        s << "it reaches rho + r = " << rho + r << " m; set Geometry/Radius to at least that";
      else
        s << "it spans z = " << x.z() - r << " to " << x.z() + r << " m; set Geometry/Height to at least "
          << x.z() + r << " m, with every sphere above z = 0";
      throw common::InputError(s.str());
    }
  }
  check_packing_overlaps(path, p, allowance);
  return p;
}

} // namespace

double mould_height(const TriaxialParameters &prm) {
  const PreparationParameters &p = prm.preparation;
  const bool compacted_to_target = p.method == PreparationMethod::compaction && p.target_porosity > 0.0;
  if (prm.particles.source != PackingSource::generation || !compacted_to_target)
    return prm.geometry.height;
  return prm.geometry.height * (1.0 - p.target_porosity) / (1.0 - prm.particles.porosity);
}

double mould_radius(const TriaxialParameters &prm, const dem::PackingData &packing) {
  // Past R by more than the overlap an input packing may have with its walls (a packing saved
  // under stress touches them with its contact overlaps): the mould is fitted to it.
  const double R = prm.geometry.radius, allowance = dem::DemSettings().input_overlap_limit;
  double outer = R;
  bool beyond = false;
  if (prm.lateral.membrane() && prm.particles.source == PackingSource::file)
    for (std::size_t i = 0; i < packing.size(); ++i) {
      const double reach = std::hypot(packing.positions[i].x(), packing.positions[i].y()) + packing.radii[i];
      outer = std::max(outer, reach);
      beyond = beyond || reach > R + allowance * packing.radii[i];
    }
  return beyond ? outer : R;
}

dem::PackingData specimen_packing(const TriaxialParameters &prm) {
  const auto region = std::make_shared<const dem::WedgeRegion>(prm.geometry.radius, 0.0, mould_height(prm),
                                                               static_cast<int>(prm.geometry.n_sectors()));
  switch (prm.particles.source) {
  case PackingSource::lattice:
    return lattice(prm, *region);
  case PackingSource::file:
    return from_file(prm.particles.file, prm);
  case PackingSource::generation:
    break;
  }
  return generated(prm, region);
}

} // namespace app
