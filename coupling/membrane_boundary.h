#pragma once
// The latex membrane as the lateral boundary of a triaxial specimen: the deal.II membrane
// (fem::Membrane) on the wedge's lateral surface, its contacts with the particles
// (MembraneContacts, a dem::ExternalBoundary of the DemSystem), and the staggered coupling
// (a CouplingScheme) that exchanges loads and geometry every `interval` DEM steps.
//
// Call protocol: construct once the specimen stands between its platens (the bottom platen at
// z = 0, the top at z = H: the membrane's reference is the cylinder R x H, its edges sealed to
// the platens and following them; the DemSystem must have no cylinder wall: the membrane
// replaces the mould); then the test stages call update() before every DEM step (exchanges
// happen there), and hold() / fix() between stages.
//
// Exchange (every m steps, m = CouplingParameters::interval or automatic): the contacts'
// averaged loads and springs, the vacuum and the platens' displacements go to the scheme; the
// surface then moves linearly from the old state to the new one over the next m steps.  The
// first exchange happens at the first step (the membrane starts in its reference state).
//
// Measurements (compression positive):
//   radial_stress = sum_c F_c . e_r / A_r    (the contacts' forces on the membrane along the
//                   horizontal unit vector e_r away from the axis at each contact point, over
//                   A_r = int n . e_r da, the current area projected on e_r: a pressure p has
//                   the radial resultant p A_r however the membrane drapes between the spheres,
//                   so a membrane in balance with its contacts reads p, plus what its own
//                   stress and the linearised contacts of the last solve add), summed over the
//                   middle half of the height, each contact shared by its cell's nodes
//                   (N_b(xi_c), as its reaction) and each node counted by the share of its area
//                   int N_I dA in the cells
//                   (their reference centres within H/4 of mid-height): near the platens the
//                   sealed edges carry the vacuum on the strips no sphere presses (a sphere's
//                   contact lies at least r above a platen), and the membrane's nodes there pass
//                   part of it to the contacts of the next row of cells; over the whole membrane
//                   the contacts read -4% with H = 100 mm, h = 10 mm (radial_stress_all()).
//   volume        = the volume the membrane encloses with the radial planes and the platens
//                   (SurfaceQueries::enclosed_volume, linear in time between exchanges)
//   platen_area   = volume / H               (the mean cross-section, the laboratory's area
//                                            correction A0 (1 - eps_v) / (1 - eps_a))
// Failures stop the run with common::NumericalInstability naming the step and time (exit 3 in
// `triaxial`): the membrane's Newton failing, a non-finite membrane state, the exchanged loads
// oscillating with a growing amplitude (watch_oscillation), or the membrane moving (radially, or
// its edges with the platens) in one interval by more than
// `max_motion_fraction` of the largest contact overlap five exchanges in a row, once the
// contacts carry half the vacuum's load (the interval too long for the contacts to follow: the
// lag would be silently wrong; while the membrane approaches, the speed limit sets its motion),
// or the speed limit holding the membrane back while the specimen presses on it with more than
// 1.25 times the vacuum's load, 50 exchanges in a row (the limit too low for the specimen).
#include "coupling_parameters.h"
#include "coupling_scheme.h"
#include "triaxial/lateral_boundary.h"
#include "membrane_contacts.h"

#include "dem/system/dem_system.h"
#include "fem/membrane/membrane.h"
#include "fem/membrane/membrane_parameters.h"
#include "fem/geometry/surface_queries.h"

#include <deque>
#include <memory>
#include <string>

namespace coupling {

class MembraneBoundary : public triaxial::LateralBoundary {
public:
  /// `membrane`'s Mesh/radius, height and n_wedges are overwritten from the system (the
  /// platens and the wedge); `material` is the membrane's material in the system's table.
  MembraneBoundary(dem::DemSystem &sys, std::size_t bottom_platen, std::size_t top_platen,
                   fem::MembraneParameters membrane, int material, const CouplingParameters &coupling);

  // --- LateralBoundary -------------------------------------------------------------------
  double radial_stress() const override;
  double platen_area() const override { return volume() / height(); }
  double volume() const override;
  void hold(double stress) override;
  /// The vacuum changes to `stress` (Pa) from the next exchange on (a pressure ramp: the
  /// interval's step is small against the ramp, so the vacuum is followed to within one interval).
  void set_stress(double stress) override { pressure_ = stress; }
  bool holds_measured_stress() const override { return false; }
  /// The cells measured (CouplingParameters::measured_height_fraction): the heights of their
  /// lower and upper edges and the volume they enclose.
  triaxial::MeasuredBand measured_band() const override;
  void fix() override { fixed_ = true; }
  void update() override;

