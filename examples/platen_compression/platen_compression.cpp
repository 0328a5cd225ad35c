// The default example: a "true triaxial" compression of a random packing of steel spheres
// between two rigid platens in a box whose two movable side walls hold the lateral stress.
//   1. generate a random packing (porosity 0.45) in the box;
//   2. consolidate it isotropically to sigma_3 = 50 kPa (top platen and two side walls are
//      stress servos, Cundall damping on);
//   3. shear it: the top platen starts from rest, reaches a constant axial strain rate at 0.2%
//      axial strain (dem/loading_ramp.h) and moves on to 5% while the side walls keep sigma_3
//      (strain control), printing stresses, volume change and coordination as it goes, then
//      the timing report.
// Usage: platen_compression [--particles N] [--csv FILE]
#include "dem/dem_system.h"
#include "dem/loading_ramp.h"
#include "dem/packing_generator.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>

using namespace dem;

namespace {

// The specimen: a fixed floor and fixed walls at x = 0 and y = 0; the walls at x = L, y = L
// and the top platen move.  Stresses are compressive positive (Pa).
struct Specimen {
  DemSystem &sys;
  std::size_t x_wall, y_wall, top;
  double width() const { return sys.wall(x_wall).point().x(); }
  double depth() const { return sys.wall(y_wall).point().y(); }
  double height() const { return sys.wall(top).point().z(); }
  double volume() const { return width() * depth() * height(); }
  // The side walls' areas change with the specimen: keep their stresses true.
  void update_areas() {
    sys.wall(x_wall).set_area(depth() * height());
    sys.wall(y_wall).set_area(width() * height());
    sys.wall(top).set_area(width() * depth());
  }
  double sigma_lateral() const { return 0.5 * (sys.wall(x_wall).normal_stress() + sys.wall(y_wall).normal_stress()); }
};

// Runs `steps` steps and returns the time-averaged axial and lateral stresses (Pa): single
// steps see the servo's stress fluctuate with the contacts that make and break.  `before`
// is called before each step (the platen's speed during the shear).
template <class Before>
std::pair<double, double> run_averaged(Specimen &s, std::uint64_t steps, Before before) {
  double axial = 0.0, lateral = 0.0;
  for (std::uint64_t k = 0; k < steps; ++k) {
    before();
    s.sys.step();
    s.update_areas();
    axial += s.sys.wall(s.top).normal_stress() / steps;
    lateral += s.sigma_lateral() / steps;
  }
  return {axial, lateral};
}

} // namespace

