#pragma once
// A seeded packing with full-mantissa values over many decades, for file round-trip tests.
#include "dem/io/packing_data.h"

#include <random>

inline dem::PackingData random_packing(std::size_t n, bool motion, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  dem::PackingData p;
  for (std::size_t i = 0; i < n; ++i) {
    p.positions.emplace_back(u(rng) * 0.05, u(rng) * 1e-7, u(rng) / 3.0);
    p.radii.push_back(2.5e-3 * (1.0 + 0.1 * u(rng)));
    if (motion) {
      p.velocities.emplace_back(u(rng), u(rng) * 1e-12, u(rng) * 1e3);
      p.spins.emplace_back(u(rng) * 7.0, u(rng), u(rng) * 1e-300);
    }
  }
  return p;
}
