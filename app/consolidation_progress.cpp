#include "consolidation_progress.h"

#include <cstdio>

namespace app {

void ConsolidationProgress::window(std::uint64_t steps, double axial_error, double radial_error,
                                   double unbalanced) {
  const Clock::time_point now = Clock::now();
  if (printed_ && std::chrono::duration<double>(now - last_).count() < interval_)
    return;
  printed_ = true;
  last_ = now;
  std::printf(
      "  consolidation: step %llu, sigma_axial/sigma_3 - 1 = %+.4f, sigma_radial/sigma_3 - 1 = %+.4f, "
      "unbalanced force ratio %.3g\n",
      static_cast<unsigned long long>(steps), axial_error, radial_error, unbalanced);
}

} // namespace app
