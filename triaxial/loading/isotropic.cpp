#include "isotropic.h"

#include "common/entry_error.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace triaxial {

Isotropic::Isotropic(std::vector<double> pressures, double rate)
    : pressures_(std::move(pressures)), rate_(rate) {}

double Isotropic::path_strain(const LoadingContext &) const { return 0.0; } // stress-controlled

void Isotropic::run(Stages &stages, const LoadingContext &c) const {
  const double dt = stages.time_step();
  double p = c.confining_stress;
  stages.servo_confinement(p);
  for (const double target : pressures_) {
    // The half-cosine p(t) = p + (target - p)(1 - cos(pi t / T)) / 2, T = |target - p| / rate.
    const double duration = std::abs(target - p) / rate_;
    const std::uint64_t steps = static_cast<std::uint64_t>(std::ceil(duration / dt));
    for (std::uint64_t k = 1; k <= steps; ++k)
      stages.confine(Stage::isotropic,
                     p + (target - p) * 0.5 *
                             (1.0 - std::cos(M_PI * static_cast<double>(k) / static_cast<double>(steps))));
    p = target;
    Window w;
    if (!stages.wait_at_rest(Stage::isotropic, p, true, c.strain_rate, c.max_hold_steps, w))
      throw std::runtime_error("the isotropic hold at " + std::to_string(p) +
                               " Pa did not come to rest within Loading/Consolidation maximum steps = " +
                               std::to_string(c.max_hold_steps) + ": sigma_axial " + std::to_string(w.axial) +
                               " Pa, sigma_radial " + std::to_string(w.radial) +
                               " Pa, unbalanced force ratio " + std::to_string(w.unbalanced) +
                               ", creep rate " + std::to_string(w.creep_rate) + " 1/s");
    char name[48];
    std::snprintf(name, sizeof name, "pressure %g Pa", p);
    stages.end_segment(name);
  }
}

void Isotropic::declare(ProgramEntries &e) {
  e.declare_doubles("Pressures", "160e3, 80e3, 240e3, 120e3, 320e3", 0, 1e12,
                    "The confining pressures (Pa, each > 0) the path visits in turn from Loading/Confining "
                    "stress, each held until at rest (the consolidation's criteria); a decrease and a rise "
                    "again make an unload-reload loop.");
  e.declare_double(
      "Pressure rate", 4e6, 0, 1e15,
      "Mean rate of each pressure change (Pa/s), > 0: the pressure follows a half-cosine in time "
      "over |change| / rate.  The top platen follows as a servo within Loading/Servo speed, on the "
      "fixed pedestal.");
}

std::unique_ptr<LoadingProgram> Isotropic::make(const ProgramEntries &e, const LoadingContext &) {
  const std::vector<double> pressures = e.get_doubles("Pressures");
  for (const double p : pressures)
    common::require_entry(p > 0.0, e.entry_name("Pressures"), p, "> 0 (Pa)");
  const double rate = e.get_double("Pressure rate");
  common::require_entry(rate > 0.0, e.entry_name("Pressure rate"), rate, "> 0 (Pa/s)");
  return std::make_unique<Isotropic>(pressures, rate);
}

} // namespace triaxial
