#include "unbalanced_force.h"

#include <cmath>

namespace triaxial {

double unbalanced_force_ratio(const dem::DemSystem &sys) {
  const dem::ParticleStore &ps = sys.particles();
  double net = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    net += ps.f[i].norm();
  net /= static_cast<double>(ps.size());
  double contact_force = 0.0;
  for (const dem::RecordedContact &c : sys.recorded_contacts())
    contact_force += c.force.norm();
  const std::size_t contacts = sys.recorded_contacts().size();
  const double mean_contact_force = contacts > 0 ? contact_force / static_cast<double>(contacts) : 0.0;
  return mean_contact_force > 0.0 ? net / mean_contact_force : std::nan("");
}

} // namespace triaxial
