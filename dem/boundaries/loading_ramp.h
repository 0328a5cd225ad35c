#pragma once
// The start of a strain-controlled loading: a platen that jumps from rest to its speed v sends
// a stress wave of about rho c v through the specimen (for steel balls at 0.1 m/s of the order
// of sigma_3), which reads as a false peak in the first rows.  Instead the speed rises as a
// half-cosine over t_ramp, so that speed and acceleration start from zero; the platen has then
// travelled v t_ramp / 2 (strain v t_ramp / (2 H)).
#include <cmath>

namespace dem {

/// Speed (m/s) t seconds into the loading, rising to v over t_ramp (t_ramp = 0: v at once).
inline double ramp_speed(double t, double t_ramp, double v) {
  return t < t_ramp ? 0.5 * v * (1.0 - std::cos(M_PI * t / t_ramp)) : v;
}

/// The same ramp from the speed v0 (m/s) instead of rest: v0 + ramp_speed(t, t_ramp, v - v0).
inline double ramp_speed(double t, double t_ramp, double v0, double v) {
  return v0 + ramp_speed(t, t_ramp, v - v0);
}

/// The ramp time (s) that reaches the full strain rate at the axial strain ramp_strain.
inline double ramp_time(double ramp_strain, double strain_rate) { return 2.0 * ramp_strain / strain_rate; }

} // namespace dem
