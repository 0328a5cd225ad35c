#pragma once
// The stages of a triaxial test, one home for the app, the examples and the benchmarks:
// compaction in the mould, consolidation to sigma_3, then the loading program
// (loading/loading_program.h: monotonic shear, reversals, cycles, isotropic paths), which drives
// the platens through the primitives below.  The specimen is a DemSystem between a bottom platen
// and a top platen (plane walls), confined by a LateralBoundary; a StageObserver does what its
// caller needs around each step (history rows, progress, interruption).
//
// Call protocol: construct with the system, its bottom and top platens and the lateral boundary;
// then compact() (optional), consolidate(), begin_loading() and a program's run(), in this order.
// Every step of a stage goes through step(): the lateral boundary updates, the platens' areas
// follow it, the observer is asked whether the step's contacts are wanted, the DEM steps, the
// control averages (averaged_axial / averaged_radial) take the step's stresses, the observer is
// told.  Windows of StageSettings::window steps end with recorded contacts (the unbalanced force
// ratio).
#include "lateral_boundary.h"

#include "dem/system/dem_system.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace triaxial {

enum class Stage { preparation, consolidation, shear, isotropic };
/// "preparation", "consolidation", "shear", "isotropic" (the history's stage column).
const char *stage_name(Stage stage);

/// Where a segment of a loading program ended (the platen at rest before it turns, or the end
/// of a hold): the stresses are the control averages (Stages::averaged_axial), the strain is
/// 1 - H / H_0 from the height at the loading's start.
struct TurningPoint {
  unsigned int segment = 0; ///< the segment that ended here (1 = the first)
  double time = 0.0;        ///< s
  double axial_strain = 0.0;
  double axial = 0.0, radial = 0.0; ///< Pa
  std::string target;               ///< what the segment aimed at, as the parameter file says it
};

/// The stresses of a window averaged over its steps, and the state at its end.
struct Window {
  double axial = 0.0, radial = 0.0; ///< Pa (axial: on the top platen)
  double bottom = 0.0;              ///< Pa, on the bottom platen
  double unbalanced = 0.0;          ///< mean |F_i| / mean |f_c| of the last step
  double porosity = 0.0;
  double creep_rate = 0.0;   ///< max(|dH/H|, |dV/V|) per second over the window (1/s)
  double platen_speed = 0.0; ///< the faster platen's root-mean-square speed over the window (m/s)
};

class StageObserver {
public:
  virtual ~StageObserver() = default;
  /// Before each step: whether the caller needs its contacts recorded (`last`: the stage's last
  /// step).
  virtual bool record_contacts(Stage, bool /*last*/) { return false; }
  virtual void after_step(Stage) {}
  virtual void after_window(Stage, const Window &) {}
};

struct StageSettings {
  unsigned int window = 2000;   ///< steps per window
  double tolerance = 0.01;      ///< |sigma / target - 1| of the window means
  double unbalanced = 0.01;     ///< unbalanced force ratio at the end of a window
  double creep_fraction = 0.01; ///< consolidated: creep rate below this fraction of the shearing rate
  dem::StressServo servo;       ///< gain, speed limit and averaging of the platen servo
  /// consolidate(): the bottom platen a servo at sigma_3 too, moving up as the top moves down, so
  /// that the specimen is compacted from both ends alike (the bottom fixed, all of the axial
  /// compaction came from the top); fixed again for the shear.  false: the bottom stays fixed
  /// (a pedestal).
  bool both_platens = true;
  /// Time constant (steps) of the stress averages a loading program steers by
  /// (Stages::averaged_axial): an exponential mean, a_{k+1} = a_k + (s - a_k) / n.  It divides a
  /// single step's fluctuation (a few % as contacts make and break) by sqrt(2 n) ~ 14 and lags a
  /// steady change by n steps, which the programs correct for (strain_path.h).
  double control_averaging_steps = 100;
};

class Stages {
public:
  Stages(dem::DemSystem &sys, std::size_t bottom_platen, std::size_t top_platen, LateralBoundary &lateral,
         double solid_volume, const StageSettings &settings, StageObserver &observer);

  double axial_stress() const { return sys_.wall(top_).normal_stress(); } ///< Pa, last evaluation
  double porosity() const { return 1.0 - solid_volume_ / lateral_.volume(); }
  /// The distance between the platens (m): the lateral boundary's volume over its cross-section.
  double height() const { return lateral_.volume() / lateral_.platen_area(); }

  enum class Outcome { target, rest, max_steps };
  /// In the mould (lateral boundary fixed), the top platen a servo at `stress` (Pa): windows
  /// until the porosity reaches target_porosity (if > 0), or the specimen is at rest (three
  /// windows in a row with the platen stress within the tolerance and the porosity changing by
  /// less than porosity_tolerance), or max_steps.  `last` is the last window.
  Outcome compact(double stress, double target_porosity, double porosity_tolerance, std::uint64_t max_steps,
                  Window &last);
  /// The top platen (and with StageSettings::both_platens the bottom one) a servo at sigma_3 and,
  /// if lateral_servo, the lateral boundary held at it: windows until the stresses are within
  /// the tolerance (each servo platen's; the radial one where the boundary
  /// holds its measured stress, LateralBoundary::holds_measured_stress), the unbalanced force ratio below
  /// its limit and the creep rate below creep_fraction * shear_rate (a loose specimen creeping
  /// with balanced forces would start the shear from a moving state), or max_steps.  With
  /// both_platens the bottom is then fixed (the loading's pedestal) and the windows go on until
  /// the criteria hold again: two servo platens leave the specimen free to translate as a whole
  /// (the creep rate, from height and volume, does not see it; the physical specimen drifted
  /// down at 4-6 mm/s), and the loading's start would stop it at once.  On a fixed bottom the
  /// windows also need the top platen's speed below creep_fraction * shear_rate * H: stopping
  /// it from a speed v sends a stress wave of about rho c v through the specimen (1 kPa per
  /// mm/s for steel balls; the rigid cylinder's first shear row read sigma_1/sigma_3 = 0.89).
  /// `also`, if given, is a further condition on each window (a benchmark's own rest criterion).
  bool consolidate(double sigma3, bool lateral_servo, double shear_rate, std::uint64_t max_steps,
                   Window &last, const std::function<bool(const Window &)> &also = nullptr);
  /// The waiting part of consolidate(): windows of `stage` at the servos' current settings
  /// until at rest at `stress` (the same criteria), or max_steps.  A loading program's hold.
  /// held_stress() is that stress from then on (the progress lines' target).
  bool wait_at_rest(Stage stage, double stress, bool lateral_servo, double shear_rate,
                    std::uint64_t max_steps, Window &last,
                    const std::function<bool(const Window &)> &also = nullptr);

