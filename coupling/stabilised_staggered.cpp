#include "stabilised_staggered.h"

#include <chrono>
#include <cmath>
#include <limits>

namespace coupling {

ExchangeReport StabilisedStaggered::advance(fem::Membrane &membrane, const fem::MembraneLoads &loads, double) {
  // Kept as it is while it balances the new loads: the out-of-balance nodal force (one residual
  // assembly, the springs relaxed where the membrane is) below the tolerance times the largest
  // nodal load.  (Comparing the loads with those of the last solve instead froze a membrane that
  // the last solve had left off equilibrium: the contacts' loads of an interval repeat.)
  const auto start = std::chrono::steady_clock::now();
  ExchangeReport r;
  const bool same_platens = has_solved_ && loads.bottom_displacement == bottom_ && loads.top_displacement == top_;
  if (same_platens && loads.nodal_forces.size() > 0) {
    membrane.set_loads(loads);
    membrane.assemble_residual(membrane.displacement(), residual_);
    if (residual_.linfty_norm() < tolerance_ * loads.nodal_forces.linfty_norm()) {
      ++skipped_;
      return r;
    }
  }
  r.iterations = solver_.solve(loads).iterations;
  bottom_ = loads.bottom_displacement, top_ = loads.top_displacement;
  has_solved_ = true;
  ++solves_;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

double StabilisedStaggered::stable_interval(const fem::Membrane &, double) const {
  return std::numeric_limits<double>::infinity();
}

} // namespace coupling
