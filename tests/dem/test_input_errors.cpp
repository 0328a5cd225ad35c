// Bad parameters are refused with a message that names the quantity and its allowed range.
#include "dem/system/time_step.h"
#include "expect_error.h"
#include "scenes.h"

#include <gtest/gtest.h>

using namespace dem;

TEST(InputErrors, MaterialProperties) {
  MaterialTable t;
  expect_input_error([&] { t.add({"latex", 1000, -1e6, 0.3}); }, {"Young's modulus", "-1000000", "> 0"});
  expect_input_error([&] { t.add({"rubber", 1000, 1e6, 0.5}); }, {"Poisson's ratio", "0.5", "(-1, 0.5)"});
  expect_input_error([&] { t.add({"void", 0, 1e6, 0.3}); }, {"density", "> 0"});
  const int a = t.add(scenes::steel());
  PairProperties p;
  p.friction = -0.1;
  expect_input_error([&] { t.set_pair(a, a, p); }, {"friction", "-0.1", ">= 0"});
  p.friction = 0.1;
  p.restitution = 1.2;
  expect_input_error([&] { t.set_pair(a, a, p); }, {"restitution", "1.2", "[1e-4, 1]"});
  p.restitution = 0.0;
  expect_input_error([&] { t.set_pair(a, a, p); }, {"pair (steel, steel)", "restitution", "[1e-4, 1]"});
  expect_input_error([&] { t.set_pair(a, 3, PairProperties()); }, {"material id", "3"});
}

TEST(InputErrors, ParticlesAndSettings) {
  DemSystem sys(scenes::one_material(scenes::steel(), 0.3, 0.5), DemSettings());
  expect_input_error([&] { sys.add_particle(Vec3::Zero(), -1e-3, 0); }, {"radius", "-0.001", "> 0"});
  expect_input_error([&] { sys.add_particle(Vec3::Zero(), 1e-3, 2); }, {"material id", "2", "[0, 0]"});
  DemSettings bad;
  bad.local_damping = 1.0;
  expect_input_error([&] { DemSystem(scenes::one_material(scenes::steel(), 0.3, 0.5), bad); },
                     {"local damping", "[0, 1)"});
  bad = DemSettings();
  bad.time_step_factor = 0.0;
  expect_input_error([&] { DemSystem(scenes::one_material(scenes::steel(), 0.3, 0.5), bad); },
                     {"time step factor", "(0, 1]"});
  StressServo servo; // all zero
  expect_input_error([&] { PlaneWall::servo(Vec3::Zero(), Vec3::UnitZ(), 0, 1.0, servo); },
                     {"servo target stress", "> 0"});
}

TEST(InputErrors, OverlappingInputPacking) {
  DemSystem sys(scenes::one_material(scenes::steel(), 0.3, 0.5), DemSettings());
  sys.add_particle(Vec3(0, 0, 0), 1e-3, 0);
  sys.add_particle(Vec3(1.95e-3, 0, 0), 1e-3, 0); // 5% overlap; the default limit is 2%
  expect_input_error([&] { sys.initialize(); }, {"overlap of particles 0 and 1", "0.05", "<= 0.02"});
}

// The automatic step is factor x T_R; for steel spheres of r = 2.5 mm (G = 82 GPa, nu = 0.28)
// T_R = pi r sqrt(rho/G) / (0.1631 nu + 0.8766) = 2.62 us.  A user step above T_R is refused
// with a message naming both, and accepted when forced.
TEST(TimeStep, AutomaticAndRefusedAboveCritical) {
  const Material st = scenes::steel();
  const double tr = rayleigh_time(2.5e-3, st);
  EXPECT_NEAR(tr, M_PI * 2.5e-3 * std::sqrt(7800 / (210e9 / 2.56)) / (0.1631 * 0.28 + 0.8766), 1e-15);
  EXPECT_NEAR(tr, 2.62e-6, 0.01e-6);
  {
    DemSystem sys(scenes::one_material(st, 0.3, 0.5), DemSettings());
    sys.add_particle(Vec3::Zero(), 2.5e-3, 0);
    sys.add_particle(Vec3(1, 0, 0), 1.0e-3, 0); // the smaller sphere sets the step
    sys.initialize();
    EXPECT_DOUBLE_EQ(sys.time_step(), 0.2 * rayleigh_time(1.0e-3, st));
  }
  DemSettings s;
  s.time_step = 1.5 * tr;
  DemSystem refused(scenes::one_material(st, 0.3, 0.5), s);
  refused.add_particle(Vec3::Zero(), 2.5e-3, 0);
  expect_input_error([&] { refused.initialize(); }, {"time step", "above the critical step", "Rayleigh"});
  s.force_time_step = true;
  DemSystem forced(scenes::one_material(st, 0.3, 0.5), s);
  forced.add_particle(Vec3::Zero(), 2.5e-3, 0);
  forced.initialize();
  EXPECT_DOUBLE_EQ(forced.time_step(), 1.5 * tr);
}

// A blow-up is detected and reported, not carried on: a forced step 30x the critical one
// lets two fast spheres interpenetrate deeply within one step.
TEST(InstabilityDetection, ExcessiveOverlapIsReported) {
  const Material st = scenes::steel();
  DemSettings s;
  s.time_step = 30 * rayleigh_time(1e-3, st);
  s.force_time_step = true;
  DemSystem sys(scenes::one_material(st, 0.3, 1.0), s);
  sys.add_particle(Vec3(0, 0, 0), 1e-3, 0, Vec3(5, 0, 0));
  sys.add_particle(Vec3(2.01e-3, 0, 0), 1e-3, 0, Vec3(-5, 0, 0));
  try {
    sys.run(1000);
    ADD_FAILURE() << "no instability detected";
  } catch (const common::NumericalInstability &e) {
    EXPECT_NE(std::string(e.what()).find("reduce the time step"), std::string::npos) << e.what();
  }
}

// Walls see the owned particles only: in a periodic wedge only horizontal walls moving along z
// are invariant under the wedge's turns; any other is refused with what is allowed.
TEST(InputErrors, NonHorizontalWallInAWedge) {
  DemSettings s;
  s.wedge_sectors = 4;
  DemSystem sys(scenes::one_material(scenes::steel(), 0.3, 0.5), s);
  expect_input_error([&] { sys.add_wall(PlaneWall::fixed(Vec3(0.01, 0, 0), -Vec3::UnitX(), 0)); },
                     {"plane wall 0", "periodic wedge of 4 sectors", "only horizontal walls"});
  expect_input_error([&] { sys.add_wall(PlaneWall::fixed(Vec3::Zero(), Vec3(0, 0.1, 1), 0)); },
                     {"only horizontal walls"});
  expect_input_error(
      [&] { sys.add_wall(PlaneWall::moving(Vec3::Zero(), Vec3::UnitZ(), 0, Vec3(1e-3, 0, 0))); },
      {"velocity (0.001, 0, 0)", "moving along z"});
  EXPECT_EQ(sys.add_wall(PlaneWall::fixed(Vec3::Zero(), Vec3::UnitZ(), 0)), 0u);
  EXPECT_EQ(sys.add_wall(PlaneWall::moving(Vec3(0, 0, 0.01), -Vec3::UnitZ(), 0, Vec3(0, 0, -0.1))), 1u);
  // Without periodicity any wall is fine.
  DemSystem box(scenes::one_material(scenes::steel(), 0.3, 0.5), DemSettings());
  EXPECT_EQ(box.add_wall(PlaneWall::fixed(Vec3(0.01, 0, 0), -Vec3::UnitX(), 0)), 0u);
}
