#pragma once
// Velocity Verlet for translation and rotation of spheres (isotropic inertia, so the spin
// needs no orientation):  v += dt/2 F/m, w += dt/2 T/I  (kick);  x += dt v  (drift).
// Used as kick-drift-forces-kick it is the central-difference scheme with synchronous velocities.
#include "dem/particles/particle_store.h"

#include <algorithm>
#include <vector>

namespace dem {

inline void kick(ParticleStore &p, double half_dt, int threads) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    p.v[i] += (half_dt * p.inv_m[i]) * p.f[i];
    p.w[i] += (half_dt * p.inv_inertia[i]) * p.t[i];
  }
}

struct DriftResult {
  double max_d2; ///< largest squared displacement from the reference positions (m^2)
  double sum_d2; ///< their sum: non-finite exactly when some position is (NaN propagates)
};

/// Moves the particles and measures how far they are from `x_ref` (the last neighbour build);
/// `rotation`: integrates the spin into ParticleStore::rotation too.
inline DriftResult drift(ParticleStore &p, double dt, const std::vector<Vec3> &x_ref, int threads,
                         bool rotation) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());

  double worst = 0.0, sum = 0.0;
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1) reduction(max : worst) reduction(+ : sum)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    p.x[i] += dt * p.v[i];
    if (rotation) // loop-invariant: predicted, or unswitched by the compiler
      p.rotation[i] += dt * p.w[i];
    const double d2 = (p.x[i] - x_ref[i]).squaredNorm();
    worst = std::max(worst, d2);
    sum += d2;
  }
  return {worst, sum};
}

} // namespace dem
