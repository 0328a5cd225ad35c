#pragma once
// The membrane as a DEM boundary (dem::ExternalBoundary): the contacts of the spheres with the
// deformed, curved membrane surface (fem::SurfaceQueries), their tangential histories, and
// the reactions gathered for the membrane as nodal impulses.
//
// One contact per particle: the closest point of the whole surface near the sphere.
//
// Candidates: at every neighbour rebuild each row (owned and image) whose sphere could reach
// the surface before the next rebuild gets the cells whose boxes lie within r + skin
// (SurfaceQueries::cells_near).  Each step the closest point is searched in the cell of the
// last step's contact first, by one Gauss-Newton step from its reference point
// (SurfaceQueries::follow).  Every candidate is searched when that point lies on the cell's
// boundary (the minimum lies beyond it), or near an edge across which a nearer point can lie,
// or there is no last contact: each cell by one Gauss-Newton step from its own nearest point of
// the last step where the row searched it then, else from the sphere's chart to convergence
// (nearest(); several evaluations a cell, and the physical specimen's shear sends ~110 rows a
// step to this search, two cells each after the box pruning).
//
// Near an edge: u_h is only continuous across the edges, so the surface has kinks there.  For a
// sphere at distance d from a cell, its foot at e from an edge whose kink is alpha, the cell
// across holds a nearer point only where e < d tan(alpha / 2) (two flat facets: the concave
// side's foot is at e sin(alpha) + d cos(alpha), nearer than d below that e; the convex side's
// never).  Within 2 d tan(alpha / 2) (alpha the larger kink of the edge's two vertices, measured
// at each exchange; the factor 2 for the facets' curvature) every candidate is searched; an
// edge on the mesh's boundary has nothing across.  A sphere on an edge or a vertex thus gets one
// contact, its distance continuous across it.  The bound is per edge, not per cell: the kinks
// grow as the membrane drapes and wrinkles, and a cell-wide bound (2 r sin(alpha) of any edge,
// alpha the cell's largest kink) sent ~220 rows a step, 1,700 cells, of the physical specimen at
// 10% strain to the full search.  Every candidate, not only the cells across the near edges: a
// contact on an edge must not depend on which cell is searched first (the cell it is given
// moved the tiny specimen's mean stress ratio by 0.2%).
//
// Candidates clear of the surface are not searched every step.  A row found at a gap g (m)
// from the surface, with its centre at x_0, cannot touch it while
//   |x - x_0| + (surface travel since) < g,
// the distance to a surface being 1-Lipschitz in the point and changing by at most how far
// the surface's points move (SurfaceQueries::max_point_motion, added up over the exchanges;
// a search within an interval counts the surface's travel from that interval's start).  So
// each step costs a closest point only for the rows in or near contact, the others a squared
// distance; the contacts found are those of a search of every row (3.5x cheaper on the tiny
// specimen).
//
// The periodic seam: the mesh covers the wedge only.  A particle near the plane phi = 0 meets
// the part of the membrane across it as the mesh near phi = theta, through its image row (the
// owner turned by R^k, placed where that part of the mesh is).  Of all rows of a particle the
// one whose closest point is nearest gives the contact; the reaction lands on the nodes of the
// mesh where it is, in the mesh's frame, and the DEM folds the force on the image back to its
// owner.  The histories are kept per particle id in the mesh's frame (the frame of the row the
// contact is seen through): a particle turned back into the wedge at a rebuild keeps touching
// the same place of the mesh, so its history needs no rotation; a contact that passes to
// another row between rebuilds (its nearest point crossed the seam) turns its history with it.
//
// The relative velocity uses the surface's velocity at the contact point (the membrane moves
// linearly between exchanges, SurfaceQueries::set_time).
//
// The forces: each particle's contact is evaluated where it is found, in the search on the
// thread that took the particle, with the run's contact law (ParticleView::law; the same code
// as DemSystem's, so the same bits); DemSystem then adds them in id order.
//
// Reactions: every step each contact's reaction -F (N, on the membrane) is spread with the
// shape functions, f_I += N_I(xi) (-F) dt, into a nodal impulse (N s) per dof of the raw
// (unconstrained) vector; take_loads() divides by the time accumulated: the averaged nodal
// loads of the interval (impulse / time), and it returns the linearised contacts of the last
// step (PointSpring: K = (k_n + gamma_n / T) n n + k_t (I - n n), sliding contacts too: see
// take_loads), made there from the stiffnesses receive_reactions keeps of each step's contacts.
// What the spreading needs of a contact's point (its shape values, e_r) is made in the search;
// receive_reactions, serial and in id order, only adds.
#include "dem/boundaries/external_boundary.h"