  // --- the coupling, for measurements and output ----------------------------------------
  double height() const; ///< distance between the platens (m)
  const fem::Membrane &membrane() const { return *membrane_; }
  /// Per node (by its x dof): the share of its area int N_I dA in the cells measured, by which
  /// radial_stress() counts the contacts' loads on it.
  const std::vector<double> &measured_node_weights() const { return contacts_->band_weights(); }
  /// The particles' contact forces on the membrane averaged over the last interval, per raw dof
  /// (N; empty before the first exchange under load): what the membrane was last solved under.
  const dealii::Vector<double> &contact_forces() const { return contact_forces_; }
  /// For output: writing a snapshot refreshes the membrane's stress cache (its state stays).
  fem::Membrane &membrane_for_output() { return *membrane_; }
  const fem::SurfaceQueries &surface() const { return *surface_; }
  const MembraneContacts &contacts() const { return *contacts_; }
  MembraneContacts &contacts() { return *contacts_; }
  const CouplingScheme &scheme() const { return *scheme_; }
  /// The interval in use (DEM steps), decided at the first exchange under pressure.
  unsigned int interval() const { return interval_; }
  unsigned long exchanges() const { return exchanges_; }
  /// The membrane's solves: the exchanges that advanced it (the others found it in balance with
  /// its loads), plus the re-solves with nodes held at the speed limit (held_exchanges()).
  unsigned long solves() const { return solves_; }
  /// The exchanges whose fastest nodes were held at the speed limit (and the membrane re-solved).
  unsigned long held_exchanges() const { return held_exchanges_; }
  /// Wall time (s) in the membrane's advance, and in the exchange around it (loads, surface
  /// update, volume and area); the contact search is timed by the DEM (external boundaries).
  double membrane_seconds() const { return membrane_seconds_; }
  double coupling_seconds() const { return coupling_seconds_; }
  /// The membrane's current area projected on the radial direction, int n . e_r da (m^2),
  /// linear in time between exchanges.
  double area() const;
  /// The contact forces along e_r over the whole membrane's radial area (Pa).
  double radial_stress_all() const { return contacts_->radial_force() / area(); }
  /// The membrane's own axial stress on the top platen (Pa, compression positive): its sealed
  /// edge's force (fem::Membrane::edge_axial_force, at the last exchange's state) over
  /// platen_area(); what ASTM D4767's membrane correction 4 E_m t_m eps / D estimates for a
  /// membrane that carries compression (a tension-field one wrinkles instead).
  double membrane_axial_stress() const {
    return membrane_->edge_axial_force(membrane_->displacement(), true) / platen_area();
  }
  /// The membrane's shortening since it was mounted, 1 - H / H_mount.
  double membrane_axial_strain() const { return 1.0 - height() / (z_top0_ - z_bottom0_); }

private:
  /// One exchange, in the steps below: the loads gathered over the interval go to the scheme,
  /// its solution is held to the speed limit, the surface moves to it over the next interval,
  /// and the coupling's safety checks run (any of them may stop the run, see fail()).
  void exchange();
  /// The membrane keeps its shape (a mould, no vacuum, or no loads gathered yet).
  void keep_shape();
  /// The next interval and hold, and the loads of the last one: the contacts', the vacuum,
  /// the platens' displacements and the support floor.
  fem::MembraneLoads gather_loads();
  /// Solves under `loads` (from u_previous_), re-solving with the fast nodes held at `limit`
  /// when the membrane rests on the specimen; the largest radial motion then (m).
  double solve_within_limit(fem::MembraneLoads &loads, double limit, bool resting);
  /// Scales the increment back whole to `limit` if `largest` exceeds it; the radial motion left.
  double scale_back(double largest, double limit);
  /// Stops the run if the specimen presses on a membrane scaled back too long.
  void check_outrun(bool scaled_back);
  /// Moves the surface to the solution over the next interval; the motion the contacts follow
  /// (the radial one and the platens', m).
  double move_surface(const fem::MembraneLoads &loads, double radial_motion);
  /// Stops the run if the membrane moves too far for the contacts (the interval too long).
  void check_interval(double motion, bool resting);
  /// The measures at the ends of the next interval.
  void close_interval();
  /// What the membrane encloses and offers at one state (the ends of an interval; the values
  /// in between are interpolated linearly, as the surface moves).
  struct Measures {
    double volume = 0.0;              ///< enclosed (m^3)
    double whole = 0.0, middle = 0.0; ///< radial areas of the whole membrane, of the cells measured (m^2)
    double band = 0.0;                ///< the volume inside the cells measured (m^3)
    Measures interpolate(const Measures &end, double s) const;
  };
  /// The measures now (SurfaceQueries::cell_measures, in one pass over the cells).
  Measures measure();
  /// The measures at the present step of the interval.
  Measures now() const { return m0_.interpolate(m1_, static_cast<double>(steps_in_interval_) / interval_); }
  /// The interval for the contacts now (automatic) or the one set.
  /// 2 pi sqrt(m/k), the lightest particle on the stiffest contact of the last evaluation (s;
  /// 0 without contacts).
  double contact_period() const;
  /// The interval and the contacts' hold (CouplingParameters::interval, contact_hold, or
  /// automatic from `period`, contact_period()).
  unsigned int choose_interval(double period) const;
  unsigned int choose_hold(double period) const;
  /// Throws common::NumericalInstability with the step, time and `what`.
  [[noreturn]] void fail(const std::string &what) const;
  void watch_oscillation(double total_load);
  /// The scheme advances the membrane under `loads` (failures named with the step and time).
  void advance(const fem::MembraneLoads &loads);
  /// A node's motion since the last exchange towards (< 0) or away from the axis (m), by its x
  /// dof; and the largest over the nodes.
  double radial_motion(dealii::types::global_dof_index x_dof) const;
  double largest_radial_motion() const;
  /// Adds to `loads` the springs that hold the nodes faster than `limit` (see the definition);
  /// false if there is none.
  bool hold_fast_nodes(fem::MembraneLoads &loads, double limit) const;
  /// Springs on the free nodes, relaxed where they are (see the definition).
  void add_support_floor(fem::MembraneLoads &loads) const;

