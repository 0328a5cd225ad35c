#pragma once
// Explicit dynamics of the membrane: M a + alpha M v + r(u) = 0 with the lumped mass M,
// mass-proportional damping alpha (1/s) and the residual r of the shared assembly (internal
// forces + follower pressure - point forces).  Central differences with half-step velocities:
//   v^{n+1/2} = [(1 - alpha dt/2) v^{n-1/2} - dt M^-1 r(u^n)] / (1 + alpha dt/2),
//   u^{n+1}   = u^n + dt v^{n+1/2},
// then the constraints are imposed on u (platen values, periodic images) and v (homogeneous).
// Stability: dt <= (2/omega_max)(sqrt(1 + xi^2) - xi), xi = alpha / (2 omega_max); omega_max is
// bounded from above by Gershgorin on M^-1 K (K the tangent at the current state):
//   omega_max^2 <= max_i sum_j |K_ij| / M_i,
// a guaranteed bound, so the reported step is safe (if somewhat conservative).
#include "fem/membrane/membrane.h"

#include <deal.II/lac/vector.h>

namespace fem {

class ExplicitDynamicSolver {
public:
  /// Starts at rest from the membrane's current displacement, with dt = safety * critical.
  ExplicitDynamicSolver(Membrane &membrane, const ExplicitParameters &parameters);

  /// The critical step (s) at the membrane's current state and loads (assembles K once).
  double critical_time_step();
  double time_step() const { return dt_; }
  /// Sets dt (s); must be in (0, critical_time_step()].
  void set_time_step(double dt);
  /// Advances n steps; the membrane's displacement is updated in place.
  void advance(unsigned int n_steps = 1);

  double time() const { return time_; }
  const dealii::Vector<double> &velocity() const { return velocity_; }
  double kinetic_energy() const;
  /// |r(u^n)| (N) of the last step: the out-of-balance force.
  double residual_norm() const { return residual_norm_; }

private:
  Membrane &membrane_;
  ExplicitParameters parameters_;
  double dt_ = 0.0;
  double time_ = 0.0;
  double residual_norm_ = 0.0;
  dealii::Vector<double> velocity_, residual_;
};

} // namespace fem
