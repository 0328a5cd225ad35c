#pragma once
// The monotonic program: one strain-controlled segment from rest to Loading/Final axial strain
// (strain_path.h: the start ramp, no fall at the end).
#include "loading_program.h"

namespace triaxial {

class Monotonic : public LoadingProgram {
public:
  const char *name() const override { return "monotonic"; }
  double path_strain(const LoadingContext &c) const override { return c.final_axial_strain; }
  void run(Stages &stages, const LoadingContext &c) const override;
};

/// The monotonic program on the consolidated specimen (Stages::begin_loading, then run()): the
/// examples', benchmarks' and tests' shear.
void shear(Stages &stages, double strain_rate, double ramp_strain, double final_strain);

} // namespace triaxial