  dem::DemSystem &sys_;
  std::size_t bottom_, top_;
  CouplingParameters parameters_;
  std::unique_ptr<fem::Membrane> membrane_;
  std::unique_ptr<fem::SurfaceQueries> surface_;
  std::shared_ptr<MembraneContacts> contacts_;
  std::unique_ptr<CouplingScheme> scheme_;
  double z_bottom0_ = 0.0, z_top0_ = 0.0;
  double pressure_ = 0.0;
  dealii::Vector<double> contact_forces_; // contact_forces()
  double top_w_ = 0.0, bottom_w_ = 0.0; // the platens' displacements at the last exchange (m)
  double r_min_ = 0.0; // smallest particle radius (m)
  bool fixed_ = false;
  unsigned int interval_ = 1, steps_in_interval_ = 0;
  bool started_ = false;
  unsigned long exchanges_ = 0, solves_ = 0;
  unsigned long held_exchanges_ = 0; // exchanges re-solved with nodes held at the speed limit
  unsigned int too_fast_ = 0; // exchanges in a row moving the membrane too far (check_interval)
  unsigned int outrun_ = 0;   // exchanges in a row at the speed limit with the specimen pressing on it
  Measures m0_, m1_; // at the start and the end of the interval
  std::vector<double> cell_volume_, cell_area_; // measure()'s per-cell shares
  std::vector<char> middle_; // per cell: in the middle half of the height
  // The cells of the measured band's lowest and highest rows: its lower and upper edges.
  std::vector<unsigned int> band_bottom_cells_, band_top_cells_;
  double membrane_seconds_ = 0.0, coupling_seconds_ = 0.0;
  std::deque<double> loads_history_; // |nodal loads| of the exchanges of the current block (N)
  double previous_rms_ = 0.0;        // of the last block's increments (N)
  unsigned int growth_ = 0;          // blocks in a row whose rms grew (watch_oscillation)
  dealii::Vector<double> u_previous_;
  /// Every unconstrained node once: a (cell, node) of it and its x dof.
  struct FreeNode {
    unsigned int cell, node;
    dealii::types::global_dof_index dof;
  };
  std::vector<FreeNode> nodes_;
};

} // namespace coupling
