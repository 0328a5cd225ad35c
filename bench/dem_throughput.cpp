// Throughput of the DEM engine on a dense, gravity-settled random packing of Hertz-Mindlin
// spheres in a box with frictional walls (the scene the throughput target is set on):
//   d = 5 mm, rho = 7800 kg/m^3, E = 70 GPa, nu = 0.3, mu = 0.3, e = 0.5, dt = 0.2 T_R,
//   neighbour skin 0.1 d.
// Usage: dem_throughput --particles N --steps S [--threads T] [--settle-steps K] [--seed X]
// (K: the most settling steps, default 30,000; settling ends earlier once the contact network
// has formed).
// Prints a human-readable report, then one JSON object (the last lines of stdout).
#include "dem/system/dem_system.h"
#include "dem/packing/packing_generator.h"
#include "peak_memory.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

using namespace dem;

namespace {
struct Options {
  std::size_t particles = 20000;
  std::uint64_t steps = 2000;
  int threads = 1;
  std::uint64_t settle_steps = 30000; ///< at most; settling stops once the contact network has formed
  std::uint64_t seed = 1;
};

[[noreturn]] void usage(const char *msg) {
  std::fprintf(stderr,
               "dem_throughput: %s\nusage: dem_throughput --particles N (>= 10) --steps S (>= 1) "
               "[--threads T (>= 1)] [--settle-steps K (>= 0)] [--seed X]\n",
               msg);
  std::exit(2);
}

Options parse(int argc, char **argv) {
  Options o;
  for (int a = 1; a < argc; ++a) {
    const std::string key = argv[a];
    if (a + 1 >= argc)
      usage(("missing value after " + key).c_str());
    char *end = nullptr;
    const long long v = std::strtoll(argv[++a], &end, 10);
    if (*end != '\0')
      usage(("not an integer: " + key + " " + argv[a]).c_str());
    if (key == "--particles" && v >= 10)
      o.particles = static_cast<std::size_t>(v);
    else if (key == "--steps" && v >= 1)
      o.steps = static_cast<std::uint64_t>(v);
    else if (key == "--threads" && v >= 1)
      o.threads = static_cast<int>(v);
    else if (key == "--settle-steps" && v >= 0)
      o.settle_steps = static_cast<std::uint64_t>(v);
    else if (key == "--seed" && v >= 0)
      o.seed = static_cast<std::uint64_t>(v);
    else
      usage(("unknown option or value out of range: " + key + " " + argv[a]).c_str());
  }
  return o;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
} // namespace

int main(int argc, char **argv) try {
  const Options opt = parse(argc, argv);
  // Start as dense as the generator reliably gets in this box (the looser wall layers weigh
  // more in small boxes: 0.42 needs ~10,000 spheres), so that settling has little left to do.
  const double d = 5e-3, porosity = opt.particles >= 10000 ? 0.42 : 0.44;

  // A box of square footprint, twice as tall as wide, that holds N spheres at that porosity.
  const double volume = opt.particles * M_PI / 6.0 * d * d * d / (1.0 - porosity);
  const double side = std::cbrt(volume / 2.0);
  auto t0 = std::chrono::steady_clock::now();
  PackingSpec spec;
  spec.region = std::make_shared<BoxRegion>(Vec3::Zero(), Vec3(side, side, 2.0 * side));
  spec.sizes = SizeDistribution::by_number({d}, {1.0});
  spec.target_porosity = porosity;
  spec.n_particles = opt.particles;
  spec.seed = opt.seed;
  const Packing packing = PackingGenerator(spec).run();
  const double generate_seconds = seconds_since(t0);

  PairProperties pair;
  pair.friction = 0.3;
  pair.restitution = 0.5;
  const MaterialTable materials = MaterialTable::single({"glass-like", 7800.0, 70e9, 0.3}, pair);
  const int mat = 0;
  DemSettings settings;
  settings.gravity = Vec3(0, 0, -9.81);
  settings.time_step_factor = 0.2;
  settings.skin = 0.1 * d;
  settings.threads = opt.threads;
  settings.local_damping = 0.5; // settling only; off while timing
  DemSystem sys(materials, settings);
  for (std::size_t i = 0; i < packing.centres.size(); ++i)
    sys.add_particle(packing.centres[i], packing.radii[i], mat);
  // Frictional walls: floor and four sides; the top is open.
  sys.add_wall(PlaneWall::fixed(Vec3::Zero(), Vec3::UnitZ(), mat));
  for (int k = 0; k < 2; ++k) {
    Vec3 n = Vec3::Zero();
    n[k] = 1.0;
    sys.add_wall(PlaneWall::fixed(Vec3::Zero(), n, mat));
    sys.add_wall(PlaneWall::fixed(Vec3(side, side, 0.0), -n, mat));
  }
  // Settle under gravity with Cundall damping until the coordination number changes by less
  // than 1% over 1,000 steps (after at least 4,000 steps), or the step budget is spent.
  t0 = std::chrono::steady_clock::now();
  double coordination = 0.0;
  for (std::uint64_t done = 0; done < opt.settle_steps;) {
    const std::uint64_t chunk = std::min<std::uint64_t>(1000, opt.settle_steps - done);
    sys.run(chunk);
    done += chunk;
    const double z = 2.0 * static_cast<double>(sys.n_contacts()) / static_cast<double>(opt.particles);
    const bool formed = done >= 4000 && std::abs(z - coordination) < 0.01 * z;
    coordination = z;
    if (formed)
      break;
  }
  const double settle_seconds = seconds_since(t0);

  sys.set_local_damping(0.0);
  const PhaseTimes before = sys.phase_times();
  const std::uint64_t rebuilds_before = sys.neighbour_rebuilds();
  t0 = std::chrono::steady_clock::now();
  sys.run(opt.steps);
  const double seconds = seconds_since(t0);
  const PhaseTimes &after = sys.phase_times();
  const double search = after.search - before.search, forces = after.forces - before.forces,
               integration = after.integration - before.integration;
  const std::size_t n = sys.particles().size();
  const double rate = static_cast<double>(n) * static_cast<double>(opt.steps) / seconds;
  const double cpp = 2.0 * static_cast<double>(sys.n_contacts()) / static_cast<double>(n);
  const double rss = peak_rss_mb();

  std::printf("packing: %zu spheres, porosity %.4f, max overlap %.2e r, generated in %.2f s; "
              "settled %llu steps in %.2f s\n",
              n, packing.porosity, packing.max_overlap, generate_seconds,
              static_cast<unsigned long long>(sys.steps_done()), settle_seconds);
  std::printf("time step %.4g s (0.2 T_R), %zu neighbour pairs, %zu contacts, %zu wall contacts\n",
              sys.time_step(), sys.n_neighbour_pairs(), sys.n_contacts(), sys.n_wall_contacts());
  std::printf("stepping: %.3f s for %llu steps = %.3f M particle-steps/s on %d thread(s)\n", seconds,
              static_cast<unsigned long long>(opt.steps), rate / 1e6, opt.threads);
  std::printf("{\"n_particles\": %zu, \"steps\": %llu, \"threads\": %d, \"seconds\": %.6f, "
              "\"particle_steps_per_second\": %.0f, \"contacts_per_particle\": %.4f, "
              "\"neighbour_rebuilds\": %llu, \"peak_rss_mb\": %.1f, "
              "\"phases\": {\"search\": %.6f, \"forces\": %.6f, \"integration\": %.6f}}\n",
              n, static_cast<unsigned long long>(opt.steps), opt.threads, seconds, rate, cpp,
              static_cast<unsigned long long>(sys.neighbour_rebuilds() - rebuilds_before), rss, search, forces,
              integration);
  return 0;
} catch (const std::exception &e) {
  std::fprintf(stderr, "dem_throughput: %s\n", e.what());
  return 1;
}
