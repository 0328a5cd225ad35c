// The default example: one-dimensional compression of a random packing of steel spheres
// between two rigid platens in a box with frictionless side walls.
//   1. generate a random packing (porosity 0.42) in the box;
//   2. consolidate it with the top platen as a stress servo at 50 kPa (Cundall damping on);
//   3. compress it at a constant axial strain rate to 4% axial strain (strain control),
// printing stress, porosity and coordination as it goes, then the timing report.
// Usage: platen_compression [--particles N] [--csv FILE]
#include "dem/dem_system.h"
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

int main(int argc, char **argv) {
  std::size_t n_particles = 2000;
  std::string csv;
  for (int a = 1; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--particles") && a + 1 < argc) {
      n_particles = std::strtoul(argv[++a], nullptr, 10);
    } else if (!std::strcmp(argv[a], "--csv") && a + 1 < argc) {
      csv = argv[++a];
    } else {
      std::fprintf(stderr, "usage: platen_compression [--particles N (>= 100)] [--csv FILE]\n");
      return 2;
    }
  }
  if (n_particles < 100) {
    std::fprintf(stderr, "platen_compression: --particles = %zu is out of range: must be >= 100\n", n_particles);
    return 2;
  }
  try {
    const auto start = std::chrono::steady_clock::now();
    // Steel balls of the seed paper's experiments; side walls frictionless, platens rough.
    const double d = 5e-3, sigma = 50e3, strain_rate = 2.0, final_strain = 0.04;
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

    const double L = 12 * d, H = n_particles * M_PI / 6 * d * d * d / (1 - 0.42) / (L * L);
    PackingSpec spec;
    spec.region = std::make_shared<BoxRegion>(Vec3::Zero(), Vec3(L, L, H));
    spec.sizes = SizeDistribution::by_number({d}, {1.0});
    spec.target_porosity = 0.42;
    spec.n_particles = n_particles;
    spec.seed = 2026;
    const Packing packing = PackingGenerator(spec).run();
    std::printf("packing: %zu spheres of d = %.1f mm in %.0f x %.0f x %.0f mm, porosity %.4f\n",
                packing.centres.size(), 1e3 * d, 1e3 * L, 1e3 * L, 1e3 * H, packing.porosity);

    DemSettings settings;
    settings.local_damping = 0.3;
    DemSystem sys(mats, settings);
    for (std::size_t i = 0; i < packing.centres.size(); ++i)
      sys.add_particle(packing.centres[i], packing.radii[i], ball);
    for (int k = 0; k < 2; ++k) {
      Vec3 n = Vec3::Zero();
      n[k] = 1.0;
      sys.add_wall(PlaneWall::fixed(Vec3::Zero(), n, side));
      sys.add_wall(PlaneWall::fixed(Vec3(L, L, 0), -n, side));
    }
    const std::size_t bottom = sys.add_wall(PlaneWall::fixed(Vec3::Zero(), Vec3::UnitZ(), platen));
    sys.wall(bottom).set_area(L * L);
    StressServo servo;
    servo.target_stress = sigma;
    servo.gain = 2e-6;    // m/s per Pa: 50 kPa of error moves the platen at 0.1 m/s
    servo.max_speed = 0.1;
    const std::size_t top = sys.add_wall(PlaneWall::servo(Vec3(0, 0, H), -Vec3::UnitZ(), platen, L * L, servo));

    double solid = 0.0;
    for (double r : packing.radii)
      solid += 4.0 / 3.0 * M_PI * r * r * r;
    auto porosity = [&] { return 1.0 - solid / (L * L * (sys.wall(top).point().z() - sys.wall(bottom).point().z())); };

    // Consolidation: until the platen stress is within 1% of the target and the kinetic energy
    // is negligible, checked every 1000 steps.
    sys.initialize();
    for (int chunk = 0; chunk < 200; ++chunk) {
      sys.run(1000);
      const double err = std::abs(sys.wall(top).normal_stress() / sigma - 1.0);
      if (chunk > 5 && err < 0.01 && std::abs(sys.wall(top).velocity().z()) < 1e-4)
        break;
    }
    const double h0 = sys.wall(top).point().z() - sys.wall(bottom).point().z();
    std::printf("consolidated at %.1f kPa after %llu steps (dt = %.3g s): height %.2f mm, porosity %.4f\n",
                sys.wall(top).normal_stress() / 1e3, static_cast<unsigned long long>(sys.steps_done()),
                sys.time_step(), 1e3 * h0, porosity());

    // Strain-controlled compression: the top platen moves down at eps_dot * h0.
    sys.set_local_damping(0.0);
    sys.wall(top).set_velocity(Vec3(0, 0, -strain_rate * h0));
    std::ofstream out;
    if (!csv.empty()) {
      out.open(csv);
      out << "axial_strain,sigma_top_pa,sigma_bottom_pa,porosity,coordination_number\n";
    }
    std::printf("%12s %14s %14s %10s %14s\n", "strain [%]", "sigma_top[kPa]", "sigma_bot[kPa]", "porosity",
                "coordination");
    const int rows = 8;
    const double dt_row = final_strain / strain_rate / rows;
    for (int row = 0; row <= rows; ++row) {
      if (row > 0)
        sys.run(static_cast<std::uint64_t>(std::ceil(dt_row / sys.time_step())));
      const double strain = 1.0 - (sys.wall(top).point().z() - sys.wall(bottom).point().z()) / h0;
      const double z = 2.0 * sys.n_contacts() / static_cast<double>(sys.particles().size());
      std::printf("%12.3f %14.2f %14.2f %10.4f %14.3f\n", 100 * strain, sys.wall(top).normal_stress() / 1e3,
                  sys.wall(bottom).normal_stress() / 1e3, porosity(), z);
      if (out)
        out << strain << ',' << sys.wall(top).normal_stress() << ',' << sys.wall(bottom).normal_stress() << ','
            << porosity() << ',' << z << '\n';
    }
    const PhaseTimes &t = sys.phase_times();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("timing: %llu steps, %zu particles, %.2f s stepping (search %.2f s, forces %.2f s, "
                "integration %.2f s), %.2f M particle-steps/s, %.2f s in all\n",
                static_cast<unsigned long long>(sys.steps_done()), sys.particles().size(), t.total(), t.search,
                t.forces, t.integration, sys.particles().size() * static_cast<double>(sys.steps_done()) / t.total() / 1e6,
                wall);
    return 0;
  } catch (const InputError &e) {
    std::fprintf(stderr, "platen_compression: input error: %s\n", e.what());
    return 2;
  } catch (const NumericalInstability &e) {
    std::fprintf(stderr, "platen_compression: %s\n", e.what());
    return 3;
  }
}
