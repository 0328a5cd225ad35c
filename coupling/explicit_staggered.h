#pragma once
// Scheme 1, staggered explicit: the membrane is an explicit dynamic body (lumped mass, mass
// damping, central differences: fem::ExplicitDynamicSolver) sub-cycled over the interval under
// the averaged contact loads, held constant.  Its nodes are light (rho t h^2 ~ 3e-5 kg for
// latex 0.3 mm thick, h = 1 cm) and the contacts stiff, and the contact loads lag by an
// interval: a node on contacts of stiffness k oscillates at omega = sqrt(k / m_node), and the
// lagged load makes the exchange unstable once omega T exceeds about 1 (the loads of an
// interval then overshoot by more than they correct).  stable_interval() returns 0.5 / omega.
#include "coupling_scheme.h"

#include "fem/solvers/explicit_dynamic_solver.h"

#include <memory>

namespace coupling {

class ExplicitStaggered : public CouplingScheme {
public:
  explicit ExplicitStaggered(const fem::ExplicitParameters &parameters) : parameters_(parameters) {}
  const char *name() const override { return "explicit"; }
  bool advance(fem::Membrane &membrane, const fem::MembraneLoads &loads, double interval) override;
  bool repeatable() const override { return false; } // its membrane velocity has advanced
  double stable_interval(const fem::Membrane &membrane, double contact_stiffness) const override;

private:
  fem::ExplicitParameters parameters_;
  std::unique_ptr<fem::ExplicitDynamicSolver> solver_;
  double critical_ = 0.0;            // the membrane's own critical step (s)
  unsigned int since_critical_ = 0;  // exchanges since it was computed
};

} // namespace coupling