#include "fem/membrane/membrane.h"
#include "fem/geometry/surface_queries.h"

#include <array>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace coupling {

/// What the contacts gave the membrane over an interval.
struct ContactLoads {
  dealii::Vector<double> nodal_forces;   ///< impulse / time per raw dof (N)
  std::vector<fem::PointSpring> springs; ///< of the last force evaluation, relaxed at u_h(xi) + v T
  double elapsed = 0.0;                  ///< the time they were gathered over (s)
};

class MembraneContacts : public dem::ExternalBoundary {
public:
  /// `surface` must follow the membrane (the coupling updates it at each exchange); `skin` is
  /// the DEM's neighbour skin (m); `material` the membrane's material in the DEM's table.
  MembraneContacts(const fem::Membrane &membrane, const fem::SurfaceQueries &surface, int material, double skin);

  // --- dem::ExternalBoundary -----------------------------------------------------------
  int material() const override { return material_; }
  double displacement_since_build() const override { return moved_since_build_; }
  void on_rebuild(const dem::RebuildMap &map) override;
  void begin_evaluation(const dem::ParticleView &view) override;
  void search(const dem::ParticleView &view) override;
  void find_contacts(const dem::ParticleView &view, std::vector<const dem::ExternalContact *> &contacts) override;
  void receive_reactions(const std::vector<const dem::ExternalContact *> &contacts,
                         const std::vector<dem::ExternalReaction> &reactions) override;
  unsigned int hold_steps() const override { return hold_; }
  void hold_step() override { ++held_steps_; }

