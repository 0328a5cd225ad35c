#pragma once
// The DEM engine: particles, walls, a contact law and the velocity Verlet time loop.
//
// Call protocol: add materials (MaterialTable), particles and walls; then step() / run().
// The first step initialises: it derives the pair constants, chooses and checks the time
// step, checks the input packing for overlaps and builds the neighbour lists.  Particles are
// re-ordered in memory at every neighbour rebuild (cell order, for locality): address them
// by their stable id, not by index, across steps.
//
// With settings.wedge_sectors = n > 1 the domain is the periodic wedge 0 <= phi <= 360/n degrees
// about z (PeriodicWedge): particles near a boundary or the axis interact with the images of
// their neighbours (WedgeImages), and a particle that leaves through one boundary is turned back
// in through the other at the next neighbour rebuild, with its contacts (WedgeHistoryCarry).
// Between rebuilds a centre may lie up to half the skin outside the wedge; wrapped_position()
// gives it inside.  particles() holds the owned particles, rows [0, size()); image rows follow.
#include "dem/search/cell_grid.h"
#include "dem/contact/contact_parameters.h"
#include "dem/contact/contact_record.h"
#include "dem/boundaries/cylinder_wall.h"
#include "dem/system/dem_settings.h"
#include "dem/system/energy_book.h"
#include "dem/contact/energy_tally.h"
#include "dem/boundaries/external_boundary.h"
#include "dem/common_names.h"
#include "dem/particles/material.h"
#include "dem/search/neighbour_list.h"
#include "dem/contact/overlap_watch.h"
#include "dem/particles/particle_store.h"
#include "dem/periodic/periodic_wedge.h"
#include "dem/system/phase_timer.h"
#include "dem/boundaries/plane_wall.h"
#include "dem/periodic/wedge_history_carry.h"
#include "dem/periodic/wedge_images.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <algorithm>
#include <vector>

namespace dem {

class DemSystem {
public:
  DemSystem(MaterialTable materials, DemSettings settings);

  /// Adds a sphere of the given material; returns its stable id.  Allowed before the first step.
  std::int64_t add_particle(const Vec3 &x, double radius, int material, const Vec3 &v = Vec3::Zero(),
                            const Vec3 &w = Vec3::Zero());
  /// Adds a wall; returns its index.
  std::size_t add_wall(const PlaneWall &wall);
  /// Adds a body owned outside dem/ (the membrane): see external_boundary.h for the protocol.
  /// Returns its surface index, the j of its recorded contacts: after the walls and the
  /// cylinder wall, n_walls() + has_cylinder_wall() + k for the k-th external boundary.
  std::size_t add_external_boundary(std::shared_ptr<ExternalBoundary> boundary);

  void step();
  void run(std::uint64_t steps);

  const ParticleStore &particles() const { return p_; }
  /// Mutable access for prescribing velocities or positions between steps; positions moved by
  /// more than the skin require invalidate_neighbours().
  ParticleStore &particles() { return p_; }
  void invalidate_neighbours() { rebuild_pending_ = true; }

  /// Sets the cylindrical lateral wall.  Its radial stress acts over the height between the
  /// plane walls bottom_wall and top_wall (the platens), measured along the bottom's normal.
  /// It is reported as wall n_walls() in instability messages.
  void set_cylinder_wall(const CylinderWall &wall, std::size_t bottom_wall, std::size_t top_wall);
  /// Removes the cylindrical wall (a mould taken off once the membrane holds the specimen); only
  /// before any external boundary is added (their surface indices follow the cylinder's).
  void remove_cylinder_wall();
  bool has_cylinder_wall() const { return cylinder_.has_value(); }
  CylinderWall &cylinder_wall() { return cylinder_.value(); }
  const CylinderWall &cylinder_wall() const { return cylinder_.value(); }
  /// Distance between the cylinder wall's platens (m); requires a cylinder wall.
  double specimen_height() const;
  /// Radial stress on the cylinder wall over the wedge's lateral area theta R H (Pa).
  double radial_stress() const { return cylinder_wall().radial_stress(wedge_.angle(), specimen_height()); }

  PlaneWall &wall(std::size_t i) { return walls_.at(i); }
  const PlaneWall &wall(std::size_t i) const { return walls_.at(i); }
  std::size_t n_walls() const { return walls_.size(); }