int main(int argc, char **argv) {
  std::size_t n_particles = 2000;
  std::string csv;
  for (int a = 1; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--particles") && a + 1 < argc) {
      n_particles = std::strtoul(argv[++a], nullptr, 10);
    } else if (!std::strcmp(argv[a], "--csv") && a + 1 < argc) {
      csv = argv[++a];
    } else {
      std::fprintf(stderr, "usage: platen_compression [--particles N (>= 200)] [--csv FILE]\n");
      return 2;
    }
  }
  if (n_particles < 200) {
    std::fprintf(stderr, "platen_compression: --particles = %zu is out of range: must be >= 200\n", n_particles);
    return 2;
  }
  try {
    const auto start = std::chrono::steady_clock::now();
    // Chrome-steel balls of the seed paper's experiments; side walls frictionless, platens rough.
    const double d = 5e-3, sigma3 = 50e3, strain_rate = 1.0, final_strain = 0.05;
    MaterialTable mats;
    const int ball = mats.add({"chrome steel", 7800.0, 210e9, 0.28});
    const int side = mats.add({"side wall", 7800.0, 210e9, 0.28});
    const int platen = mats.add({"platen", 7800.0, 210e9, 0.28});
    auto pair = [&](int a, int b, double mu) {
      PairProperties p;
      p.friction = mu;
      p.restitution = 0.5;
      mats.set_pair(a, b, p);
    };
    pair(ball, ball, 0.096);
    pair(ball, side, 0.0);
    pair(ball, platen, 0.228);

    // A box twice as tall as wide holding N spheres at porosity 0.45.
    const double porosity = 0.45, solid = n_particles * M_PI / 6 * d * d * d;
    const double L = std::cbrt(solid / (1 - porosity) / 2), H = 2 * L;
    PackingSpec spec;
    spec.region = std::make_shared<BoxRegion>(Vec3::Zero(), Vec3(L, L, H));
    spec.sizes = SizeDistribution::by_number({d}, {1.0});
    spec.target_porosity = porosity;
    spec.n_particles = n_particles;
    spec.seed = 2026;
    const Packing packing = PackingGenerator(spec).run();
    std::printf("packing: %zu spheres of d = %.1f mm in %.1f x %.1f x %.1f mm, porosity %.4f\n",
                packing.centres.size(), 1e3 * d, 1e3 * L, 1e3 * L, 1e3 * H, packing.porosity);

    DemSettings settings;
    settings.local_damping = 0.3;
    DemSystem sys(mats, settings);
    for (std::size_t i = 0; i < packing.centres.size(); ++i)
      sys.add_particle(packing.centres[i], packing.radii[i], ball);
    // Each step a servo wall removes a fifth of its force error at its contact stiffness; a
    // slow integral (time constant 4 / gain steps, critically damped) makes it hold the
    // measured stress, viscous contact forces included.
    StressServo servo;
    servo.target_stress = sigma3;
    servo.gain = 0.2;
    servo.max_speed = 0.05;
    servo.averaging_steps = 4.0 / servo.gain;
    sys.add_wall(PlaneWall::fixed(Vec3::Zero(), Vec3::UnitX(), side));
    sys.add_wall(PlaneWall::fixed(Vec3::Zero(), Vec3::UnitY(), side));
    sys.add_wall(PlaneWall::fixed(Vec3::Zero(), Vec3::UnitZ(), platen));
    Specimen s{sys,
               sys.add_wall(PlaneWall::servo(Vec3(L, 0, 0), -Vec3::UnitX(), side, L * H, servo)),
               sys.add_wall(PlaneWall::servo(Vec3(0, L, 0), -Vec3::UnitY(), side, L * H, servo)),
               sys.add_wall(PlaneWall::servo(Vec3(0, 0, H), -Vec3::UnitZ(), platen, L * L, servo))};

    // Consolidation: until the stresses averaged over 2,000 steps are within 1% of sigma_3 and
    // the specimen no longer creeps (strain rates below 1% of the shearing rate: a platen still
    // moving with the specimen carries viscous forces that vanish when the shear starts).
    sys.initialize();
    bool consolidated = false;
    const std::uint64_t window = 2000;
    for (int chunk = 0; chunk < 100 && !consolidated; ++chunk) {
      const double h = s.height(), v = s.volume();
      const auto [axial, lateral] = run_averaged(s, window, [] {});
      const double creep = std::max(std::abs(s.height() / h - 1), std::abs(s.volume() / v - 1)) /
                           (window * sys.time_step());
      consolidated = std::abs(axial / sigma3 - 1) < 0.01 && std::abs(lateral / sigma3 - 1) < 0.01 &&
                     creep < 0.01 * strain_rate;
    }
    if (!consolidated)
      throw NumericalInstability("consolidation did not reach sigma_3 = 50 kPa within 1% in 200,000 steps");
    const double h0 = s.height(), v0 = s.volume();
    std::printf("consolidated to %.1f kPa after %llu steps (dt = %.3g s): %.2f x %.2f x %.2f mm, porosity %.4f\n",
                sigma3 / 1e3, static_cast<unsigned long long>(sys.steps_done()), sys.time_step(),
                1e3 * s.width(), 1e3 * s.depth(), 1e3 * h0, 1 - solid / v0);

    // Shearing: the top platen moves down at eps_dot h0; the inertial number
    // I = eps_dot d sqrt(rho / p) = 1 * 5e-3 * sqrt(7800 / 5e4) = 2e-3 keeps it near quasi-static.
    sys.set_local_damping(0.0);
    const double ramp_strain = 0.002, t_ramp = ramp_time(ramp_strain, strain_rate), t0 = sys.time();
    const auto platen_speed = [&] {
      sys.wall(s.top).set_velocity(Vec3(0, 0, -ramp_speed(sys.time() - t0, t_ramp, strain_rate * h0)));
    };
    std::ofstream out;
    if (!csv.empty()) {
      out.open(csv);
      out << "axial_strain,volumetric_strain,sigma_axial_pa,sigma_lateral_pa,stress_ratio,coordination_number\n";
    }
    std::printf("%10s %10s %14s %14s %8s %13s\n", "eps_a[%]", "eps_v[%]", "sigma_1[kPa]", "sigma_3[kPa]",
                "s1/s3", "coordination");
    const int rows = 10;
    double peak_ratio = 0.0, peak_strain = 0.0;
    for (int row = 1; row <= rows; ++row) {
      // The ramp's half of its strain (ramp_strain / 2 less travel) is added to the first row.
      const double row_time = final_strain / strain_rate / rows + (row == 1 ? 0.5 * t_ramp : 0.0);
      const auto [axial, lateral] =
          run_averaged(s, static_cast<std::uint64_t>(std::ceil(row_time / sys.time_step())), platen_speed);
      const double eps_a = 1 - s.height() / h0, eps_v = 1 - s.volume() / v0;
      const double z = 2.0 * sys.n_contacts() / static_cast<double>(sys.particles().size());
      if (axial / lateral > peak_ratio) {
        peak_ratio = axial / lateral;
        peak_strain = eps_a;
      }
      std::printf("%10.3f %10.3f %14.2f %14.2f %8.3f %13.3f\n", 100 * eps_a, 100 * eps_v, axial / 1e3, lateral / 1e3,
                  axial / lateral, z);
      if (out)
        out << eps_a << ',' << eps_v << ',' << axial << ',' << lateral << ',' << axial / lateral << ',' << z << '\n';
    }
    std::printf("peak stress ratio sigma_1/sigma_3 = %.3f at %.2f%% axial strain\n", peak_ratio, 100 * peak_strain);
    const PhaseTimes &t = sys.phase_times();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("timing: %llu steps, %zu particles, %.2f s stepping (search %.2f s, forces %.2f s, "
                "integration %.2f s), %.2f M particle-steps/s, %.2f s in all\n",
                static_cast<unsigned long long>(sys.steps_done()), sys.particles().size(), t.total(), t.search,
                t.forces, t.integration,
                sys.particles().size() * static_cast<double>(sys.steps_done()) / t.total() / 1e6, wall);
    return 0;
  } catch (const InputError &e) {
    std::fprintf(stderr, "platen_compression: input error: %s\n", e.what());
    return 2;
  } catch (const NumericalInstability &e) {
    std::fprintf(stderr, "platen_compression: %s\n", e.what());
    return 3;
  }
}
