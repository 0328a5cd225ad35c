#pragma once
// The stress servo of a wall (a platen, the lateral cylinder): each step the wall moves along
// its normal to bring the compressive force it carries to a target.
#include "dem/boundaries/surface.h"

#include <string>

namespace dem {


/// A stress servo scaled by the wall's own contact stiffness (as PFC's servo): each step the
/// wall moves by gain * (F_target + I - F_el) / K, F_el and K the elastic normal force and
/// summed normal stiffness of its contacts, so that the gain is a dimensionless fraction of the
/// force error removed per step, whatever the stiffness, the contact count or the wall area.  A
/// fixed gain in m/(s Pa) either chatters (stiff packing) or lags (dilating specimen).
///
/// The fast loop acts on the elastic force: the viscous part follows the wall's own speed and,
/// fed back step by step, turns the loop into a period-2 oscillation.  It alone would hold
/// F_el, not the measured force: the viscous forces come on top (6-12% of sigma_3 in a
/// shearing specimen), and with K changing as contacts make and break it holds a K-weighted
/// mean (2-3% high).  The slow integral I corrects both: I += (F_target - F_total) /
/// averaging_steps each step, so that the measured (total) force averages to the target.  With
/// the fast loop's time constant 1/gain steps the pair is a PI controller of damping ratio
/// zeta = sqrt(gain averaging_steps) / 2: critically damped at averaging_steps = 4 / gain
/// (20 steps for gain 0.2; measured on a shearing 498-sphere wedge: sigma_r within 0.4% of the
/// target on every 200-step row, no period-2 oscillation, against +2-4% without it).
/// I is held while the wall has no contact (no windup while it approaches) and bounded by
/// half the target.  averaging_steps = 0: no integral (the elastic force is held).
struct StressServo {
  double target_stress = 0.0;   ///< compressive normal stress to reach (Pa), > 0
  double gain = 0.0;            ///< fraction of the force error removed per step, in (0, 1]
  double max_speed = 0.0;       ///< speed limit (m/s), > 0
  double averaging_steps = 0.0; ///< time constant of the integral (steps), 0 or >= 1

  /// Throws InputError naming `who` unless every field is in range.
  void validate(const std::string &who) const;
};

/// A StressServo with its state (the integral).
class ServoController {
public:
  ServoController() = default;
  explicit ServoController(const StressServo &control) : control_(control) {}

  const StressServo &control() const { return control_; }
  /// A new target stress (Pa, > 0), the integral kept: a target that moves smoothly (a pressure
  /// ramp) is followed without the restart transient of a new controller.
  void set_target(double stress);
  /// Speed (m/s) in the direction that raises the stress, for the target force F_target (N),
  /// the reaction of the wall's contacts in the last force evaluation (its normal force, the
  /// elastic part and the stiffness) and the step dt (s); without contacts the wall approaches
  /// at the limit.  Called once per step: it advances the integral.
  double speed(double target_force, const SurfaceReaction &reaction, double dt);

private:
  StressServo control_;
  double integral_ = 0.0; // I (N)
};

} // namespace dem
