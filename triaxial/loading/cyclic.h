#pragma once
// Cycles about a mean: strain-controlled between mean - amplitude and mean + amplitude of the
// axial strain, or of the deviator q (the turns at a stress, strain_path.h).  The specimen is
// loaded from the consolidation to the upper bound, then N cycles each go down to the lower
// bound and back.  One-way cycles stay on one side of the mean's sign (amplitude <= mean: the
// axial stress stays the major one, or the strain compressive); two-way cycles cross it
// (amplitude > mean: extension, sigma_a < sigma_r, or the specimen longer than consolidated).
#include "loading_program.h"
#include "program_entries.h"
#include "strain_path.h"

namespace triaxial {

class Cyclic : public LoadingProgram {
public:
  Cyclic(Target::Kind control, double mean, double amplitude, unsigned int cycles);
  const char *name() const override { return "cyclic"; }
  double path_strain(const LoadingContext &c) const override;
  void run(Stages &stages, const LoadingContext &c) const override;

  static void declare(ProgramEntries &entries);
  static std::unique_ptr<LoadingProgram> make(const ProgramEntries &entries, const LoadingContext &c);

private:
  Target::Kind control_; // strain or deviator
  double mean_, amplitude_;
  unsigned int cycles_;
};

} // namespace triaxial
