#pragma once
// One run of `triaxial run`: the triaxial test on the periodic wedge, confined by the latex
// membrane (coupling::MembraneBoundary, the default) or a rigid cylinder
// (triaxial::RigidCylinder).  It makes the specimen from the parameters, drives the stages
// (triaxial::Stages: optional compaction in the mould, consolidation to sigma_3 until at
// rest, the loading program: triaxial/loading/), and writes
// DIR/history.csv, DIR/summary.json, the final packing and, with the membrane, its snapshots
// (membrane_NNNNN.vtu, membrane.pvd); as the stages' observer it keeps the history rows, the
// progress lines and the interruption.
//
// With the membrane the specimen is made (and prepared, if asked) in a rigid mould of radius R
// and consolidated in it, the mould a stress servo at sigma_3; the mould is then taken off and
// the membrane, its reference the mould's cylinder R' x H between the platens, holds the vacuum
// sigma_3 while the consolidation goes on to rest.
//
// Measurements (SI units, compression positive):
//   sigma_axial  = top platen force / A, A = V / H the mean cross-section (the rigid cylinder's
//                  theta/2 R^2)
//   sigma_radial = the lateral boundary's contact forces along its normal over its current area
//                  (LateralBoundary::radial_stress)
//   axial_strain = 1 - H / H_ref, volumetric_strain = 1 - V / V_ref, V the volume the lateral
//     boundary encloses (the membrane's: SurfaceQueries::enclosed_volume); the reference is the
//     initial specimen during preparation, the prepared one during consolidation and the
//     consolidated one during shear (strains restart at 0 each stage)
//   lw_axial, lw_lateral = the Love-Weber average stress of the specimen over V (DemSystem::
//     particle_stress_moments, averaged over the full cylinder): sigma_zz and (sigma_xx + sigma_yy)/2
//   lw_axial_band, lw_lateral_band = the same of the particles whose centres lie in the band
//     sigma_radial is measured on (LateralBoundary::measured_band; the membrane's middle cells,
//     Coupling/Measured height fraction), over the band's volume; the rigid cylinder's band is
//     the whole specimen
//   porosity     = 1 - sum(4/3 pi r^3) / V
//   unbalanced_force_ratio = mean_i |F_i| / mean_c |f_c|: the mean net force on a particle over
//     the mean contact force (particle and wall contacts), both of the row's last step (local
//     damping included in F_i); -> 0 at equilibrium, nan without contacts.  The contacts are
//     recorded (DemSystem::set_record_contacts) on that step only.
//   segment      = the loading program's segment (1, 2, ...; 0 before the loading): it changes
//     at each turning point (summary.json's turning_points)
//   inertial_number = I = gamma_dot d sqrt(rho / p): gamma_dot = |ln(H / H_prev)| / dt over the
//     row, d the mean particle diameter, rho the particle density, p the row's mean stress;
//     quasi-static below ~1e-3 (a warning once a loading row exceeds it)
// The stress columns of a history row are averages over the output interval (single steps see
// the stresses fluctuate as contacts make and break); the others are the state at its end.
#include "output_folder.h"
#include "results_file.h"
#include "stage_progress.h"
#include "triaxial_parameters.h"

#include "dem/system/dem_system.h"
#include "triaxial/lateral_boundary.h"
#include "triaxial/rigid_cylinder.h"
#include "triaxial/stages.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace coupling {
class MembraneBoundary;
}
namespace fem {
struct MembraneFields;
}

namespace app {

class TriaxialRun : public triaxial::StageObserver {
public:
  /// Builds the specimen (throws common::InputError for a bad packing), then prepares the output
  /// folder (checked already: OutputFolder).
  TriaxialRun(const TriaxialParameters &prm, const OutputFolder &output, StageProgress::Mode progress);
  ~TriaxialRun() override;
  /// Consolidates, shears and writes the outputs; prints progress and the timing report.
  /// Throws common::NumericalInstability, or std::runtime_error if consolidation fails.  SIGINT
  /// or SIGTERM stops the stepping after the current history row; the outputs are then those
  /// of the state reached, summary.json marked "interrupted" (interrupt.h).
  void run();

private:
  using Stage = triaxial::Stage;
  struct StressMean {
    double axial = 0.0, radial = 0.0;
    std::uint64_t n = 0;
    void add(double a, double r) { axial += a, radial += r, ++n; }
    double mean_axial() const { return axial / n; }
    double mean_radial() const { return radial / n; }
  };