  /// Switches Cundall local damping (alpha in [0, 1)) between stages, e.g. on for settling.
  void set_local_damping(double alpha);
  /// Zeroes every particle's integrated spin (ParticleStore::rotation; settings.track_rotation).
  void reset_rotations() { std::fill(p_.rotation.begin(), p_.rotation.end(), Vec3::Zero()); }
  /// Changes the Coulomb friction of the material pair (a, b) between stages (e.g. a specimen
  /// densified with a preparation friction, then tested with its own); restitution and
  /// stiffness stay.  Existing tangential forces keep their values until capped at the new
  /// mu F_n; clear_tangential_histories() starts them from zero.
  void set_pair_friction(int a, int b, double mu);
  /// Zeroes every tangential contact history the engine keeps (particle pairs, images, plane
  /// walls, the cylinder): the contacts carry on with their normal forces and rebuild their
  /// tangential springs from now on.  External boundaries own their histories and clear them
  /// themselves.
  void clear_tangential_histories();

  const MaterialTable &materials() const { return materials_; }
  const DemSettings &settings() const { return settings_; }

  double time() const { return time_; }
  std::uint64_t steps_done() const { return steps_; }
  /// The step in use (s); valid after the first step or initialize().
  double time_step() const { return dt_; }
  /// The critical step of the current particles (s): T_R (Hertz) or sqrt(2 m/k) (linear,
  /// two equal spheres: reduced mass m/2).
  double critical_time_step() const;
  double skin() const { return skin_; }
  std::uint64_t neighbour_rebuilds() const { return rebuilds_; }
  const PhaseTimes &phase_times() const { return times_; }

  /// The energy balance; needs settings.track_energy for the accumulated terms.
  EnergyBook energy() const;

  /// Particle-particle contacts now (overlap > 0), each physical contact once, as sorted
  /// (smaller id, larger id).  In a wedge a contact with an image is listed under the two
  /// owners' ids: two particles touching through two different images appear twice, and a
  /// particle touching its own image as (id, id); contact_keys() tells them apart.
  std::vector<std::pair<std::int64_t, std::int64_t>> contact_pairs() const;
  /// A contact of particle a with the copy of particle b turned by R^k (k = 0: b itself), in
  /// the canonical form a < b, or a = b and k <= n - k.
  struct ContactKey {
    std::int64_t a, b;
    int k;
    bool operator<(const ContactKey &o) const { return a != o.a ? a < o.a : b != o.b ? b < o.b : k < o.k; }
    bool operator==(const ContactKey &o) const { return a == o.a && b == o.b && k == o.k; }
  };
  /// Every physical particle-particle contact now, once, sorted.
  std::vector<ContactKey> contact_keys() const;
  /// Mean number of contacts per particle, 2 C / N, each physical contact counted once (a
  /// particle touching its own half-turn image shares that contact with the opposite wedge:
  /// it counts one half).
  double coordination_number() const;
  std::size_t n_contacts() const;        ///< physical particle-particle contacts now (contact_keys())
  std::size_t n_wall_contacts() const;   ///< particle-wall contacts now
  std::size_t n_neighbour_pairs() const { return list_.n_pairs(); }

  /// From now on every force evaluation keeps its contacts and their forces (off: none kept,
  /// and the kernels do no extra work).
  void set_record_contacts(bool on);
  /// The contacts of the last force evaluation, rows as in particles() now; each physical
  /// contact once (a half-turn self contact with half its force, see NeighbourList).
  const ContactRecord &recorded_contacts() const { return record_; }
  /// The stress moment of every owned particle row from the last force evaluation, compression
  /// positive (N m):  M_p = -sum_c (x_c - x_p) (x) f_c  over its contacts c with particles,
  /// images (turned back into the owner's frame) and walls.  The average stress (Pa) of a set
  /// of particles filling a volume V (voids included) is sum_p M_p / V (Love-Weber; for a set in
  /// static equilibrium the sum is symmetric).  Requires set_record_contacts(true) before.
  std::vector<Mat3> particle_stress_moments() const;

  /// Initialises explicitly (the first step does it otherwise).
  void initialize();

