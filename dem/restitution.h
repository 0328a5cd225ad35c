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

namespace dem {

/// Restitution of the dimensionless impact for damping coefficient eta and exponent p.
double restitution_of_damping(double eta, double exponent);

/// The damping coefficient eta >= 0 whose impact rebounds with restitution e (0 < e <= 1).
double damping_for_restitution(double restitution, double exponent);

} // namespace dem
