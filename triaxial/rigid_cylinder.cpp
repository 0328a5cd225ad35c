#include "rigid_cylinder.h"

namespace triaxial {

double RigidCylinder::platen_area() const {
  const double R = sys_.cylinder_wall().radius();
  return 0.5 * sys_.wedge().angle() * R * R;
}

void RigidCylinder::hold(double stress) {
  dem::StressServo s = servo_;
  s.target_stress = stress;
  sys_.cylinder_wall().set_servo(s);
}

} // namespace triaxial
