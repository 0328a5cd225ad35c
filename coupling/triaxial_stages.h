#pragma once
// The stages of a triaxial test, one home for the app, the examples and (next) the membrane
// test: compaction in the mould, consolidation to sigma_3, strain-controlled shear.  The
// specimen is a DemSystem between a bottom platen and a top platen (plane walls), confined by a
// LateralBoundary; a StageObserver does what its caller needs around each step (history rows,
// progress, interruption).
//
// Call protocol: construct with the system, its bottom and top platens and the lateral boundary;
// then compact() (optional), consolidate(), shear(), in this order.  Every step of a stage goes
// through step(): the lateral boundary updates, the platens' areas follow it, the observer is asked
// whether the step's contacts are wanted, the DEM steps, the observer is told.  Windows of
// StageSettings::window steps end with recorded contacts (the unbalanced force ratio).
#include "lateral_boundary.h"

#include "dem/system/dem_system.h"

#include <cstdint>
#include <functional>

namespace coupling {

enum class Stage { preparation, consolidation, shear };
/// "preparation", "consolidation", "shear" (the history's stage column).
const char *stage_name(Stage stage);

/// The stresses of a window averaged over its steps, and the state at its end.
struct Window {
  double axial = 0.0, radial = 0.0; ///< Pa (axial: on the top platen)
  double bottom = 0.0;              ///< Pa, on the bottom platen
  double unbalanced = 0.0;          ///< mean |F_i| / mean |f_c| of the last step
  double porosity = 0.0;
  double creep_rate = 0.0; ///< max(|dH/H|, |dV/V|) per second over the window (1/s)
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
  unsigned int window = 2000;  ///< steps per window
  double tolerance = 0.01;     ///< |sigma / target - 1| of the window means
  double unbalanced = 0.01;    ///< unbalanced force ratio at the end of a window
  double creep_fraction = 0.01; ///< consolidated: creep rate below this fraction of the shearing rate
  dem::StressServo servo;      ///< gain, speed limit and averaging of the platen servo
  /// consolidate(): the bottom platen a servo at sigma_3 too, moving up as the top moves down, so
  /// that the specimen is compacted from both ends alike (the bottom fixed, all of the axial
  /// compaction came from the top); fixed again for the shear.  false: the bottom stays fixed
  /// (a pedestal).
  bool both_platens = true;
};

class TriaxialStages {
public:
  TriaxialStages(dem::DemSystem &sys, std::size_t bottom_platen, std::size_t top_platen, LateralBoundary &lateral,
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
  /// with balanced forces would start the shear from a moving state), or max_steps.
  /// `also`, if given, is a further condition on each window (a benchmark's own rest criterion).
  bool consolidate(double sigma3, bool lateral_servo, double shear_rate, std::uint64_t max_steps, Window &last,
                   const std::function<bool(const Window &)> &also = nullptr);
  /// The top platen moves down from rest, its speed rising as a half-cosine to rate H0 at the
  /// axial strain ramp_strain (dem/boundaries/loading_ramp.h), until the axial strain final_strain (from
  /// the height H0 at its start).  Returns the number of steps.
  std::uint64_t shear(double rate, double ramp_strain, double final_strain);
  /// The steps shear() will take, counted with the speeds the platen will move at (it moves by
  /// speed * dt each step).
  std::uint64_t shear_steps(double rate, double ramp_strain, double final_strain) const;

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
};

} // namespace coupling
