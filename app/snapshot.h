#pragma once
// One snapshot of the specimen for results_NNNNN.h5 (results_file.h): the particles, their
// contacts of the last force evaluation, and the membrane, as plain arrays in SI units.
//
// Particles (N, sorted by id): positions wrapped into the wedge, their velocity, spin and net
// force (N, of the last step) turned with them.  Contacts (M, as the force kernels recorded
// them, each physical contact once): the particle ids (the second -1 for a contact with a
// surface), the surface index (-1 between particles; else 0 the bottom platen, 1 the top one, 2
// the lateral boundary: the rigid cylinder or the membrane), the contact point, the unit normal
// (towards the first particle), the normal and tangential force on the first particle, whether
// it slides (|f_t| >= mu |f_n| (1 - 1e-9), mu of the pair), and its branch: from the first
// particle's centre to the second's (its image across the periodic plane, in the first's
// frame), or to the contact point on a surface, for drawing the contact network.  Vectors and
// points of a contact are in the frame its first particle is wrapped into.  The particles'
// `rotation` is their integrated spin since their stage began (ParticleStore::rotation).
#include "dem/system/dem_system.h"
#include "triaxial/profiles.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace app {

struct Snapshot {
  double time = 0.0;
  std::uint64_t step = 0;
  std::string stage;
  std::size_t history_row = 0; ///< the history row it was taken at (0-based)

  std::vector<std::int64_t> id;
  std::vector<double> position, radius, velocity, spin, force, rotation; // N x 3 (radius: N)

  std::vector<std::int64_t> contact_ids, surface, sliding;                   // M x 2, M, M (0/1)
  std::vector<double> point, normal, normal_force, tangential_force, branch; // M x 3 (branch: 2M x 3)

  // The membrane (none: empty): nodes (K x 3), quadrilaterals (Q x 4 node indices).
  std::vector<double> node_position, node_displacement, contact_pressure; // K x 3, K x 3, K
  std::vector<std::int64_t> quads;
  std::vector<double> stretch_1, stretch_2; // Q

  // The profiles (triaxial/profiles.h; none: empty), and the membrane's mean radial displacement
  // (m) at each height bin's middle (membrane runs).
  triaxial::Profile height, radial;
  std::vector<double> membrane_radial_displacement;
  std::vector<double> height_area; ///< the membrane's cross-section of each height bin (m^2)
  double membrane_radius = 0.0;    ///< the membrane's mean distance from the axis (m)

  std::size_t n_particles() const { return id.size(); }
  std::size_t n_contacts() const { return surface.size(); }
  std::size_t n_nodes() const { return contact_pressure.size(); }
  std::size_t n_quads() const { return stretch_1.size(); }
};

/// The particles and the contacts recorded at the last step (DemSystem::set_record_contacts);
/// `surface_material(j)`: the material of recorded surface j (a wall, the cylinder, an external
/// boundary), for the friction that decides sliding.
Snapshot particle_snapshot(const dem::DemSystem &sys,
                           const std::function<int(std::size_t)> &surface_material);

} // namespace app
