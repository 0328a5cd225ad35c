// The default example: a "true triaxial" compression of a random packing of steel spheres
// between two rigid platens in a box whose two movable side walls hold the lateral stress.
//   1. generate a random packing (porosity 0.45) in the box;
//   2. consolidate it isotropically to sigma_3 = 50 kPa (top platen and two side walls are
//      stress servos, Cundall damping on);
//   3. shear it: the top platen starts from rest, reaches a constant axial strain rate at 0.2%
//      axial strain (dem/boundaries/loading_ramp.h) and moves on to 5% while the side walls keep sigma_3
//      (strain control), printing stresses, volume change and coordination as it goes, then
//      the timing report.
// The stages are those of `triaxial` (triaxial::Stages); the two servo side walls are
// the lateral boundary (BoxSides).
// Usage: platen_compression [--particles N] [--csv FILE]
#include "triaxial/loading/monotonic.h"
#include "triaxial/stages.h"
#include "dem/system/dem_system.h"
#include "dem/packing/packing_generator.h"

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
// and the top platen move.  The two moving side walls are its lateral boundary.  Stresses are
// compressive positive (Pa).
class BoxSides : public triaxial::LateralBoundary {
public:
  BoxSides(DemSystem &sys, std::size_t x_wall, std::size_t y_wall, std::size_t top, const StressServo &servo)
      : sys_(sys), x_(x_wall), y_(y_wall), top_(top), servo_(servo) {}
  double width() const { return sys_.wall(x_).point().x(); }
  double depth() const { return sys_.wall(y_).point().y(); }
  double height() const { return sys_.wall(top_).point().z(); }
  double radial_stress() const override {
    return 0.5 * (sys_.wall(x_).normal_stress() + sys_.wall(y_).normal_stress());
  }
  double platen_area() const override { return width() * depth(); }
  double volume() const override { return width() * depth() * height(); }
  void hold(double stress) override {
    StressServo s = servo_;
    s.target_stress = stress;
    sys_.wall(x_).set_servo(depth() * height(), s);
    sys_.wall(y_).set_servo(width() * height(), s);
  }
  void fix() override {
    sys_.wall(x_).set_velocity(Vec3::Zero());
    sys_.wall(y_).set_velocity(Vec3::Zero());
  }
  // The side walls' areas change with the specimen: keep their stresses true.
  void update() override {
    sys_.wall(x_).set_area(depth() * height());
    sys_.wall(y_).set_area(width() * height());
  }

private:
  DemSystem &sys_;
  std::size_t x_, y_, top_;
  StressServo servo_;
};

