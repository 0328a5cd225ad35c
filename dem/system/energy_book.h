#pragma once
// The energy balance of a run.  Stored energies are those of the current state; the others
// are accumulated since the start.  With E_mech = kinetic + elastic + gravity potential,
//   E_mech(t) + dissipated(t) - wall_work(t) = E_mech(0)
// holds up to the integration error: balance_residual() measures it.

namespace dem {

struct EnergyBook {
  double kinetic_translational = 0.0; ///< sum 1/2 m v^2 (J)
  double kinetic_rotational = 0.0;    ///< sum 1/2 I w^2 (J)
  double elastic_normal = 0.0;        ///< stored in normal contact springs (J)
  double elastic_tangential = 0.0;    ///< stored in tangential springs (J)
  double gravity_potential = 0.0;     ///< -sum m g.x (J)
  double friction_dissipated = 0.0;   ///< Coulomb sliding (J)
  double damping_dissipated = 0.0;    ///< viscous contact damping (J)
  double local_damping_dissipated = 0.0; ///< Cundall local damping (J)
  double rolling_dissipated = 0.0;    ///< rolling resistance, sum -M_r . w_rel dt (J)
  double wall_work = 0.0;             ///< work done on the particles by moving walls (J)

  double kinetic() const { return kinetic_translational + kinetic_rotational; }
  double mechanical() const { return kinetic() + elastic_normal + elastic_tangential + gravity_potential; }
  double dissipated() const {
    return friction_dissipated + damping_dissipated + local_damping_dissipated + rolling_dissipated;
  }
  /// Constant in an exact integration: E_mech + dissipated - wall_work.
  double balance() const { return mechanical() + dissipated() - wall_work; }
};

} // namespace dem
