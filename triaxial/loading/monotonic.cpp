#include "monotonic.h"

#include "strain_path.h"

namespace triaxial {

void Monotonic::run(Stages &stages, const LoadingContext &c) const {
  run_segment(stages, c, Target{Target::Kind::strain, c.final_axial_strain}, c.final_axial_strain, true);
}

void shear(Stages &stages, double strain_rate, double ramp_strain, double final_strain) {
  LoadingContext c;
  c.strain_rate = strain_rate, c.ramp_strain = ramp_strain, c.final_axial_strain = final_strain;
  stages.begin_loading();
  Monotonic().run(stages, c);
}

} // namespace triaxial