  // --- the coupling's side ---------------------------------------------------------------
  /// The surface moved (an exchange updated it): by at most `distance` (m) over the coming
  /// interval, on top of what it moved since the last rebuild.  Its kinks are measured again on
  /// `threads` threads.
  void surface_moved(double distance, int threads = 1);
  /// The averaged loads since the last call, and the springs of the last evaluation for a
  /// membrane that moves over the next `interval` (s); restarts the accumulation.
  ContactLoads take_loads(double interval);
  /// Evaluate the contacts every `steps` DEM steps, their forces held in between (dem::
  /// ExternalBoundary::hold_steps; 1: every step).  The reactions count for every step they
  /// act: the averaged loads stay impulse / time.
  void set_hold_steps(unsigned int steps) { hold_ = std::max(1u, steps); }
  /// The least damping ratio zeta = gamma_n / (2 sqrt(k_n m)) of the last evaluation's
  /// contacts (+inf without contacts): holding a contact's force over h steps lags it by h dt / 2,
  /// which takes omega h dt / 4 off its damping ratio.
  double min_damping_ratio() const { return std::sqrt(min_damping_ratio2_); }
  /// The time the loads have been gathered over since the last take_loads (s).
  double gathered_time() const { return elapsed_ + held_steps_ * dt_; } // the held steps not yet added too
  /// Sum over the contacts of the last evaluation of the force on the membrane along e_r, the
  /// horizontal unit vector away from the axis at the contact point (N): what a lateral stress
  /// gauge reads (along the membrane's normal instead, the tiny test specimen's shear read 0.2%
  /// more).
  double radial_force() const { return radial_force_; }
  /// The part of the membrane band_radial_force() reports: each node's weight, indexed by its x
  /// dof (MembraneBoundary's measured band: the share of the node's area in it); empty: none.
  void set_band_weights(std::vector<double> node_weight) { band_weight_ = std::move(node_weight); }
  const std::vector<double> &band_weights() const { return band_weight_; }
  /// radial_force() over that part (N): each contact's force shared among its cell's nodes as
  /// its reaction is (by the shape functions at its point, N_b(xi)) and counted by the nodes'
  /// weights, so the part takes the contacts' loads in the proportions it takes the vacuum.
  /// Continuous as a contact moves over edges and vertices.
  double band_radial_force() const { return band_radial_force_; }
  std::size_t n_contacts() const { return n_contacts_; }
  /// The largest overlap of the last evaluation (m) and the mean (m, 0 without contacts).
  double max_overlap() const { return max_overlap_; }
  double mean_overlap() const { return n_contacts_ == 0 ? 0.0 : sum_overlap_ / n_contacts_; }
  /// The largest normal contact stiffness of the last evaluation (N/m).
  double max_stiffness() const { return max_stiffness_; }

private:
  /// What a particle id's contact was at the last step: where on the mesh, through which turn.
  /// (Its tangential force is kept apart, in histories_: see there.)
  struct Touch {
    unsigned int cell = 0;
    dealii::Point<2> xi;
    int turn = -1; ///< k of the row it was seen through (0: the owner); -1: no contact
    /// The particle's velocity integrated over the steps of interval `interval` it touched in
    /// (m), and their time (s): its mean velocity, which the springs' anchors follow.
    common::Vec3 travel = common::Vec3::Zero();
    double time = 0.0;
    unsigned long interval = 0;
  };
  /// The nearest point of a row's candidate cells, and where it touches: what the contact is
  /// made of (found in the parallel search, so that choosing a particle's row is bookkeeping only).
  struct RowHit {
    std::uint32_t row = 0;
    fem::ClosestPoint point;
    common::Vec3 normal = common::Vec3::Zero();   ///< from the surface into the sphere
    common::Vec3 velocity = common::Vec3::Zero(); ///< the surface's at the point (m/s)
    double overlap = 0.0;                   ///< m, > 0 in contact
    const fem::TangentPlane *plane = nullptr; ///< the point was found on this plane (velocity from it)
  };
  void build_candidates(const dem::ParticleView &view);
  /// The nearest point of candidate q's cells (the row of particle `id`, seen through `turn`);
  /// keeps where it found each cell's nearest point (slot_xi_: candidate q's entries only).
  RowHit nearest(const dem::ParticleView &view, std::uint32_t q, std::int64_t id, int turn);
  /// Particle `id`'s contact through its candidate `best` (no_row: none): updates its Touch
  /// record with it, or ends its contact.
  void record_touch(const dem::ParticleView &view, std::int64_t id, std::uint32_t best);
  /// How the reaction of a contact at `point` spreads over its cell's nodes (Spread).
  struct Spread;
  void spread(const fem::ClosestPoint &point, Spread &out) const;
  /// The overlap (m) of a sphere of `radius` with its closest point, and the normal from the
  /// surface into the sphere at centre x.
  static double overlap(const RowHit &hit, double radius);
  static common::Vec3 inward_normal(const RowHit &hit, const common::Vec3 &x);
  Touch &touch(std::int64_t id);
  /// Per vertex, tan(alpha / 2), alpha the largest angle between the normals of the cells
  /// meeting there.
  /// On `threads` threads.
  void measure_kinks(int threads = 1);

  const fem::Membrane &membrane_;
  const fem::SurfaceQueries &surface_;
  int material_;
  double skin_;
  double moved_since_build_ = 0.0;
  double interval_motion_ = 0.0; // the surface's motion over the current interval (m)
  bool stale_ = true;            // candidates to be rebuilt at the next evaluation
  int n_sectors_ = 1;
  std::vector<std::array<dealii::Tensor<1, 3>, 4>> corner_normal_;    // measure_kinks()'s scratch: per cell, at its corners
  std::vector<double> vertex_kink_tan_;                  // measure_kinks() at the last exchange
  std::vector<std::array<double, 2>> cell_size_;         // reference edge lengths (m)
  static constexpr unsigned int no_cell = ~0u;
  std::vector<std::array<unsigned int, 4>> neighbour_;   // per cell and face (deal.II's order): the cell across, or no_cell (the mesh's boundary)
  std::vector<std::array<unsigned int, 4>> vertex_;      // per cell: its vertices' indices
  std::vector<std::vector<std::pair<unsigned int, unsigned int>>> corners_; // per vertex: (cell, corner)

