#include "reversals.h"

#include "common/entry_error.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace triaxial {

Reversals::Reversals(std::vector<Target> points, std::vector<Target> unloads)
    : points_(std::move(points)), unloads_(std::move(unloads)) {}

double Reversals::path_strain(const LoadingContext &c) const {
  // Each loop travels about twice its unload: a strain decrement, or ~the ramp strain for a
  // stress target (an estimate: the progress lines' spacing only).
  double loops = 0.0;
  for (const Target &u : unloads_)
    loops += 2.0 * (u.kind == Target::Kind::strain_change ? std::abs(u.value) : c.ramp_strain);
  if (unloads_.size() == 1)
    loops *= static_cast<double>(points_.size());
  return c.final_axial_strain + loops;
}

void Reversals::run(Stages &stages, const LoadingContext &c) const {
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (!run_segment(stages, c, points_[i], c.final_axial_strain, false)) {
      std::printf(
          "warning: the reversal at %s was not reached before Loading/Final axial strain = %g; the test "
          "ends there\n",
          points_[i].describe().c_str(), c.final_axial_strain);
      return;
    }
    const Target &unload = unloads_[unloads_.size() == 1 ? 0 : i];
    run_segment(stages, c, unload, c.final_axial_strain, false);
  }
  run_segment(stages, c, Target{Target::Kind::strain, c.final_axial_strain}, c.final_axial_strain, true);
}

void Reversals::declare(ProgramEntries &e) {
  e.declare_selection(
      "Reverse at", "axial strain", "axial strain|stress ratio",
      "What the reversal points are: axial strains 1 - H / H_0 (from the consolidated height) or "
      "stress ratios sigma_a / sigma_r.");
  e.declare_doubles(
      "Points", "0.005, 0.01, 0.015", 0, 1e3,
      "The reversal points, increasing: axial strains below Loading/Final axial strain, or stress "
      "ratios > 1.  The specimen is loaded to each, unloaded to its Unload target and reloaded.");
  e.declare_selection(
      "Unload to", "deviator fraction", "deviator|deviator fraction|strain decrement",
      "What the unload targets are: a deviator q = sigma_a - sigma_r (Pa), a fraction of the q "
      "reached at the reversal, or an axial strain decrement.");
  e.declare_doubles("Unload targets", "0", -1e12, 1e12,
                    "One per reversal point, or one for all: q (Pa, below the q at the point; < 0 enters "
                    "extension), a fraction in [0, 1), or a strain decrement > 0.");
}

std::unique_ptr<LoadingProgram> Reversals::make(const ProgramEntries &e, const LoadingContext &c) {
  const bool by_ratio = e.get("Reverse at") == "stress ratio";
  const std::vector<double> points = e.get_doubles("Points"), unloads = e.get_doubles("Unload targets");
  const std::string points_entry = e.entry_name("Points"), unloads_entry = e.entry_name("Unload targets");
  std::vector<Target> p, u;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0)
      common::require_entry(points[i] > points[i - 1], points_entry, points[i],
                            "increasing: above the point before it, " + std::to_string(points[i - 1]));
    if (by_ratio)
      common::require_entry(points[i] > 1.0, points_entry, points[i],
                            "> 1 (stress ratios sigma_a / sigma_r)");
    else
      common::require_entry(points[i] > 0.0 && points[i] < c.final_axial_strain, points_entry, points[i],
                            "in (0, Loading/Final axial strain = " + std::to_string(c.final_axial_strain) +
                                ")");
    p.push_back(Target{by_ratio ? Target::Kind::stress_ratio : Target::Kind::strain, points[i]});
  }
  common::require_entry(unloads.size() == 1 || unloads.size() == points.size(), unloads_entry,
                        static_cast<double>(unloads.size()),
                        "one value, or one per reversal point (" + std::to_string(points.size()) + ")",
                        unloads_entry + ": number of values");
  const std::string to = e.get("Unload to");
  for (const double x : unloads) {
    if (to == "deviator fraction") {
      common::require_entry(x >= 0.0 && x < 1.0, unloads_entry, x,
                            "in [0, 1) (Unload to = deviator fraction)");
      u.push_back(Target{Target::Kind::deviator_fraction, x});
    } else if (to == "strain decrement") {
      common::require_entry(x > 0.0, unloads_entry, x, "> 0 (Unload to = strain decrement)");
      u.push_back(Target{Target::Kind::strain_change, -x});
    } else {
      u.push_back(Target{Target::Kind::deviator, x});
    }
  }
  return std::make_unique<Reversals>(std::move(p), std::move(u));
}

} // namespace triaxial
