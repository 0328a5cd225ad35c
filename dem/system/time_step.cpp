#include "dem/system/time_step.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem {

double rayleigh_time(double radius, const Material &m) {
  return M_PI * radius * std::sqrt(m.density / m.shear_modulus()) / (0.1631 * m.poisson_ratio + 0.8766);
}

double critical_step_hertz(const ParticleStore &p, const MaterialTable &materials) {
  double t = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i)
    t = std::min(t, rayleigh_time(p.r[i], materials[p.material[i]]));
  return t;
}

double critical_step_linear(const ParticleStore &p, const MaterialTable &materials) {
  if (p.size() == 0)
    return std::numeric_limits<double>::infinity();
  std::vector<bool> used(static_cast<std::size_t>(materials.size()), false);
  double m_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i) {
    used[p.material[i]] = true;
    m_min = std::min(m_min, p.m[i]);
  }
  // A wall may be of any material, so every pair with a used particle material counts.
  double k_max = 0.0;
  for (int a = 0; a < materials.size(); ++a)
    if (used[a])
      for (int b = 0; b < materials.size(); ++b)
        k_max = std::max(k_max, materials.pair(a, b).normal_stiffness);
  // Two spheres of the lightest mass on the stiffest spring: m* = m_min / 2, dt_c = 2 sqrt(m* / k).
  return k_max > 0.0 ? std::sqrt(2.0 * m_min / k_max) : std::numeric_limits<double>::infinity();
}

} // namespace dem