  // Candidates: rows in (particle id, row) order, each with its cells (CSR).
  std::vector<std::uint32_t> rows_;
  std::vector<std::uint32_t> cells_begin_;
  std::vector<unsigned int> cells_;
  // Per entry of cells_: the nearest point of that cell found for that row, and the step
  // (steps_) it was found at.  Found at the last step, it starts the next step's search in the
  // cell by one Gauss-Newton step (SurfaceQueries::follow); otherwise the search starts from
  // the sphere's chart.
  std::vector<dealii::Point<2>> slot_xi_;
  std::vector<unsigned long> slot_step_;
  unsigned long steps_ = 0; // evaluations (begin_evaluation calls)
  static constexpr unsigned long no_step = ~0ul; // a slot not searched yet (no_step + 1 = 0 is no step)

  /// A candidate's last closest-point search that found no contact: its centre then, its gap
  /// to the surface (m) and travel_ at the start of that interval.  gap <= 0: search at the
  /// next step.
  struct Clearance {
    common::Vec3 x = common::Vec3::Zero();
    double gap = 0.0, travel = 0.0;
  };
  std::vector<Clearance> clearance_; // per candidate
  std::vector<fem::TangentPlane> planes_; // per candidate: the surface about its contact over this interval
  std::vector<std::uint32_t> groups_; // where each particle's candidates begin, and the end
  std::vector<std::int64_t> group_id_; // each group's particle id
  static constexpr std::uint32_t no_row = ~0u;
  std::vector<std::uint32_t> winner_; // per group: its contact's candidate, or no_row
  std::vector<dem::ExternalContact> contact_;       // per group: its winner's contact (search())
  std::vector<dem::ExternalEvaluation> evaluation_; // and that contact's force (with ParticleView::law)
  /// How a group's contact spreads its reaction over its cell's nodes: what receive_reactions
  /// needs of it besides the force, made in the search (on the thread that found the contact,
  /// where its point is at hand; in receive_reactions, serially, the spreading had cost 8 us a
  /// step of the physical specimen's shear, the other thread waiting).
  struct Spread {
    double N[9];                 // the cell's shape functions at the point (degree <= 2)
    unsigned int nodes = 0;      // how many
    unsigned int cell = 0;
    double band_share = 0.0;     // sum_b N_b w_b of the band's node weights (0 without a band)
    dealii::Tensor<1, 3> radial; // e_r at the point
    double mass = 0.0;           // the particle's (kg): the contact's damping ratio
  };
  std::vector<Spread> spread_; // per group, its winner's
  std::vector<RowHit> hits_;         // per candidate: its nearest point this step
  double travel_ = 0.0; // a bound on how far any surface point has moved, summed since construction (m)

  std::vector<Touch> touch_;           // by particle id
  // By particle id: the tangential force on the particle of its contact, mesh frame (N).  The
  // contacts point at these (ExternalContact::history), so they must not move between the
  // search and the contact law.  Apart from touch_: in one record with the touch's fields each
  // read of the contact law (serial) fetched a cache line a search thread had just written (3%
  // of the physical specimen's wall time).
  std::vector<common::Vec3> histories_;
  struct Stiffness {
    double normal, tangential; // k_n, k_t (N/m)
    double damping;            // gamma_n (N s/m)
  };
  std::vector<Stiffness> stiffness_; // per group: its contact's at the last evaluation (receive_reactions)
  std::size_t n_contacts_ = 0;       // of the last evaluation
  dealii::Vector<double> impulse_;    // N s per raw dof
  double elapsed_ = 0.0, dt_ = 0.0;
  // Holding (set_hold_steps): the last evaluation's nodal forces per raw dof (N; made only when
  // held, so that evaluating every step adds the same bits as not holding), and the steps they were
  // held since, added to the impulse at the next evaluation or take_loads.
  unsigned int hold_ = 1, held_steps_ = 0;
  dealii::Vector<double> held_forces_;
  double min_damping_ratio2_ = std::numeric_limits<double>::infinity();
  void add_held_impulse();
  unsigned long taken_ = 0; // intervals taken (take_loads)
  double radial_force_ = 0.0, max_overlap_ = 0.0, sum_overlap_ = 0.0, max_stiffness_ = 0.0;
  std::vector<double> band_weight_; // set_band_weights
  double band_radial_force_ = 0.0;
};

} // namespace coupling
