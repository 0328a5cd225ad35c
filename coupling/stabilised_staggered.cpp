#include "stabilised_staggered.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace coupling {

bool StabilisedStaggered::advance(fem::Membrane &membrane, const fem::MembraneLoads &loads, double) {
  // Kept as it is while it balances the new loads: the out-of-balance nodal force (one residual
  // assembly at the present state, springs included) below the tolerance times the largest
  // nodal load.  (Comparing the loads with those of the last solve instead froze a membrane that
  // the last solve had left off equilibrium: the contacts' loads of an interval repeat.)
  const bool same_platens = has_solved_ && loads.bottom_displacement == bottom_ && loads.top_displacement == top_;
  if (same_platens && loads.nodal_forces.size() > 0) {
    membrane.set_loads(loads);
    membrane.assemble_residual(membrane.displacement(), residual_);
    if (residual_.linfty_norm() < tolerance_ * loads.nodal_forces.linfty_norm()) {
      return false;
    }
  }
  // Newton stops once |r| (L2, so also its max norm) is a tenth of the re-solve tolerance:
  // tighter balance is lost at the next exchange, whose loads differ by the particles' motion
  // anyway (measured: one iteration per exchange instead of two).
  solver_.set_absolute_tolerance(std::max(absolute_tolerance_, 0.1 * tolerance_ * loads.nodal_forces.linfty_norm()));
  solver_.solve(loads);
  bottom_ = loads.bottom_displacement, top_ = loads.top_displacement;
  has_solved_ = true;
  return true;
}

double StabilisedStaggered::stable_interval(const fem::Membrane &, double) const {
  return std::numeric_limits<double>::infinity();
}

} // namespace coupling
