#include "stage_progress.h"

#include <cstdio>

namespace app {

void StageProgress::window(const char *stage, std::uint64_t steps, double axial_error, double radial_error,
                           double unbalanced, double porosity) {
  const Clock::time_point now = Clock::now();
  if (printed_ && std::chrono::duration<double>(now - last_).count() < interval_)
    return;
  printed_ = true;
  last_ = now;
  std::printf("  %s: step %llu, sigma_axial/target - 1 = %+.4f, sigma_radial/target - 1 = %+.4f, unbalanced force "
              "ratio %.3g, porosity %.4f\n",
              stage, static_cast<unsigned long long>(steps), axial_error, radial_error, unbalanced, porosity);
}

} // namespace app
