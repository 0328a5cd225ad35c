#pragma once
// A uniform double in [0, 1) from the top 53 bits of one 64-bit draw.  std::uniform_real_distribution
// is implementation-defined (libstdc++ and libc++ differ), so a packing built with it would change
// with the standard library; this mapping is exact and portable, and so is every packing drawn
// from a given seed.
#include <random>

namespace dem {

inline double uniform01(std::mt19937_64 &rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

} // namespace dem
