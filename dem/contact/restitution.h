#pragma once
// Calibration of the viscous normal damping coefficient to a coefficient of restitution.
//
// The damping force is F_d = -eta * sqrt(m* S_n) * v_n, with S_n = dF_n/d(delta) the normal
// contact stiffness and m* the effective mass.  For a normal law F = K delta^p, scaling
// delta = L x, t = T tau with K L^(p-1) T^2 = m* and L = v0 T turns a head-on impact into
//     x'' = -max(0, x^p + eta sqrt(p) x^((p-1)/2) x'),   x(0) = 0, x'(0) = 1,
// whose rebound speed e = -x'(end) depends on eta and p only, not on the impact speed or the
// material (for p = 1 this is the linear dashpot, for p = 3/2 the Tsuji-type Hertz damping).
// The max(0, .) reproduces the engine's rule that a contact never pulls.  Solving this ODE
// once per material pair gives the *exact* restitution of the discrete law, where the usual
// closed forms (ln e / sqrt(ln^2 e + pi^2)) are exact for p = 1 without the clamp only.

#include <string>

namespace dem {

/// The smallest restitution the calibration accepts: e = 1e-4 needs eta ~ 200, a rebound
/// after ~1e3 dimensionless times (the impact lasts ~3 undamped); granular materials have
/// e > 0.01.
constexpr double min_restitution = 1e-4;
constexpr const char *restitution_range = "[1e-4, 1]"; ///< the accepted range, for messages

/// Restitution of the dimensionless impact for damping coefficient eta and exponent p, or NaN
/// when the sphere has not left the contact by the dimensionless time `horizon` (a heavily
/// damped rebound creeps out: the time grows like eta).
double restitution_of_damping(double eta, double exponent, double horizon = 4000.0);

/// The damping coefficient eta >= 0 whose impact rebounds with restitution e, in
/// [min_restitution, 1]; `who` names the material pair in the InputError raised otherwise, or
/// when a rebound is not resolved within the horizon.
double damping_for_restitution(double restitution, double exponent, const std::string &who);

} // namespace dem
