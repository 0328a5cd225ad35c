// A stress-servo platen on a packing settles at the target normal stress.
#include "scenes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace dem;

// 512 steel spheres in a box with frictional fixed side walls and bottom; the top platen is a
// servo at 100 kPa.  Cundall local damping (alpha = 0.3) makes the packing quasi-static.  Once
// settled, the platen stress averaged over 2,000 steps is within 1% of the target, and so is
// the bottom wall's (static equilibrium; no gravity).
TEST(ServoWall, SettlesAtTheTargetStress) {
  const double r = 2.5e-3, spacing = 2.05 * r, L = 8 * spacing, target = 100e3;
  DemSettings s;
  s.local_damping = 0.3;
  DemSystem sys(scenes::one_material(scenes::steel(), 0.2, 0.5), s);
  scenes::add_lattice(sys, 8, r, spacing, Vec3::Zero(), 0.0, 3, 0.9 * r);
  const std::size_t bottom = scenes::add_open_box(sys, Vec3::Zero(), Vec3::Constant(L), 0);
  StressServo servo;
  servo.target_stress = target;
  // Each step the platen removes a fifth of its force error at its current contact stiffness.
  servo.gain = 0.2;
  servo.max_speed = 0.1;
  const std::size_t top = sys.add_wall(PlaneWall::servo(Vec3(0, 0, L + 0.1 * r), -Vec3::UnitZ(), 0, L * L, servo));
  sys.wall(bottom).set_area(L * L);
  sys.run(60000);
  double top_mean = 0.0, bottom_mean = 0.0;
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    sys.step();
    top_mean += sys.wall(top).normal_stress() / n;
    bottom_mean += sys.wall(bottom).normal_stress() / n;
  }
  EXPECT_NEAR(top_mean / target, 1.0, 0.01);
  EXPECT_NEAR(bottom_mean / target, 1.0, 0.01);
  EXPECT_LT(std::abs(sys.wall(top).velocity().z()), 1e-3); // it has stopped
}
