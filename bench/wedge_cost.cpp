// What the periodic wedge saves: the same specimen (radius R, height H, the same random
// packing density) simulated as the full cylinder (n = 1) and as wedges of 360/n degrees.
// Ideally a wedge costs 1/n of the full cylinder; the images (their creation at rebuilds,
// refresh every step, and the folding of their forces back to the owners) add to that.
// Image overhead = (wedge time per particle-step) / (full-cylinder time per particle-step) - 1,
// where the full cylinder is made of the wedge's n rotated copies: everything else (density,
// contacts per particle, walls) is the same, so the difference is the cost of the images.
// Usage: wedge_cost [--wedge-particles N] [--steps S]   (N: particles of the 90-degree wedge)
// Prints a table, then one JSON object (the last line of stdout).
#include "dem/cylinder_wall.h"
#include "dem/dem_system.h"
#include "dem/packing_generator.h"
#include "dem/wedge_region.h"

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

using namespace dem;

namespace {

struct Cost {
  std::size_t particles, images;
  double seconds, contacts_per_particle;
};

// The specimen between a fixed floor and a top platen pressing down at 0.05 m/s, inside a fixed
// frictional rigid cylinder, simulated with `sectors` sectors; 500 steps to form contacts, then
// `steps` timed steps.
Cost run(const std::vector<Vec3> &centres, const std::vector<double> &radii, int sectors, double R, double H,
         std::uint64_t steps) {
  PairProperties pp;
  pp.friction = 0.3;
  pp.restitution = 0.5;
  const MaterialTable mats = MaterialTable::single({"steel", 7800.0, 210e9, 0.28}, pp);
  const int steel = 0;
  DemSettings s;
  s.wedge_sectors = sectors;
  s.skin = 0.1 * 5e-3;
  s.gravity = Vec3(0, 0, -9.81);
  DemSystem sys(mats, s);
  for (std::size_t i = 0; i < centres.size(); ++i)
    sys.add_particle(centres[i], radii[i], steel);
  const std::size_t floor = sys.add_wall(PlaneWall::fixed(Vec3::Zero(), Vec3::UnitZ(), steel));
  const std::size_t top = sys.add_wall(PlaneWall::moving(Vec3(0, 0, H), -Vec3::UnitZ(), steel, Vec3(0, 0, -0.05)));
  sys.set_cylinder_wall(CylinderWall::fixed(R, steel), floor, top);
  sys.run(500);
  const auto t0 = std::chrono::steady_clock::now();
  sys.run(steps);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return {sys.particles().size(), sys.n_images(), seconds, sys.coordination_number()};
}

} // namespace

int main(int argc, char **argv) try {
  std::size_t wedge_particles = 5000;
  std::uint64_t steps = 500;
  for (int a = 1; a + 1 < argc; a += 2) {
    if (!std::strcmp(argv[a], "--wedge-particles"))
      wedge_particles = std::strtoul(argv[a + 1], nullptr, 10);
    else if (!std::strcmp(argv[a], "--steps"))
      steps = std::strtoull(argv[a + 1], nullptr, 10);
    else {
      std::fprintf(stderr, "usage: wedge_cost [--wedge-particles N (>= 100)] [--steps S (>= 1)]\n");
      return 2;
    }
  }
  if ((argc - 1) % 2 != 0 || wedge_particles < 100 || steps < 1) {
    std::fprintf(stderr, "usage: wedge_cost [--wedge-particles N (>= 100)] [--steps S (>= 1)]\n");
    return 2;
  }
  // The specimen holds 4 N spheres at porosity 0.46 (about the densest the generator reaches in
  // a 30-degree wedge) with H = 2 R.
  const double d = 5e-3, solid = 4.0 * wedge_particles * M_PI / 6 * d * d * d;
  const double R = std::cbrt(solid / 0.54 / (2.0 * M_PI)), H = 2.0 * R;
  std::printf("specimen R = %.1f mm, H = %.1f mm, porosity 0.46, d = 5 mm; %llu timed steps\n", 1e3 * R, 1e3 * H,
              static_cast<unsigned long long>(steps));
  std::printf("%4s %10s %8s %10s %12s %10s %10s %8s %14s %6s\n", "n", "wedge N", "images", "wedge s", "full N",
              "full s", "full/wedge", "ideal", "image overhead", "Z");
  std::string json = "{\"steps\": " + std::to_string(steps) + ", \"wedges\": [";
  for (int n : {4, 8, 12}) {
    // The wedge's packing and the full cylinder made of its n rotated copies: the same
    // spheres, density and contact structure, so that only the images differ.
    PackingSpec spec;
    spec.region = std::make_shared<WedgeRegion>(R, 0.0, H, n);
    spec.sizes = SizeDistribution::by_number({d}, {1.0});
    spec.target_porosity = 0.46;
    spec.seed = 7;
    const Packing wedge = PackingGenerator(spec).run();
    std::vector<Vec3> centres;
    std::vector<double> radii;
    for (int k = 0; k < n; ++k) {
      const Eigen::AngleAxisd turn(2.0 * M_PI * k / n, Vec3::UnitZ());
      for (std::size_t i = 0; i < wedge.centres.size(); ++i) {
        centres.push_back(turn * wedge.centres[i]);
        radii.push_back(wedge.radii[i]);
      }
    }
    const Cost w = run(wedge.centres, wedge.radii, n, R, H, steps);
    const Cost full = run(centres, radii, 1, R, H, steps);
    const double ratio = full.seconds / w.seconds;
    const double overhead = (w.seconds / w.particles) / (full.seconds / full.particles) - 1.0;
    std::printf("%4d %10zu %8zu %10.3f %12zu %10.3f %10.2f %8d %13.1f%% %6.2f\n", n, w.particles, w.images,
                w.seconds, full.particles, full.seconds, ratio, n, 100 * overhead, w.contacts_per_particle);
    json += std::string(n == 4 ? "" : ", ") + "{\"n\": " + std::to_string(n) + ", \"wedge_particles\": " +
            std::to_string(w.particles) + ", \"images\": " + std::to_string(w.images) +
            ", \"wedge_seconds\": " + std::to_string(w.seconds) + ", \"full_particles\": " +
            std::to_string(full.particles) + ", \"full_seconds\": " + std::to_string(full.seconds) +
            ", \"full_over_wedge\": " + std::to_string(ratio) + ", \"ideal\": " + std::to_string(n) +
            ", \"image_overhead\": " + std::to_string(overhead) + "}";
  }
  std::printf("%s]}\n", json.c_str());
  return 0;
} catch (const std::exception &e) {
  std::fprintf(stderr, "wedge_cost: %s\n", e.what());
  return 1;
}