  // --- The loading, the primitives a loading program drives -----------------------------
  /// From here on strains are measured from the current height H_0; segment 1 begins.  The top
  /// platen's speed then (a servo's, m/s, > 0 compressing) is kept for the first segment's start
  /// (take_start_speed).
  void begin_loading();
  double loading_height() const { return h0_; } ///< H_0 (m)
  /// 1 - H / H_0 of the platens' commanded travel (m) since begin_loading (compression > 0).
  double commanded_strain() const { return travel_ / h0_; }
  double commanded_travel() const { return travel_; } ///< m, compression > 0
  /// The speed the first segment starts from (m/s, > 0 compressing), 0 after the first call: a
  /// segment's speed rises from it, so that the platen's speed stays continuous where the
  /// consolidation's servo hands over (stopping a platen that moves at v sends a stress wave of
  /// about rho c v, 1 kPa per mm/s for steel balls: the physical specimen's first shear row read
  /// 1.020 after a stop).
  double take_start_speed() {
    const double v = start_speed_;
    start_speed_ = 0.0;
    return v;
  }
  /// The commanded travel after one more step at `speed` (m): what drive() will make it.
  double travel_after(double speed) const { return travel_ + speed * sys_.time_step(); }
  /// One step of `stage` with the top platen moving at `speed` (m/s, > 0 compresses), the
  /// bottom fixed; the commanded travel grows by speed * dt.  `last`: a segment's or the
  /// program's last step (its contacts are recorded: the closing history row needs them).
  void drive(Stage stage, double speed, bool last = false);
  /// The top platen a stress servo at `stress` (Pa, StageSettings::servo) on the fixed bottom
  /// (the pedestal) and the lateral boundary held at it: the start of an isotropic path.  A
  /// servo bottom too would leave the specimen free to translate as a whole: after a pressure
  /// ramp the two servos' integrals ended wound up and the tiny membrane specimen drifted at
  /// 7 cm/s with the top platen's stress held 1.2% off its target.
  void servo_confinement(double stress);
  /// One step of `stage` with the confinement moved to `stress` (Pa): the top platen servo's
  /// target and the lateral boundary's (their controllers' states kept: a smooth ramp stays
  /// smooth).
  void confine(Stage stage, double stress);
  /// Exponential means of the top platen's and the lateral boundary's stress (Pa), time
  /// constant StageSettings::control_averaging_steps.  The platen's is the elastic part of its
  /// contact forces: the viscous part follows the platen's speed (5-10% of sigma_3 at a
  /// shearing speed) and vanishes when it stops, so that a turn steered by the total stress
  /// would come to rest short of its target by it.
  double averaged_axial() const { return mean_axial_; }
  double averaged_radial() const { return mean_radial_; }
  double averaging_steps() const { return settings_.control_averaging_steps; }
  double held_stress() const { return held_stress_; } ///< Pa, of the last wait_at_rest
  /// The segment now running, from 1 (0 before the loading), and those that ended (their
  /// turning points).
  unsigned int segment() const { return loading_ ? static_cast<unsigned int>(turns_.size()) + 1 : 0; }
  /// Ends the current segment here (the next one begins); `target` as the parameter file says it.
  void end_segment(const std::string &target);
  const std::vector<TurningPoint> &turning_points() const { return turns_; }
  double time_step() const { return sys_.time_step(); }
  double time() const { return sys_.time(); }
  double radial_stress() const { return lateral_.radial_stress(); } ///< Pa, last evaluation

  /// One step of `stage` (see the call protocol); `record`: keep its contacts.
  void step(Stage stage, bool record, bool last = false);

private:
  template <class Done> bool run_windows(Stage stage, std::uint64_t max_steps, Done done, Window &last);

  dem::DemSystem &sys_;
  std::size_t bottom_, top_;
  LateralBoundary &lateral_;
  double solid_volume_;
  StageSettings settings_;
  StageObserver &observer_;
  double h0_ = 0.0, travel_ = 0.0;              // the loading's H_0 and commanded travel (m)
  double start_speed_ = 0.0;                    // the top platen's at begin_loading (m/s)
  double held_stress_ = 0.0;                    // the stress wait_at_rest waits at (Pa)
  double mean_axial_ = 0.0, mean_radial_ = 0.0; // the control averages (Pa)
  bool averaged_ = false;                       // they have a first value
  bool loading_ = false;                        // begin_loading() was called
  std::vector<TurningPoint> turns_;
};

} // namespace triaxial
