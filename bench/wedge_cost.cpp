// What the periodic wedge saves: the same dense specimen (radius R, height H, the same packing)
// simulated as the full cylinder (n = 1) and as wedges of 360/n degrees.  Ideally a wedge costs
// 1/n of the full cylinder; the images (their creation at rebuilds, refresh every step, and the
// folding of their forces back to the owners) add to that.
// Image overhead = (wedge time per particle-step) / (full-cylinder time per particle-step) - 1,
// where the full cylinder is made of the wedge's n rotated copies: everything else (density,
// contacts and neighbour pairs per particle, walls) is the same, so the difference is the cost
// of the images less what the wedge's smaller working set saves in the caches.
//
// The timed state is a triaxial specimen, not a loose one: for each n a random packing is
// generated in the 360/n-degree wedge (porosity 0.46) and compacted there, with DEM,
// frictionless, by stress servos on the top platen and on the cylinder to sigma_3 = 100 kPa
// under local damping, until it is at rest with a steady coordination number (Z ~ 5.5, porosity
// ~0.38).  Each n needs its own compaction: a packing periodic over 90 degrees is not periodic
// over 45 or 30 degrees, and a common 15-degree one would leave a hollow core (a centre and its
// 24 copies at one height do not overlap only beyond d / (2 sin 7.5 deg) = 19 mm from the axis).
// The compacted wedge and the full cylinder of its n copies are then timed under the same
// loading (friction 0.3, the top platen pressing at 0.05 m/s, the cylinder servo holding
// sigma_3), in alternating blocks.
// Usage: wedge_cost [--wedge-particles N] [--steps S]   (N: particles of the 90-degree wedge)
// Prints a table, then one JSON object (the last line of stdout).
#include "triaxial/rigid_cylinder.h"
#include "triaxial/stages.h"
#include "dem/boundaries/cylinder_wall.h"
#include "dem/system/dem_system.h"
#include "dem/packing/packing_generator.h"
#include "dem/packing/wedge_region.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

using namespace dem;

namespace {

using Clock = std::chrono::steady_clock;

const double diameter = 5e-3;        // m
const double confining_stress = 1e5; // sigma_3 (Pa)
const double youngs_modulus = 210e9; // steel (Pa)

// Steel spheres, or a softer copy for the first compaction stage.  Friction is fixed at
// construction, so compaction (frictionless, with the energy books for its rest criterion) and
// the timed runs use separate systems.
DemSystem make_system(int sectors, double modulus, bool compaction) {
  PairProperties pp;
  pp.friction = compaction ? 0.0 : 0.3;
  pp.restitution = 0.5;
  DemSettings s;
  s.wedge_sectors = sectors;
  s.skin = 0.1 * diameter;
  s.gravity = Vec3(0, 0, -9.81);
  s.track_energy = compaction;
  // The soft stage leaves overlaps 100^(2/3) = 22 times those of steel at sigma_3 (~0.5% of r).
  s.input_overlap_limit = compaction ? 0.1 : s.input_overlap_limit;
  return DemSystem(MaterialTable::single({"steel", 7800.0, modulus, 0.28}, pp), s);
}

double solid_volume(const std::vector<double> &radii) {
  double v = 0.0;
  for (double r : radii)
    v += 4.0 / 3.0 * M_PI * r * r * r;
  return v;
}

// A compacted wedge packing: centres inside the wedge, the cylinder radius and platen height it
// holds at sigma_3.
struct Compacted {
  std::vector<Vec3> centres;
  std::vector<double> radii;
  double R, H, porosity, coordination;
  std::uint64_t steps, soft_steps = 0; // steps with steel, and before them with E / 100
};

// Brings a packing of the n-sector wedge (cylinder radius R, height H, m) to rest at sigma_3:
// frictionless, so that it densifies rather than jamming loose; stress servos on the top platen
// and the cylinder; Cundall local damping alpha.  Judged over windows of 1,000 steps: done when
// both mean stresses are within 2% of sigma_3, the kinetic energy is below 1% of the elastic
// energy (no flow is left, only a creep that changes Z by ~0.2% per window) and Z changed by less
// than 0.5% since the last window.
Compacted settle(const std::vector<Vec3> &centres, const std::vector<double> &radii, int sectors, double R, double H,
                 double modulus, double alpha) {
  DemSystem sys = make_system(sectors, modulus, true);
  sys.set_local_damping(alpha);
  for (std::size_t i = 0; i < centres.size(); ++i)
    sys.add_particle(centres[i], radii[i], 0);
  // Gain: a fifth of the force error per step (the triaxial program's default); the speed limit,
  // 0.5 m/s (a strain rate ~4/s), only bounds the walls' first approach.
  const StressServo servo{confining_stress, 0.2, 0.5};
  const double angle = 2.0 * M_PI / sectors;
  const std::size_t floor = sys.add_wall(PlaneWall::fixed(Vec3::Zero(), Vec3::UnitZ(), 0));
  const std::size_t top =
      sys.add_wall(PlaneWall::servo(Vec3(0, 0, H), -Vec3::UnitZ(), 0, 0.5 * angle * R * R, servo));
  sys.set_cylinder_wall(CylinderWall::servo(R, 0, servo), floor, top);
  // The triaxial program's consolidation stage with this benchmark's rest criterion in place of
  // its unbalanced-force and creep limits (both off).
  triaxial::RigidCylinder cylinder(sys, servo);
  triaxial::StageSettings stage;
  stage.window = 1000;
  stage.tolerance = 0.02;
  stage.unbalanced = std::numeric_limits<double>::infinity();
  stage.creep_fraction = std::numeric_limits<double>::infinity();
  stage.servo = servo;
  stage.both_platens = false; // the figures quoted in the README were measured so
  triaxial::StageObserver quiet;
  triaxial::Stages stages(sys, floor, top, cylinder, solid_volume(radii), stage, quiet);
  double z_last = 0.0;
  const auto at_rest = [&](const triaxial::Window &) {
    const double z = sys.coordination_number();
    const EnergyBook e = sys.energy();
    const bool rest = e.kinetic() < 1e-2 * (e.elastic_normal + e.elastic_tangential) && std::abs(z - z_last) < 0.005 * z;
    z_last = z;
    return rest;
  };
  const std::uint64_t max_steps = 200000;
  triaxial::Window last;
  if (!stages.consolidate(confining_stress, true, 1.0, max_steps, last, at_rest))
    throw std::runtime_error("compaction of the " + std::to_string(sectors) + "-sector wedge not at rest in " +
                             std::to_string(max_steps) + " steps");
  Compacted c;
  c.R = sys.cylinder_wall().radius();
  c.H = sys.specimen_height();
  const ParticleStore &p = sys.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    c.centres.push_back(sys.wrapped_position(i));
    c.radii.push_back(p.r[i]);
  }
  c.porosity = 1.0 - solid_volume(c.radii) / (0.5 * angle * c.R * c.R * c.H);
  c.coordination = sys.coordination_number();
  c.steps = sys.steps_done();
  return c;
}

