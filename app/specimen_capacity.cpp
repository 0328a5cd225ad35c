#include "specimen_capacity.h"

#include "entry_error.h"
#include "specimen_packing.h"

#include "dem/packing/size_distribution.h"

#include <cmath>
#include <sstream>

namespace app {

namespace {
constexpr double pi = 3.14159265358979323846;
// The densest packing of equal spheres, FCC: 1 - pi / (3 sqrt 2).
constexpr double fcc_porosity = 0.2595;

// The sphere-size entries that set the largest diameter, for the messages.
const char *size_entries(const ParticleParameters &p) {
  return p.size_kind == SizeKind::uniform ? "Particles/Maximum diameter" : "Particles/Diameters";
}

std::string metres(double x) {
  std::ostringstream s;
  s.precision(4);
  s << x << " m";
  return s.str();
}
} // namespace

void check_specimen_capacity(const TriaxialParameters &prm) {
  if (prm.particles.source == PackingSource::file)
    return;
  const GeometryParameters &g = prm.geometry;
  const dem::SizeDistribution sizes = size_distribution(prm.particles);
  const double d = sizes.max_diameter(), r = 0.5 * d, R = g.radius, H = g.height;
  const unsigned int n = g.n_sectors();
  const double half = 0.5 * g.wedge_angle();
  std::ostringstream s;
  s.precision(4);

  require_entry(H >= d, "Geometry/Height", H,
                ">= the largest diameter " + metres(d) + " (" + size_entries(prm.particles) + ")");
  if (n == 1) {
    require_entry(R >= r, "Geometry/Radius", R,
                  ">= the largest radius " + metres(r) + " (" + size_entries(prm.particles) + ")");
  } else if (R < r * (1.0 + 1.0 / std::sin(half))) {
    const char *entry = g.wedge_angle_deg > 0.0 ? "Geometry/Wedge angle" : "Geometry/Number of sectors";
    s << entry << " = " << (g.wedge_angle_deg > 0.0 ? g.wedge_angle_deg : static_cast<double>(n)) << ": a "
      << 360.0 / n << " degree wedge of Geometry/Radius = " << R << " m cannot hold a sphere of diameter "
      << d << " m (the largest of " << size_entries(prm.particles)
      << "): clear of its own periodic images a sphere lies at least r / sin(theta/2) = "
      << r / std::sin(half) << " m from the axis, so the radius must be >= r (1 + 1/sin(theta/2)) = "
      << r * (1.0 + 1.0 / std::sin(half)) << " m; ";
    if (R >= 2.0 * r)
      s << "this radius allows at most Geometry/Number of sectors = "
        << static_cast<unsigned int>(std::floor(pi / std::asin(r / (R - r)))) << "";
    else
      s << "this radius allows the full cylinder only (Geometry/Number of sectors = 1)";
    throw EntryError(entry, s.str());
  }

  const double porosity =
      prm.particles.source == PackingSource::lattice ? fcc_porosity : prm.particles.porosity;
  const double spheres = (1.0 - porosity) * half * R * R * H / sizes.mean_volume();
  if (spheres > max_spheres) {
    s << "Geometry/Radius = " << R << " m, Geometry/Height = " << H << " m: the " << 360.0 / n
      << " degree wedge would take about " << spheres
      << " spheres of the Particles size distribution (mean volume " << sizes.mean_volume()
      << " m^3) at porosity " << porosity << ", above the limit of " << max_spheres
      << " spheres per run (~8 GB, days of stepping): choose a smaller specimen, larger spheres or a "
         "narrower "
         "wedge (Geometry/Number of sectors)";
    throw EntryError("Geometry/Radius", s.str());
  }
}

} // namespace app
