// Energy conservation and the energy balance of the DEM engine.
#include "scenes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

using namespace dem;

namespace {
struct EnergyRun {
  double drift;       ///< |mean E over the last tenth - mean E over the first tenth| / E0
  double fluctuation; ///< max |E - E0| / E0
  double max_elastic; ///< largest elastic energy seen / E0
};

// 1,000 steel spheres on a cubic lattice with a gap of 1% of the diameter and random velocities
// up to 0.5 m/s, in a box of frictionless walls: a dense, collisional packing in which every
// sphere is in and out of contact all the time (about 100 contacts at any instant).
EnergyRun run_elastic_packing(double step_factor, int steps) {
  const double r = 2.5e-3, spacing = 2.02 * r;
  DemSettings s;
  s.track_energy = true;
  s.time_step_factor = step_factor;
  DemSystem sys(scenes::one_material(scenes::steel(), 0.0, 1.0), s);
  scenes::add_lattice(sys, 10, r, spacing, Vec3::Zero(), 0.5, 42);
  scenes::add_box_walls(sys, Vec3::Zero(), Vec3::Constant(10 * spacing), 0);
  sys.initialize();
  const double e0 = sys.energy().mechanical();
  const int samples = 1000, window = samples / 10;
  EnergyRun out{0.0, 0.0, 0.0};
  double first = 0.0, last = 0.0;
  for (int k = 0; k < samples; ++k) {
    sys.run(steps / samples);
    const EnergyBook e = sys.energy();
    out.fluctuation = std::max(out.fluctuation, std::abs(e.mechanical() - e0) / e0);
    out.max_elastic = std::max(out.max_elastic, e.elastic_normal / e0);
    if (k < window)
      first += e.mechanical() / window;
    if (k >= samples - window)
      last += e.mechanical() / window;
  }
  EXPECT_EQ(sys.energy().friction_dissipated, 0.0);
  out.drift = std::abs(last - first) / e0;
  return out;
}
} // namespace

// Frictionless, undamped, elastic: velocity Verlet is symplectic, so the energy
// (kinetic + Hertz elastic) does not drift: over 1e5 steps at the automatic step (0.2 T_R)
// the mean energy of the last tenth of the run differs from that of the first tenth by less
// than 1e-4 of the total.  What remains is the O(dt^2) offset between the measured and the
// conserved (shadow) energy, which sets in as contacts form: below 5e-4, and at half the step
// at most 0.4 of it (2nd order: 0.25, with sampling noise).
TEST(EnergyConservation, FrictionlessElasticPacking) {
  const EnergyRun coarse = run_elastic_packing(0.2, 100000);
  RecordProperty("drift", std::to_string(coarse.drift));
  RecordProperty("fluctuation", std::to_string(coarse.fluctuation));
  EXPECT_LT(coarse.drift, 1e-4);
  EXPECT_LT(coarse.fluctuation, 5e-4);
  EXPECT_GT(coarse.max_elastic, 0.01); // the spheres really were in contact
  const EnergyRun fine = run_elastic_packing(0.1, 200000);
  EXPECT_LT(fine.fluctuation, 0.4 * coarse.fluctuation);
  EXPECT_LT(fine.drift, 1e-4);
}

namespace {
// 512 frictional, damped spheres under gravity in an open box pressed by a platen moving down
// at 0.05 m/s, with rolling friction mu_r on every contact (0: none); returns the books at the
// start and after 20,000 steps.
std::pair<EnergyBook, EnergyBook> dissipative_packing_with_moving_wall(double rolling_friction) {
  const double r = 2.5e-3, spacing = 2.02 * r;
  DemSettings s;
  s.track_energy = true;
  s.gravity = Vec3(0, 0, -9.81);
  PairProperties pp;
  pp.friction = 0.3;
  pp.restitution = 0.6;
  pp.rolling_friction = rolling_friction;
  DemSystem sys(MaterialTable::single(scenes::steel(), pp), s);
  scenes::add_lattice(sys, 8, r, spacing, Vec3::Zero(), 0.3, 7);
  const double L = 8 * spacing;
  scenes::add_open_box(sys, Vec3::Zero(), Vec3::Constant(L), 0);
  // A platen pressing down at 0.05 m/s from just above the top layer.
  sys.add_wall(PlaneWall::moving(Vec3(0, 0, L), -Vec3::UnitZ(), 0, Vec3(0, 0, -0.05)));
  sys.initialize();
  const EnergyBook e_init = sys.energy();
  sys.run(20000);
  return {e_init, sys.energy()};
}

// Two effects make the books close to 1% of the exchanged energy, not to round-off: damping
// (and rolling resistance) is booked with the half-step velocity (first order in the step;
// halving it halves the residual), and the incremental Mindlin spring's |F_t|^2/2k_t is no
// potential when k_t changes with the overlap.
void expect_balanced(const EnergyBook &e_init, const EnergyBook &e) {
  const double exchanged = e.dissipated() + e.wall_work + std::abs(e.gravity_potential - e_init.gravity_potential);
  EXPECT_LT(std::abs(e.balance() - e_init.balance()), 0.01 * exchanged)
      << "dissipated " << e.dissipated() << " J, wall work " << e.wall_work << " J";
}
} // namespace

// With friction, damping, gravity and a moving wall, the balance
// E_mech + dissipated - wall work = E_mech(0) holds to a small fraction of what was dissipated.
TEST(EnergyBalance, DissipativePackingWithMovingWall) {
  const auto [e_init, e] = dissipative_packing_with_moving_wall(0.0);
  EXPECT_GT(e.friction_dissipated, 0.0);
  EXPECT_GT(e.damping_dissipated, 0.0);
  EXPECT_GT(e.wall_work, 0.0);
  EXPECT_EQ(e.rolling_dissipated, 0.0);
  expect_balanced(e_init, e);
}

// The same with rolling friction mu_r = 0.05: its dissipation -M_r . w_rel dt is booked as
// rolling_dissipated and the books close as well as without it.
TEST(EnergyBalance, DissipativePackingWithRollingResistance) {
  const auto [e_init, e] = dissipative_packing_with_moving_wall(0.05);
  EXPECT_GT(e.rolling_dissipated, 0.0);
  EXPECT_GT(e.friction_dissipated, 0.0);
  EXPECT_GT(e.wall_work, 0.0);
  RecordProperty("rolling_fraction_of_dissipated", std::to_string(e.rolling_dissipated / e.dissipated()));
  std::printf("rolling dissipated %.4e J of %.4e J dissipated; residual %.3e J of %.4e J exchanged\n",
              e.rolling_dissipated, e.dissipated(), std::abs(e.balance() - e_init.balance()),
              e.dissipated() + e.wall_work + std::abs(e.gravity_potential - e_init.gravity_potential));
  expect_balanced(e_init, e);
}