// Compaction in two stages.  The rearrangement to a dense packing takes a physical time set by
// sigma_3 and the density, not the stiffness, so it runs with E / 100 (a 10 times longer step)
// and light damping (0.1, which lets the spheres rearrange 2 times faster than 0.3).  Steel then
// only re-equilibrates the contacts (some open: Z falls from ~6.1 to ~5.5), under heavy damping
// (0.7).
Compacted compact(const Packing &loose, int sectors, double R, double H) {
  const Compacted soft = settle(loose.centres, loose.radii, sectors, R, H, youngs_modulus / 100, 0.1);
  Compacted steel = settle(soft.centres, soft.radii, sectors, soft.R, soft.H, youngs_modulus, 0.7);
  steel.soft_steps = soft.steps;
  return steel;
}

// The specimen (radius R, height H, m) between a fixed floor and a top platen pressing down at
// 0.05 m/s (axial strain rate ~0.4/s), inside a frictional cylinder servo holding sigma_3,
// simulated with `sectors` sectors; 500 steps (0.26 ms) let the contacts switch from frictionless
// to frictional and the platen engage before timing.
std::unique_ptr<DemSystem> loaded_specimen(const std::vector<Vec3> &centres, const std::vector<double> &radii,
                                           int sectors, double R, double H) {
  auto sys = std::make_unique<DemSystem>(make_system(sectors, youngs_modulus, false));
  for (std::size_t i = 0; i < centres.size(); ++i)
    sys->add_particle(centres[i], radii[i], 0);
  const std::size_t floor = sys->add_wall(PlaneWall::fixed(Vec3::Zero(), Vec3::UnitZ(), 0));
  const std::size_t top = sys->add_wall(PlaneWall::moving(Vec3(0, 0, H), -Vec3::UnitZ(), 0, Vec3(0, 0, -0.05)));
  sys->set_cylinder_wall(CylinderWall::servo(R, 0, {confining_stress, 0.2, 0.5}), floor, top);
  sys->run(500);
  return sys;
}

double seconds_for(DemSystem &sys, std::uint64_t steps) {
  const auto t0 = Clock::now();
  sys.run(steps);
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

} // namespace

