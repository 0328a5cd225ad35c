#pragma once
// A body owned outside dem/ that the particles touch (the membrane of the coupling), as a
// surface (surface.h) that DemSystem asks for its contacts inside every force evaluation.
//
// Call protocol (DemSystem, add_external_boundary):
//  * each step, before the neighbour-rebuild test: displacement_since_build() — how far (m)
//    any point of the body has moved since the last on_rebuild(); a rebuild is due when a
//    particle and the body have together closed the skin, as for the built-in walls;
//  * at every neighbour rebuild, after the owned particles were turned into the wedge,
//    re-ordered and their images made: on_rebuild(map), with the old -> new row of every
//    owned particle and the turn each particle id was given (WedgeHistoryCarry's turns), so
//    that the body's tangential histories (it owns them) follow their particles;
//  * inside every force evaluation, three calls, the view the same in all:
//     1. begin_evaluation(view), serial, before the particle pairs (the image rows are where
//        their owners are): what the search needs set up once (candidate lists);
//     2. search(view), by every thread of the pair phase, after its own share of the pairs and
//        before the phase's closing barrier (one thread: once, serially), so that the body's
//        search shares the team and its fork and join with the pairs instead of a region of
//        its own (the physical specimen's membrane search in a region of its own: 4% of the
//        shear's wall time in libgomp, waking and joining the second thread; shared, the
//        shear to 3% ran 3% faster, the same history.csv).  An orphaned OpenMP worksharing
//        loop with `nowait` divides the work; each thread must write disjoint data; nothing
//        else of the evaluation runs concurrently except the other threads' pairs, which write
//        their own force buffers and read the particles' state;
//     3. after the built-in surfaces, before the images are folded back: find_contacts(view,
//        out), serial, then receive_reactions(out, reactions).  `out` points at contacts the
//        body keeps until receive_reactions returns: this phase is serial, the other threads
//        waiting, so it should do no more than add (the physical specimen's membrane, ~540
//        contacts a step: 18 us a step here when it copied its contacts out and spread their
//        reactions over the nodes from scratch; with both made in its search, the shear to
//        1.5% ran 2.4% faster).
//    A body without a shared search keeps the defaults of 1 and 2 (nothing) and does all in 3.
//    A body that finds its contacts in 2 may also evaluate their forces there, with the run's
//    contact law (view.law, null outside DemSystem): it points each contact of 3 at its
//    evaluation (ExternalContact::evaluated), which DemSystem then adds and books instead of
//    evaluating the contact itself.  The law is the same code either way, so the forces are the
//    same bits; the energy of each contact is tallied apart and added in the contacts' order,
//    so the books too do not depend on where the contact was evaluated.  (The physical
//    specimen's ~450 membrane contacts evaluated serially after the pairs: ~5% of its shear's
//    wall time on one thread while the other waited.)
//    The view shows the owned rows [0, size()) and the image rows [size(), n_rows()) with the
//    owner row and the turn k of each image (an image row is the owner turned by R^k); the body
//    points at one ExternalContact of its own per *physical* contact with overlap > 0 (a
//    particle near a periodic plane touches the body's turned copy as its image row: report
//    that contact on one row only), each pointing at its tangential force history (on the
//    particle, in the row's frame), which the body keeps and zeroes when a contact ends.
//    DemSystem computes each force with the run's contact law (ContactLaw::force, as for the
//    walls: R* = r, m* = m; unless the body evaluated it in 2), adds it to the row (an image's
//    force is folded to its owner with the others), watches the overlap,
//    records the contact (stress moments) and books its work in the energy tally; reactions[q]
//    is the force on the particle of contacts[q] (N, the row's frame): the body takes minus it,
//    with the contact's stiffnesses (a coupling scheme linearises the contacts with them).
//  * holding (hold_steps() > 1): a body whose contacts are far softer than the particles' own
//    (the membrane's penalty, ~50x softer than steel on steel: its contact period ~260 DEM
//    steps in the physical specimen) need not be evaluated every step.  Before each evaluation
//    DemSystem asks every body hold_steps() and evaluates them all again after the least of
//    those steps, or at the first force evaluation after a neighbour rebuild (the rows are new);
//    in between it adds each contact's force and torque of the last evaluation to its row
//    unchanged (held), records the contacts and books their elastic energy as they were, and
//    tells each body hold_step() instead of the three calls above.  view.window is then the time
//    since the last evaluation (the held steps and this one): the tangential spring's increment
//    and the dissipation and work of the evaluation cover it (the law is called with it); the
//    body keeps count of the steps its reactions acted (its own and the held ones).  Held rather
//    than applied as one impulse of the whole window: an impulse makes the velocities the law
//    sees lag it (the physical specimen's sigma_radial -0.7% per held step, measured), a held force
//    lags the contact by half the window only, a loss of damping ratio pi h / (2 T_c) (T_c the
//    contact period, h the window) that the holding rule must keep small against the law's.
//    What holding gives up, at O(h dt): a contact made between evaluations acts from the next
//    one (its first tangential increment covers the window); the overlap watch and the record
//    see the evaluation's state; the energy books close to O(F' v h dt), the window's work being
//    booked with the new force.  With rolling resistance in the run nothing is held (its couple
//    is capped to stop a spin within one step).
// Virtual calls: four per body per step, one per thread, and one per contact evaluated
// (holding: one a step, hold_step, between evaluations).
#include "dem/contact/energy_tally.h"
#include "dem/particles/particle_store.h"
#include "dem/periodic/periodic_wedge.h"
#include "dem/boundaries/surface.h"

