#pragma once
// An isotropic path: the confinement (the top platen's stress servo on the fixed pedestal and
// the lateral boundary's stress: the membrane's vacuum, the rigid cylinder's servo) moves from sigma_3 to
// each listed pressure in turn, as a half-cosine in time at the mean rate Pressure rate, and is held there
// until the specimen is at rest (Stages::wait_at_rest: the consolidation's criteria).  A list
// that goes down and up again makes unload-reload loops.
#include "loading_program.h"
#include "program_entries.h"

#include <vector>

namespace triaxial {

class Isotropic : public LoadingProgram {
public:
  /// `pressures` (Pa, > 0), `rate` the mean rate of each change (Pa/s, > 0).
  Isotropic(std::vector<double> pressures, double rate);
  const char *name() const override { return "isotropic"; }
  Stage stage() const override { return Stage::isotropic; }
  double path_strain(const LoadingContext &c) const override;
  void run(Stages &stages, const LoadingContext &c) const override;

  static void declare(ProgramEntries &entries);
  static std::unique_ptr<LoadingProgram> make(const ProgramEntries &entries, const LoadingContext &c);

private:
  std::vector<double> pressures_;
  double rate_;
};

} // namespace triaxial
