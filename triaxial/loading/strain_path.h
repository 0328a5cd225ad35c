#pragma once
// The strain-controlled segments the monotonic, reversal and cyclic programs are made of.  In
// each the top platen starts from rest (the first segment from the speed the consolidation's
// servo left it with: Stages::take_start_speed), its speed rising as a half-cosine in time to
// rate H_0 at the ramp strain (dem/boundaries/loading_ramp.h); before the segment's end it falls
// back to rest as the mirror image, so that a change of direction is as smooth as the start
// (speed and acceleration continuous; a sudden reversal sends a stress wave rho c v through the
// specimen).
//
// Where a segment ends at an axial strain the fall begins when the distance left equals the
// fall's travel v T / 2 (T the ramp time, v the speed then), its time shortened to land on the
// target: the platen stops within one step's travel of it.  Where it ends at a stress y (the
// deviator q or the ratio sigma_a / sigma_r), steered by the control averages
// (Stages::averaged_axial), the travel left is estimated as (y* - y) / (dy/dx) less the
// averages' lag (an exponential mean trails a steady change by n steps of travel), the tangent
// dy/dx measured over the segment's last ramp strain of travel; the speed is held at
// min(ramp, max(left / tau, 2% of full)) with tau = T / pi, its deceleration bounded by twice
// the ramp's largest acceleration (pi v_full / T): the approach slows exponentially, so that the
// tangent's error, large where the response softens, is corrected as it goes.  Within 0.5% of
// the segment's range of the target the platen comes to rest (over at least T / 4); where the
// figure then misses by more than 0.25% of the range, slow nudges at 1% of the full speed
// follow (strain_path.cpp).  A stress target not reached before the program's strain limit (a
// ratio above the peak) ends the program there.
#include "loading_program.h"

#include <string>

namespace triaxial {

struct Target {
  enum class Kind {
    strain,            ///< axial strain 1 - H / H_0 reaches value
    strain_change,     ///< the strain changes by value (signed) from the segment's start
    deviator,          ///< q = sigma_a - sigma_r reaches value (Pa)
    deviator_fraction, ///< q reaches value times q at the segment's start
    stress_ratio       ///< sigma_a / sigma_r reaches value
  };
  Kind kind = Kind::strain;
  double value = 0.0;
  /// As the parameter file says it, e.g. "axial strain 0.01" (the turning points' list).
  std::string describe() const;
};

/// Runs one segment to `target`.  `last`: the program's last segment, a strain target, no fall
/// at its end (the test stops there).  Returns false if it stopped instead where the commanded strain left
/// [-limit_strain, limit_strain] (a stress target not reached): the program ends there.
bool run_segment(Stages &stages, const LoadingContext &c, const Target &target, double limit_strain,
                 bool last);

} // namespace triaxial