// The shear table: a row per `row_strain` of axial strain, the stresses averaged over its steps
// (single steps see them fluctuate with the contacts that make and break).
class ShearTable : public triaxial::StageObserver {
public:
  ShearTable(DemSystem &sys, const BoxSides &box, std::size_t top, double row_strain, std::ofstream &csv)
      : sys_(sys), box_(box), top_(top), row_strain_(row_strain), csv_(csv) {}
  void start() {
    h0_ = box_.height(), v0_ = box_.volume();
    std::printf("%10s %10s %14s %14s %8s %13s\n", "eps_a[%]", "eps_v[%]", "sigma_1[kPa]", "sigma_3[kPa]", "s1/s3",
                "coordination");
  }
  bool record_contacts(triaxial::Stage, bool) override { return false; }
  void after_step(triaxial::Stage stage) override {
    if (stage != triaxial::Stage::shear)
      return;
    axial_ += sys_.wall(top_).normal_stress(), lateral_ += box_.radial_stress(), ++n_;
    const double eps_a = 1 - box_.height() / h0_;
    if (eps_a < next_ * row_strain_ - 1e-12)
      return;
    ++next_;
    const double axial = axial_ / n_, lateral = lateral_ / n_, eps_v = 1 - box_.volume() / v0_;
    const double z = 2.0 * sys_.n_contacts() / static_cast<double>(sys_.particles().size());
    if (axial / lateral > peak_ratio) {
      peak_ratio = axial / lateral;
      peak_strain = eps_a;
    }
    std::printf("%10.3f %10.3f %14.2f %14.2f %8.3f %13.3f\n", 100 * eps_a, 100 * eps_v, axial / 1e3, lateral / 1e3,
                axial / lateral, z);
    if (csv_)
      csv_ << eps_a << ',' << eps_v << ',' << axial << ',' << lateral << ',' << axial / lateral << ',' << z << '\n';
    axial_ = lateral_ = 0.0, n_ = 0;
  }
  double peak_ratio = 0.0, peak_strain = 0.0;

private:
  DemSystem &sys_;
  const BoxSides &box_;
  std::size_t top_;
  double row_strain_, h0_ = 0.0, v0_ = 0.0, axial_ = 0.0, lateral_ = 0.0;
  std::uint64_t n_ = 0;
  int next_ = 1;
  std::ofstream &csv_;
};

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
    // measured stress, viscous contact forces included.  The side walls start fixed: the
    // consolidation makes them servos (BoxSides::hold).
    StressServo servo;
    servo.target_stress = sigma3;
    servo.gain = 0.2;
    servo.max_speed = 0.05;
    servo.averaging_steps = 4.0 / servo.gain;
    sys.add_wall(PlaneWall::fixed(Vec3::Zero(), Vec3::UnitX(), side));
    sys.add_wall(PlaneWall::fixed(Vec3::Zero(), Vec3::UnitY(), side));
    const std::size_t bottom = sys.add_wall(PlaneWall::fixed(Vec3::Zero(), Vec3::UnitZ(), platen));
    const std::size_t x_wall = sys.add_wall(PlaneWall::fixed(Vec3(L, 0, 0), -Vec3::UnitX(), side));
    const std::size_t y_wall = sys.add_wall(PlaneWall::fixed(Vec3(0, L, 0), -Vec3::UnitY(), side));
    const std::size_t top = sys.add_wall(PlaneWall::servo(Vec3(0, 0, H), -Vec3::UnitZ(), platen, L * L, servo));
    BoxSides box(sys, x_wall, y_wall, top, servo);
    std::ofstream out;
    if (!csv.empty()) {
      out.open(csv);
      out << "axial_strain,volumetric_strain,sigma_axial_pa,sigma_lateral_pa,stress_ratio,coordination_number\n";
    }
    const double ramp_strain = 0.002, rows = 10;
    ShearTable table(sys, box, top, final_strain / rows, out);
    triaxial::StageSettings stage; // windows of 2,000 steps, 1% of sigma_3, no creep (1% of the rate)
    stage.servo = servo;
    stage.both_platens = false; // each direction one servo wall: the top platen, as the sides
    sys.initialize();
    triaxial::Stages stages(sys, bottom, top, box, solid, stage, table);

    // Consolidation: until the stresses averaged over a window are within 1% of sigma_3, the
    // unbalanced force ratio is below 1% and the specimen no longer creeps (strain rates below
    // 1% of the shearing rate: a platen still moving with the specimen carries viscous forces
    // that vanish when the shear starts).
    triaxial::Window w;
    if (!stages.consolidate(sigma3, true, strain_rate, 200000, w))
      throw NumericalInstability("consolidation did not reach sigma_3 = 50 kPa within 1% in 200,000 steps");
    std::printf("consolidated to %.1f kPa after %llu steps (dt = %.3g s): %.2f x %.2f x %.2f mm, porosity %.4f\n",
                sigma3 / 1e3, static_cast<unsigned long long>(sys.steps_done()), sys.time_step(), 1e3 * box.width(),
                1e3 * box.depth(), 1e3 * box.height(), stages.porosity());

    // Shearing: the top platen moves down at eps_dot h0; the inertial number
    // I = eps_dot d sqrt(rho / p) = 1 * 5e-3 * sqrt(7800 / 5e4) = 2e-3 keeps it near quasi-static.
    sys.set_local_damping(0.0);
    table.start();
    triaxial::shear(stages, strain_rate, ramp_strain, final_strain);
    const double peak_ratio = table.peak_ratio, peak_strain = table.peak_strain;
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
