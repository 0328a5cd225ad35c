#include "stabilised_staggered.h"

#include <chrono>
#include <cmath>
#include <limits>

namespace coupling {

namespace {
/// max_i |a_i - b_i| / max_i |b_i| of two nodal load vectors (either may be empty: zero).
double relative_change(const dealii::Vector<double> &a, const dealii::Vector<double> &b) {
  const std::size_t n = std::max(a.size(), b.size());
  double diff = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double ai = i < a.size() ? a[i] : 0.0, bi = i < b.size() ? b[i] : 0.0;
    diff = std::max(diff, std::abs(ai - bi));
    scale = std::max(scale, std::abs(bi));
  }
  return scale > 0.0 ? diff / scale : (diff > 0.0 ? std::numeric_limits<double>::infinity() : 0.0);
}
} // namespace

ExchangeReport StabilisedStaggered::advance(fem::Membrane &membrane, const fem::MembraneLoads &loads, double) {
  const auto start = std::chrono::steady_clock::now();
  ExchangeReport r;
  const bool same_state = has_solved_ && loads.pressure == solved_.pressure &&
                          loads.bottom_displacement == solved_.bottom_displacement &&
                          loads.top_displacement == solved_.top_displacement;
  if (same_state && relative_change(loads.nodal_forces, solved_.nodal_forces) < tolerance_) {
    ++skipped_;
    return r;
  }
  r.iterations = solver_.solve(loads).iterations;
  solved_ = loads;
  has_solved_ = true;
  ++solves_;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

double StabilisedStaggered::stable_interval(const fem::Membrane &, double) const {
  return std::numeric_limits<double>::infinity();
}

} // namespace coupling
