#include "explicit_staggered.h"

#include <algorithm>
#include <cmath>

namespace coupling {

bool ExplicitStaggered::advance(fem::Membrane &membrane, const fem::MembraneLoads &loads, double interval) {
  fem::MembraneLoads held = loads;
  held.springs.clear(); // the contacts act through their lagged loads only
  membrane.set_loads(held);
  if (!solver_)
    solver_ = std::make_unique<fem::ExplicitDynamicSolver>(membrane, parameters_);
  // The membrane's stiffness changes slowly with its stretch: its critical step is refreshed
  // every 50 exchanges (an assembly of the tangent each).
  if (critical_ == 0.0 || ++since_critical_ >= 50) {
    critical_ = solver_->critical_time_step();
    since_critical_ = 0;
  }
  const double limit = parameters_.safety_factor * critical_;
  const unsigned int n = static_cast<unsigned int>(std::max(1.0, std::ceil(interval / limit)));
  solver_->set_time_step(interval / n);
  solver_->advance(n);
  return true;
}

double ExplicitStaggered::stable_interval(const fem::Membrane &membrane, double contact_stiffness) const {
  // The lightest node with the stiffest contact: omega = sqrt(k / m_node).
  double m_node = std::numeric_limits<double>::infinity();
  for (const double m : membrane.lumped_mass())
    if (m > 0.0)
      m_node = std::min(m_node, m);
  return contact_stiffness > 0.0 ? 0.5 / std::sqrt(contact_stiffness / m_node)
                                 : std::numeric_limits<double>::infinity();
}

} // namespace coupling
