#pragma once
// A staggered scheme of the DEM-membrane coupling: how the membrane advances over one
// coupling interval under the loads the particles gave it over the last one.
//
// Call protocol (MembraneBoundary, every m DEM steps = one interval of length T = m dt):
//  1. the DEM has done m steps against the membrane moving linearly from the state of the
//     exchange before the last to that of the last one (SurfaceQueries::update(u0, u1, T));
//  2. advance(membrane, loads, T): `loads` holds the vacuum pressure, the platen displacements
//     (the edges follow the platens), the contact reactions averaged over the interval
//     (impulse / time, MembraneContacts::take_loads) and the contacts linearised at their
//     last state (springs relaxed where the membrane keeps the contacts as they are while the
//     particles go on at their mean velocity); on return
//     membrane.displacement() is the state the DEM moves the membrane to over the next
//     interval;
//  3. the boundary hands the new state to the surface (update(u1, u2, T)) and the DEM goes on.
// The geometry is interpolated in time, not frozen: a frozen membrane would jump by its whole
// motion at each exchange, and every contact's overlap with it (a few micrometres at 80 kPa)
// by as much at once; moving linearly it is continuous, with a velocity the contacts see.  The
// price is a lag of one interval, which the interval sweep measures.
// A scheme throws CouplingInstability when it cannot advance (fem::ConvergenceError turned into
// it by the boundary, which names the step and time).
#include "fem/membrane/membrane.h"

#include <string>

namespace coupling {


class CouplingScheme {
public:
  virtual ~CouplingScheme() = default;
  virtual const char *name() const = 0;
  /// See the protocol above.  `interval` (s) is the time the loads were gathered over and the
  /// time the next interval lasts.  Returns false when the membrane was left as it was (it
  /// balances its loads already).
  virtual bool advance(fem::Membrane &membrane, const fem::MembraneLoads &loads, double interval) = 0;
  /// Whether advance may be called again for the same interval, the membrane's displacement
  /// reset to the interval's start, with other loads (the boundary re-solves with the nodes
  /// that outran the speed limit held): true for a scheme that keeps no state of the interval.
  virtual bool repeatable() const = 0;
  /// The longest interval (s) over which the scheme stays stable with contacts of normal
  /// stiffness up to `contact_stiffness` (N/m) on the membrane; infinity if unbounded.
  virtual double stable_interval(const fem::Membrane &membrane, double contact_stiffness) const = 0;
};

} // namespace coupling
