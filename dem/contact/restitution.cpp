#include "dem/contact/restitution.h"

#include "dem/common_names.h"

#include <cmath>

namespace dem {

double restitution_of_damping(double eta, double p, double horizon) {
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
  const auto steps = static_cast<long>(std::ceil(horizon / h));
  for (long step = 0; step < steps; ++step) {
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
  return std::nan("");
}

double damping_for_restitution(double e, double p, const std::string &who) {
  require(e >= min_restitution && e <= 1.0, who + "coefficient of restitution e", e,
          std::string("in ") + restitution_range);
  if (e == 1.0)
    return 0.0;
  // An unresolved rebound would read as e = 0 and bias the bisection: refuse it instead.
  const auto rebound = [&](double eta) {
    const double r = restitution_of_damping(eta, p);
    if (std::isnan(r))
      throw InputError(who + "coefficient of restitution e = " + std::to_string(e) +
                       " cannot be calibrated: at viscous damping eta = " + std::to_string(eta) +
                       " the impact has not rebounded within the calibration horizon; choose a larger e");
    return r;
  };
  // e(eta) decreases monotonically: bracket, then bisect to a relative 1e-12.
  double lo = 0.0, hi = 1.0;
  while (rebound(hi) > e) {
    lo = hi;
    hi *= 2.0;
  }
  for (int it = 0; it < 60 && hi - lo > 1e-12 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (rebound(mid) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

} // namespace dem
