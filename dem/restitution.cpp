#include "restitution.h"

#include "error.h"

#include <cmath>

namespace dem {

double restitution_of_damping(double eta, double p) {
  // RK4 on (x, u = x') with a fixed step; the contact lasts tau ~ 3, so 1e4 steps resolve the
  // rebound velocity to far better than the 1e-4 the engine needs.
  const double c = eta * std::sqrt(p);
  auto accel = [&](double x, double u) {
    const double xp = x > 0.0 ? x : 0.0;
    const double a = -(std::pow(xp, p) + c * std::pow(xp, 0.5 * (p - 1.0)) * u);
    return a < 0.0 ? a : 0.0; // the contact pushes only
  };
  const double h = 4e-4;
  double x = 0.0, u = 1.0;
  for (int step = 0; step < 10000000; ++step) {
    const double k1x = u, k1u = accel(x, u);
    const double k2x = u + 0.5 * h * k1u, k2u = accel(x + 0.5 * h * k1x, u + 0.5 * h * k1u);
    const double k3x = u + 0.5 * h * k2u, k3u = accel(x + 0.5 * h * k2x, u + 0.5 * h * k2u);
    const double k4x = u + h * k3u, k4u = accel(x + h * k3x, u + h * k3u);
    const double xn = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double un = u + h / 6.0 * (k1u + 2 * k2u + 2 * k3u + k4u);
    if (xn <= 0.0 && step > 0) {
      // Linear interpolation of the velocity at the crossing x = 0.
      const double s = x / (x - xn);
      return -(u + s * (un - u));
    }
    x = xn;
    u = un;
  }
  return 0.0;
}

double damping_for_restitution(double e, double p) {
  require(e > 0.0 && e <= 1.0, "coefficient of restitution e", e, "in (0, 1]");
  if (e == 1.0)
    return 0.0;
  // e(eta) decreases monotonically: bracket, then bisect to a relative 1e-12.
  double lo = 0.0, hi = 1.0;
  while (restitution_of_damping(hi, p) > e) {
    lo = hi;
    hi *= 2.0;
    require(hi < 1e6, "coefficient of restitution e", e, "reachable by viscous damping (e > ~1e-6)");
  }
  for (int it = 0; it < 60 && hi - lo > 1e-12 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (restitution_of_damping(mid, p) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

} // namespace dem
