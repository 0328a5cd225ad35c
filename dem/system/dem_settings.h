#pragma once
// Run-wide settings of the DEM engine, validated by DemSystem.
#include "dem/common_names.h"

namespace dem {

enum class ContactModel {
  hertz_mindlin,        ///< Hertz normal + Mindlin no-slip tangential + viscous damping
  linear_spring_dashpot ///< linear k_n, k_t + viscous damping
};

struct DemSettings {
  ContactModel contact_model = ContactModel::hertz_mindlin;
  Vec3 gravity = Vec3::Zero();   ///< m/s^2
  /// Verlet skin (m); 0 selects 0.1 times the largest diameter.
  double skin = 0.0;
  /// The automatic step is this factor times the critical step; (0, 1].
  double time_step_factor = 0.2;
  /// A user step (s); 0 selects the automatic one.  A step above the critical one is refused
  /// unless force_time_step is set.
  double time_step = 0.0;
  bool force_time_step = false;
  /// Cundall local non-viscous damping alpha in [0, 1): dF = -alpha |F| sgn(v) per component.
  double local_damping = 0.0;
  /// Book the energy balance every step (costs a little; off by default).
  bool track_energy = false;
  /// Integrate each particle's spin into ParticleStore::rotation (a pass over the spins a step;
  /// off by default).
  bool track_rotation = false;
  /// A contact overlap above this fraction of the smaller radius stops the run as unstable.
  double overlap_limit = 0.1;
  /// The largest overlap, as a fraction of the smaller radius, accepted in an input packing.
  double input_overlap_limit = 0.02;
  /// Threads for the force and integration loops; results are deterministic for a given count.
  int threads = 1;
  /// The domain is the periodic wedge 0 <= phi <= 360/n degrees about the z axis, n >= 1; the
  /// default 1 is no periodicity (a full cylinder, or any non-wedge scene), at no cost.
  int wedge_sectors = 1;
};

} // namespace dem