#include <cstdint>
#include <vector>

namespace dem {

/// The force of one external contact and its linearisation.
struct ExternalReaction {
  Vec3 force;                        ///< on the particle (N), in the row's frame
  double normal_stiffness = 0.0;     ///< dF_n/d(overlap) of the elastic normal force (N/m)
  double tangential_stiffness = 0.0; ///< k_t of the tangential spring (N/m)
  double normal_damping = 0.0;       ///< gamma of the viscous normal force -gamma v_n (N s/m)
};

/// One external contact's force as the run's contact law gives it: what DemSystem adds to the
/// particle's row and books.
struct ExternalEvaluation {
  ExternalReaction reaction;
  Vec3 torque = Vec3::Zero(); ///< on the particle (N m): -r n x F
  Vec3 couple = Vec3::Zero(); ///< the rolling resistance on it (N m; zero without a rolling part)
  EnergyTally energy;         ///< the contact's terms of the energy books (zero unless they are kept)
};

/// One contact of a particle row with an external body.
struct ExternalContact {
  std::uint32_t row;      ///< owned [0, size()) or image [size(), n_rows()) particle row
  SurfaceContact contact; ///< normal into the particle, overlap > 0, body velocity there
  Vec3 *history;          ///< the body's tangential force history of this contact
  /// Its force, if the body evaluated it in its search (ParticleView::law); null: DemSystem
  /// evaluates it.  The body keeps the evaluation until receive_reactions.
  const ExternalEvaluation *evaluated = nullptr;
};

/// The run's contact law for external contacts, as DemSystem lends it to the bodies' searches.
/// Safe on any thread: it reads the particles' state and the pair constants and writes only
/// *contact.history and `out`.
class ExternalForceLaw {
public:
  virtual void evaluate(const ExternalContact &contact, int material, ExternalEvaluation &out) const = 0;

protected:
  ~ExternalForceLaw() = default;
};

/// The particles as an external body sees them in a force evaluation.
struct ParticleView {
  const ParticleStore &particles;     ///< owned rows, then image rows
  const std::uint32_t *image_owner;   ///< owned row of image g (row size() + g)
  const int *image_turn;              ///< its turn k: image = R^k owner
  const PeriodicWedge &wedge;
  double dt;                          ///< s
  /// The time since the bodies' last evaluation (s): dt unless they hold their forces
  /// (ExternalBoundary::hold_steps), then the steps since, this one counted, times dt.
  double window;
  const ExternalForceLaw *law = nullptr; ///< the run's contact law (DemSystem's evaluations), or null
};

/// What a neighbour rebuild changed.
struct RebuildMap {
  const std::vector<std::uint32_t> &new_index; ///< old owned row -> new owned row
  /// Per particle id, the turn m (x -> R^m x) that brought it back into the wedge at this
  /// rebuild (empty without periodicity).
  const std::vector<int> &turn_of_id;
  const ParticleStore &particles;              ///< after the rebuild
  const PeriodicWedge &wedge;                  ///< rotation(m) turns a history with its particle
};

class ExternalBoundary {
public:
  virtual ~ExternalBoundary() = default;
  /// The material of the body (its pair properties with the particles' material).
  virtual int material() const = 0;
  virtual double displacement_since_build() const = 0;
  virtual void on_rebuild(const RebuildMap &map) = 0;
  /// Step 1 of an evaluation (serial); nothing by default.
  virtual void begin_evaluation(const ParticleView &) {}
  /// Step 2: called by every thread of the pair phase; nothing by default.
  virtual void search(const ParticleView &) {}
  /// Step 3 (serial): the contacts of this evaluation.
  virtual void find_contacts(const ParticleView &view, std::vector<const ExternalContact *> &contacts) = 0;
  virtual void receive_reactions(const std::vector<const ExternalContact *> &contacts,
                                 const std::vector<ExternalReaction> &reactions) = 0;
  /// How many steps, this evaluation's included, its forces may act before the body is
  /// evaluated again (asked before each evaluation); 1: every step.
  virtual unsigned int hold_steps() const { return 1; }
  /// A step on which the body's forces of its last evaluation were held, not evaluated.
  virtual void hold_step() {}
};

} // namespace dem