int main(int argc, char **argv) try {
  std::size_t wedge_particles = 5000;
  std::uint64_t steps = 2000;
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
  // The loose specimen holds 4 N spheres at porosity 0.46 (about the densest the generator
  // reaches in a 30-degree wedge) with H = 2 R; compaction shrinks both.
  const double d = diameter, solid = 4.0 * wedge_particles * M_PI / 6 * d * d * d;
  const double R0 = std::cbrt(solid / 0.54 / (2.0 * M_PI)), H0 = 2.0 * R0;
  // The machine may be shared: the S timed steps of each run go in 5 blocks, wedge and full
  // cylinder alternating, and each run's fastest block counts (a block disturbed by another
  // process is slower, never faster).
  const std::uint64_t blocks = std::min<std::uint64_t>(5, steps);
  std::printf("loose specimen R = %.1f mm, H = %.1f mm, porosity 0.46, d = 5 mm; compacted frictionless to "
              "sigma_3 = %.0f kPa; timed: friction 0.3, %llu steps in %llu blocks, 1 thread\n",
              1e3 * R0, 1e3 * H0, confining_stress / 1e3, static_cast<unsigned long long>(steps),
              static_cast<unsigned long long>(blocks));
  std::vector<std::string> rows;
  std::string json = "{\"steps\": " + std::to_string(steps) +
                     ", \"confining_stress\": " + std::to_string(confining_stress) + ", \"wedges\": [";
  for (int n : {4, 8, 12}) {
    PackingSpec spec;
    spec.region = std::make_shared<WedgeRegion>(R0, 0.0, H0, n);
    spec.sizes = SizeDistribution::by_number({d}, {1.0});
    spec.target_porosity = 0.46;
    spec.seed = 7;
    const auto start = Clock::now();
    const Compacted c = compact(PackingGenerator(spec).run(), n, R0, H0);
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    std::printf("n = %d: compacted in %llu (E / 100) + %llu (steel) steps, %.1f s: R = %.2f mm, H = %.2f mm, "
                "porosity %.4f, Z %.2f (frictionless)\n",
                n, static_cast<unsigned long long>(c.soft_steps), static_cast<unsigned long long>(c.steps), seconds,
                1e3 * c.R, 1e3 * c.H, c.porosity, c.coordination);
    // The full cylinder made of the compacted wedge's n rotated copies: the same spheres,
    // density and contact structure, so that only the images differ.
    std::vector<Vec3> centres;
    std::vector<double> radii;
    for (int k = 0; k < n; ++k) {
      const Eigen::AngleAxisd turn(2.0 * M_PI * k / n, Vec3::UnitZ());
      for (std::size_t i = 0; i < c.centres.size(); ++i) {
        centres.push_back(turn * c.centres[i]);
        radii.push_back(c.radii[i]);
      }
    }
    const auto wedge = loaded_specimen(c.centres, c.radii, n, c.R, c.H);
    const auto full = loaded_specimen(centres, radii, 1, c.R, c.H);
    double wedge_step = std::numeric_limits<double>::infinity(), full_step = wedge_step; // s per step
    for (std::uint64_t b = 0; b < blocks; ++b) {
      const std::uint64_t block = steps * (b + 1) / blocks - steps * b / blocks;
      wedge_step = std::min(wedge_step, seconds_for(*wedge, block) / block);
      full_step = std::min(full_step, seconds_for(*full, block) / block);
    }
    const std::size_t wn = wedge->particles().size(), fn = full->particles().size();
    const double ratio = full_step / wedge_step;
    const double overhead = (wedge_step / wn) / (full_step / fn) - 1.0;
    const double wz = wedge->coordination_number(), fz = full->coordination_number();
    char row[256];
    std::snprintf(row, sizeof row, "%4d %8zu %8.4f %7zu %6.2f %9.3f %8zu %6.2f %9.3f %10.2f %6d %13.1f%%", n, wn,
                  c.porosity, wedge->n_images(), wz, 1e3 * wedge_step, fn, fz, 1e3 * full_step, ratio, n,
                  100 * overhead);
    rows.push_back(row);
    json += std::string(n == 4 ? "" : ", ") + "{\"n\": " + std::to_string(n) +
            ", \"wedge_particles\": " + std::to_string(wn) + ", \"porosity\": " + std::to_string(c.porosity) +
            ", \"compaction_steps\": " + std::to_string(c.soft_steps + c.steps) + ", \"images\": " +
            std::to_string(wedge->n_images()) + ", \"wedge_coordination\": " + std::to_string(wz) +
            ", \"wedge_step_ms\": " + std::to_string(1e3 * wedge_step) + ", \"wedge_rebuilds\": " +
            std::to_string(wedge->neighbour_rebuilds()) + ", \"full_particles\": " + std::to_string(fn) +
            ", \"full_coordination\": " + std::to_string(fz) + ", \"full_step_ms\": " +
            std::to_string(1e3 * full_step) + ", \"full_rebuilds\": " + std::to_string(full->neighbour_rebuilds()) +
            ", \"full_over_wedge\": " + std::to_string(ratio) + ", \"ideal\": " + std::to_string(n) +
            ", \"image_overhead\": " + std::to_string(overhead) + "}";
  }
  // Z and the times are those of the timed state (after the timed steps); ms per step of the
  // fastest block.
  std::printf("%4s %8s %8s %7s %6s %9s %8s %6s %9s %10s %6s %14s\n", "n", "wedge N", "porosity", "images",
              "Z", "ms/step", "full N", "Z", "ms/step", "full/wedge", "ideal", "image overhead");
  for (const std::string &r : rows)
    std::printf("%s\n", r.c_str());
  std::printf("%s]}\n", json.c_str());
  return 0;
} catch (const std::exception &e) {
  std::fprintf(stderr, "wedge_cost: %s\n", e.what());
  return 1;
}
