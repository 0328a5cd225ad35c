#pragma once
// What the blow-up detection watches during a force evaluation.
#include <cstddef>

namespace dem {

/// Largest overlap seen, relative to the smaller radius, and where (for the instability report).
struct OverlapWatch {
  double worst = 0.0;
  std::size_t i = 0, j = 0; ///< particle indices; j is a wall index when `wall`
  bool wall = false;
  /// Sees an overlap (m) relative to a radius (m); divides only for a new worst.
  void see(double overlap, double radius, std::size_t a, std::size_t b, bool is_wall) {
    if (overlap > worst * radius) {
      worst = overlap / radius;
      i = a;
      j = b;
      wall = is_wall;
    }
  }
};

} // namespace dem
