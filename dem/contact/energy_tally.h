#pragma once
// Per-contact energy bookkeeping.  The force kernels are templated on the tally: NoEnergyTally
// compiles to nothing, so a run that does not ask for energies pays nothing for them.

namespace dem {

struct EnergyTally {
  double elastic_normal = 0.0;      ///< J, stored at the current configuration
  double elastic_tangential = 0.0;  ///< J, |F_t|^2 / (2 k_t)
  double damping_dissipated = 0.0;  ///< J, accumulated this step
  double friction_dissipated = 0.0; ///< J, accumulated this step
  double wall_work = 0.0;           ///< J, work of moving walls on the particles this step
  double rolling_dissipated = 0.0;  ///< J, rolling resistance -M_r . w_rel dt, this step

  void normal(double e) { elastic_normal += e; }
  void tangential(double e) { elastic_tangential += e; }
  void damping(double e) { damping_dissipated += e; }
  void friction(double e) { friction_dissipated += e; }
  void wall(double e) { wall_work += e; }
  void rolling(double e) { rolling_dissipated += e; }
  EnergyTally &operator+=(const EnergyTally &o) {
    elastic_normal += o.elastic_normal;
    elastic_tangential += o.elastic_tangential;
    damping_dissipated += o.damping_dissipated;
    friction_dissipated += o.friction_dissipated;
    wall_work += o.wall_work;
    rolling_dissipated += o.rolling_dissipated;
    return *this;
  }
  /// Scales every term (a contact that counts for a fraction of itself).
  void scale(double s) {
    elastic_normal *= s;
    elastic_tangential *= s;
    damping_dissipated *= s;
    friction_dissipated *= s;
    wall_work *= s;
    rolling_dissipated *= s;
  }
};

struct NoEnergyTally {
  void normal(double) {}
  void tangential(double) {}
  void damping(double) {}
  void friction(double) {}
  void wall(double) {}
  void rolling(double) {}
  NoEnergyTally &operator+=(const NoEnergyTally &) { return *this; }
  void scale(double) {}
};

} // namespace dem
