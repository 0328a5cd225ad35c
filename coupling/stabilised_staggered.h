#pragma once
// Scheme 2, stabilised staggered: the membrane is quasi-static (its inertia is negligible
// against the particles': a node weighs ~3e-5 kg, a 5 mm steel ball 5e-4 kg) and each exchange
// solves its equilibrium with Newton (fem::QuasiStaticSolver) under the vacuum, the platen
// displacements, the averaged contact loads F and the contacts linearised about the state the
// particles left them in, moving on at their mean velocity v over the next interval T:
//   r(u) = f_int(u) + f_p(u) - sum_c N_c [F_c - K_c (u_h(xi_c) - u_h^0(xi_c) - v T)] = 0,
//   K_c = (k_n + gamma_n / T) n n + k_t (I - n n)
// (gamma_n the viscous normal damping: the membrane moving at Delta / T over the interval
// changes the contact's mean viscous force by gamma_n Delta / T; k_t also while the contact
// slides: an under-relaxation), so the membrane moves as it would against particles that go on
// as they went, not as if the contact loads stayed whatever it does (MembraneContacts::take_loads).  Without the springs the latex (E t ~ 420 N/m) is far softer than
// its contacts (~1e5 N/m each): a lagged load moves it by (F - p A)/(E t) per exchange, hundreds
// of times the overlap it came from, and the loads of the next interval overshoot (the
// explicit scheme's instability, at any interval).  With them the membrane's motion per
// exchange is the imbalance over the contact stiffness, what the particles' overlaps can absorb.
// Not re-solved while the membrane balances its new loads to `tolerance` (the out-of-balance
// nodal force, max norm, relative to the largest nodal load) and the platens did not move:
// the membrane then stays put (one residual assembly instead of a Newton solve).
#include "coupling_scheme.h"

#include "fem/solvers/quasi_static_solver.h"

namespace coupling {

class StabilisedStaggered : public CouplingScheme {
public:
  StabilisedStaggered(fem::Membrane &membrane, const fem::NewtonParameters &newton, double tolerance)
      : solver_(membrane, newton), tolerance_(tolerance), absolute_tolerance_(newton.absolute_tolerance) {}
  const char *name() const override { return "stabilised"; }
  bool advance(fem::Membrane &membrane, const fem::MembraneLoads &loads, double interval) override;
  bool repeatable() const override { return true; } // a quasi-static solve from the given state
  double stable_interval(const fem::Membrane &, double) const override;

private:
  fem::QuasiStaticSolver solver_;
  double tolerance_;
  double absolute_tolerance_; // Newton's own (N): the floor of the tolerance set per solve
  double bottom_ = 0.0, top_ = 0.0; // the platen displacements of the last solve (m)
  bool has_solved_ = false;
  dealii::Vector<double> residual_;
};

} // namespace coupling