  void make_specimen();
  void prepare();
  /// Takes the mould off and puts the membrane on (Lateral boundary/Type = membrane).
  void attach_membrane();
  /// The stages with the current lateral boundary; bottom_servo: the bottom platen may be a
  /// servo in consolidation (Loading/Consolidation platens).
  void make_stages(bool bottom_servo);
  void consolidate();
  /// One consolidation with the lateral boundary now in use; throws if it fails.
  triaxial::Window consolidate_stage(bool lateral_servo);
  /// The loading program (Loading/Program) on the consolidated specimen.
  void load();
  /// Sets the friction of every particle contact: particle pairs, platens, cylinder.
  void set_frictions(double particles, double platens, double cylinder);
  /// Stress servo at `stress` with the Loading entries (gain, speed limit, integral).
  dem::StressServo servo(double stress) const;
  double volume() const { return lateral_->volume(); } ///< enclosed by the lateral boundary (m^3)
  double height() const { return stages_->height(); }  ///< between the platens (m)
  /// The Love-Weber average stress over V of the last (recorded) step: sigma_zz and
  /// (sigma_xx + sigma_yy) / 2 of the full cylinder's average (Pa).
  /// lw_axial, lw_lateral, lw_axial_band, lw_lateral_band (Pa) of the last step.
  std::array<double, 4> love_weber() const;
  /// A snapshot (results_file.h: particles, contacts, the membrane; with the membrane also its
  /// .vtu) of the state after the last history row; Output/Snapshot rows = 0: none.
  void write_snapshot(Stage stage);
  /// The membrane's share of a snapshot's profiles: each height bin's cross-section and radial
  /// displacement, its mean radius.
  void membrane_profile(const fem::MembraneFields &fields, Snapshot &snapshot) const;

  // The stages' observer: a history row per output interval (its last step's contacts
  // recorded), a progress line per window when due, a signal ends the stepping after the step.
  bool record_contacts(Stage stage, bool last) override;
  void after_step(Stage stage) override;
  void after_window(Stage stage, const triaxial::Window &w) override;
  void write_row(Stage stage, const StressMean &s);
  /// (E_mech + dissipated - W) now minus at the start, over |W| + dissipated + |that start|:
  /// the energy books' error relative to the energy through them (NaN with
  /// Output/Energy balance = false).
  double energy_balance_error() const;
  /// The progress line (stage_progress.h) after a step of `stage`, printed when due.
  void report_progress(Stage stage);
  void write_final_packing() const;
  void write_summary() const;
  void print_timing() const;
  /// ASTM D4767's membrane correction 4 E_m t_m eps / D for the membrane now (Pa; membrane runs).
  double astm_correction() const;

  TriaxialParameters prm_;
  std::string dir_;
  std::unique_ptr<dem::DemSystem> sys_;
  std::unique_ptr<triaxial::RigidCylinder> cylinder_; // the rigid lateral boundary, or the mould
  std::unique_ptr<coupling::MembraneBoundary> membrane_;
  triaxial::LateralBoundary *lateral_ = nullptr; // the one in use
  std::unique_ptr<triaxial::Stages> stages_;
  StageProgress progress_;
  bool signalled_ = false; // a signal was seen before the step now running
  std::size_t bottom_ = 0, top_ = 0;
  int ball_ = 0, cylinder_material_ = 0, platen_material_ = 0, membrane_material_ = 0,
      soft_mould_material_ = 0;
  ResultsFile results_;
  std::vector<std::pair<double, std::string>> series_; // membrane.pvd so far: (time (s), .vtu file)
  double solid_volume_ = 0.0;
  double h_ref_ = 0.0, v_ref_ = 0.0;
  std::uint64_t interval_steps_ = 1, preparation_steps_ = 0, consolidation_steps_ = 0;
  StressMean row_;
  std::uint64_t shear_rows_ = 0, progress_rows_ = 1; // history rows written in shear; rows per progress line
  std::string progress_detail_;                      // the stage's own figures for the progress line
  Stage progress_stage_ = Stage::preparation;
  double loading_path_ = 0.0, loading_travel_ = 0.0,
         progress_strain_ = 0.0; // the program's strain path (ETA)
  std::FILE *history_ = nullptr;
  double peak_ratio_ = 0.0, strain_at_peak_ = 0.0; // past the ramp
  double ramp_peak_ratio_ = 0.0;                   // the largest ratio within the ramp
  double shear_start_ratio_ = 0.0;                 // sigma_a / sigma_r of the last consolidation window
  double mean_diameter_ = 0.0;                     // of the particles (m): the inertial number's d
  double previous_row_time_ = 0.0, previous_row_height_ = 0.0; // the last history row's (s, m)
  double energy_start_ = 0.0;                                  // the energy balance's value at the start (J)
  double max_inertial_number_ = 0.0;                           // of the loading's rows
  bool warned_inertial_ = false;
  double bottom_travel_ = 0.0, top_travel_ = 0.0; // the platens' z motion over the consolidation (m)
  double prepared_porosity_ = std::nan(""), prepared_height_ = std::nan(""), consolidated_porosity_ = 0.0;
  bool interrupted_ = false; // by SIGINT / SIGTERM
  // wall-clock seconds per stage
  double t_setup_ = 0.0, t_preparation_ = 0.0, t_consolidation_ = 0.0, t_shear_ = 0.0, t_output_ = 0.0;
};

} // namespace app