  const PeriodicWedge &wedge() const { return wedge_; }
  /// Position of owned particle row i mapped into the wedge (m).
  Vec3 wrapped_position(std::size_t i) const { return wedge_.rotation(wedge_.turn_into(p_.x[i])) * p_.x[i]; }
  std::size_t n_images() const { return images_.size(); }

private:
  void check_input_packing() const;
  void rebuild();
  void turn_into_wedge();
  /// The thread blocks of the pair phase, cut at each rebuild.
  void partition_threads();
  void compute_forces();
  template <class Law> void compute_forces_with();
  template <class Law, class Tally> void compute_forces_impl(Tally &tally);
  // The phases of a force evaluation (compute_forces_impl).
  ContactRecord *reset_forces();
  template <class Law, class Tally>
  void pair_phase(Tally &tally, OverlapWatch &watch, ContactRecord *record, const ParticleView &view, bool search);
  /// The external boundaries' shared searches, by the calling thread; its time in them (s).
  void external_searches(const ParticleView &view, double &seconds);
  void apply_local_damping();
  void check_overlaps(const OverlapWatch &watch) const;

  /// Calls f(surface, index) for every built-in surface: the plane walls (index 0 ..
  /// n_walls() - 1), then the cylinder wall (n_walls()).
  template <class F> void for_each_surface(F f) {
    for (std::size_t w = 0; w < walls_.size(); ++w)
      f(walls_[w], w);
    if (cylinder_)
      f(*cylinder_, walls_.size());
  }
  template <class F> void for_each_surface(F f) const {
    for (std::size_t w = 0; w < walls_.size(); ++w)
      f(walls_[w], w);
    if (cylinder_)
      f(*cylinder_, walls_.size());
  }
  std::size_t n_builtin_surfaces() const { return walls_.size() + (cylinder_ ? 1 : 0); }
  /// "wall 2", "the cylinder wall (wall 3)", "external boundary 0 (surface 4)".
  std::string surface_name(std::size_t index) const;

  MaterialTable materials_;
  DemSettings settings_;
  PairConstantsTable pair_constants_;
  ParticleStore p_;
  std::vector<PlaneWall> walls_;
  std::optional<CylinderWall> cylinder_;
  std::size_t cylinder_bottom_ = 0, cylinder_top_ = 0;
  CellGrid grid_;
  NeighbourList list_;
  std::vector<Vec3> x_ref_;            // positions at the last build
  std::vector<std::uint32_t> new_index_; // old index -> index after the last re-ordering
  std::vector<std::vector<Vec3>> thread_f_, thread_t_; // per-thread force buffers (threads > 1)
  std::vector<OverlapWatch> watches_;
  std::vector<double> thread_search_seconds_; // per thread: its time in the external searches (s)
  std::vector<EnergyTally> thread_energy_;
  std::vector<std::size_t> thread_bounds_; // particle blocks of the threads, cut at rebuilds
  std::vector<std::shared_ptr<ExternalBoundary>> externals_;
  std::vector<const ExternalContact *> external_contacts_; // of the boundary being evaluated (its own)
  std::vector<ExternalReaction> external_reactions_;
  // The external boundaries' forces held between their evaluations (ExternalBoundary::
  // hold_steps): each contact's row, surface (recorded) and force, as evaluated.
  struct HeldExternalForce {
    std::uint32_t row;
    std::size_t index; // the surface index of the record
    SurfaceContact contact;
    Vec3 force, torque;
    double elastic_normal, elastic_tangential; // J
  };
  std::vector<HeldExternalForce> held_external_;
  unsigned int external_since_ = 1;  // steps since the boundaries' last evaluation, this one counted
  unsigned int external_hold_ = 1;   // the steps the last evaluation's forces may act
  bool external_held_valid_ = false; // no rebuild since the last evaluation (the rows are its rows)
  template <class Tally> void apply_held_external_forces(Tally &tally, OverlapWatch &watch, ContactRecord *record);
  bool record_contacts_ = false;
  ContactRecord record_;
  std::vector<ContactRecord> thread_records_;
  PeriodicWedge wedge_;
  WedgeImages images_;
  CellGrid image_grid_;
  WedgeHistoryCarry carry_;
  std::vector<int> turn_of_id_; // turn applied to each particle id at the last rebuild

  bool initialized_ = false, rebuild_pending_ = true;
  bool rolling_ = false; // some pair has rolling friction mu_r > 0: the law with rolling resistance
  double dt_ = 0.0, skin_ = 0.0, time_ = 0.0;
  std::uint64_t steps_ = 0, rebuilds_ = 0;
  std::int64_t next_id_ = 0;
  PhaseTimes times_;
  /// Seconds of the images' work inside the phase being timed (search or forces): moved from
  /// that phase, whose lap includes them, to times_.images.
  void move_to_images(double &phase, double seconds) {
    phase -= seconds;
    times_.images += seconds;
  }
  EnergyBook energy_; // accumulated terms and the elastic energy of the last force evaluation
};

} // namespace dem
