// The rotational periodic wedge: a wedge run replicates the full cylinder built from its n
// rotated copies, the contacts near the axis are those of the full cylinder, forces stay
// continuous across boundary crossings, and an undamped run conserves L_z and energy.
#include "dem/system/dem_system.h"
#include "dem/packing/packing_generator.h"
#include "dem/packing/wedge_region.h"
#include "scenes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <set>

using namespace dem;

namespace {
constexpr double r = 0.5e-3; // sphere radius (m)

/// The platens z = 0 (fixed) and z = H (moving down at speed u); returns (bottom, top).
std::pair<std::size_t, std::size_t> add_platens(DemSystem &s, double H, double u) {
  const std::size_t b = s.add_wall(PlaneWall::fixed(Vec3::Zero(), Vec3::UnitZ(), 0));
  const std::size_t t = s.add_wall(PlaneWall::moving(Vec3(0, 0, H), -Vec3::UnitZ(), 0, Vec3(0, 0, -u)));
  return {b, t};
}

/// The copy c (0..n-1) of the full-cylinder particle that matches the wedge particle at x.
int matching_copy(const PeriodicWedge &w, const Vec3 &full, const Vec3 &wedge_x) {
  int best = 0;
  for (int c = 1; c < w.sectors(); ++c)
    if ((w.rotation(c) * full - wedge_x).norm() < (w.rotation(best) * full - wedge_x).norm())
      best = c;
  return best;
}

class Replication : public ::testing::TestWithParam<int> {};

/// Largest differences between two runs of the same scene, relative to R (positions) and to
/// the largest force (forces, platen force, specimen stress moment).
struct RunDifference {
  double x = 0.0, f = 0.0, platen = 0.0, moment = 0.0;
  RunDifference max(const RunDifference &o) const {
    return {std::max(x, o.x), std::max(f, o.f), std::max(platen, o.platen), std::max(moment, o.moment)};
  }
};

/// The specimen stress moment sum_p M_p of a run whose contacts were recorded.
Mat3 stress_moment(const DemSystem &s) {
  Mat3 m = Mat3::Zero();
  for (const Mat3 &mp : s.particle_stress_moments())
    m += mp;
  return m;
}

// A random packing (porosity 0.45, radii 0.8-1 mm, overlaps <= 1e-3 r) in the wedge of angle
// 360/n, radius 6 mm, height 6 mm; the full cylinder is its n rotated copies (particle c N + i
// is copy c of i).  Runs: frictional (mu = 0.3) fixed cylinder wall at R, fixed bottom, top
// platen moving down at 1 m/s, 2,000 steps.
//
// The packing is chaotic: round-off differences grow by orders of magnitude over the run, so
// no fixed tolerance separates "equal" from "wrong".  The control is the same full cylinder
// turned about the axis by an arbitrary angle (0.3 rad, no multiple of theta): physically the
// same run, it differs from the full cylinder by round-off alone, amplified by the same chaos.
// At every checkpoint the wedge must sit at that floor (within kFloorFactor of the control's
// largest difference so far; measured ratios 0.1-2); a wrong image force, fold or crossing gives differences
// of order 1e-3 or more from the first contact on (the first checkpoint at step 250).
TEST_P(Replication, WedgeRunEqualsTheFullCylinder) {
  const int n = GetParam();
  const double R = 12 * r, H = 12 * r, u = 1.0, alpha = 0.3;
  constexpr double kFloorFactor = 10.0;
  auto region = std::make_shared<WedgeRegion>(R, 0.0, H, n);
  PackingSpec spec;
  spec.region = region;
  spec.sizes = SizeDistribution::uniform(1.6 * r, 2.0 * r);
  spec.target_porosity = 0.45;
  // The first seed whose packing has centres within one diameter of the closest a sphere can
  // sit to the axis, r / sin(theta/2), where it touches its own images (for n <= 6 this is
  // within one diameter of the axis itself).
  Packing pack;
  std::size_t near_axis = 0;
  const double closest = 1.0 / std::sin(0.5 * region->wedge().angle());
  for (spec.seed = 7; near_axis == 0 && spec.seed < 40; ++spec.seed) {
    pack = PackingGenerator(spec).run();
    for (std::size_t i = 0; i < pack.radii.size(); ++i)
      near_axis += std::hypot(pack.centres[i].x(), pack.centres[i].y()) < std::max(2.0, closest + 2.0) * pack.radii[i];
  }
  ASSERT_GT(near_axis, 0u);
  const std::size_t N = pack.radii.size();

  DemSettings ws;
  ws.wedge_sectors = n;
  DemSettings fs; // the full cylinder: no periodicity
  DemSystem wedge(scenes::one_material(scenes::steel(), 0.3, 0.5), ws);
  DemSystem full(scenes::one_material(scenes::steel(), 0.3, 0.5), fs);
  DemSystem turned(scenes::one_material(scenes::steel(), 0.3, 0.5), fs);
  const Mat3 turn = Eigen::AngleAxisd(alpha, Vec3::UnitZ()).toRotationMatrix();
  for (std::size_t i = 0; i < N; ++i)
    wedge.add_particle(pack.centres[i], pack.radii[i], 0);
  for (int c = 0; c < n; ++c)
    for (std::size_t i = 0; i < N; ++i) {
      const Vec3 x = region->wedge().rotation(c) * pack.centres[i];
      full.add_particle(x, pack.radii[i], 0);
      turned.add_particle(turn * x, pack.radii[i], 0);
    }
  for (DemSystem *s : {&wedge, &full, &turned}) {
    const auto [b, t] = add_platens(*s, H, u);
    s->set_cylinder_wall(CylinderWall::fixed(R, 0), b, t);
    s->set_record_contacts(true); // the stress moments at every checkpoint
  }

  // The wedge against the full cylinder: each wedge particle against the copy of it that lies
  // where it is (a particle may have crossed a periodic plane).
  const auto wedge_difference = [&] {
    const ParticleStore &pw = wedge.particles(), &pf = full.particles();
    double f_scale = 0.0;
    for (std::size_t i = 0; i < N; ++i)
      f_scale = std::max(f_scale, pw.f[i].norm());
    RunDifference d;
    for (std::size_t i = 0; i < N; ++i) {
      const std::size_t j = static_cast<std::size_t>(pf.index_of(pw.id[i])); // copy 0 of particle id
      const Mat3 &Rc = wedge.wedge().rotation(matching_copy(wedge.wedge(), pf.x[j], pw.x[i]));
      d.x = std::max(d.x, (Rc * pf.x[j] - pw.x[i]).norm() / R);
      d.f = std::max(d.f, (Rc * pf.f[j] - pw.f[i]).norm() / f_scale);
    }
    const double ff = full.wall(1).force().z();
    d.platen = std::abs(ff - n * wedge.wall(1).force().z()) / std::abs(ff);
    const Mat3 mf = stress_moment(full);
    d.moment = (mf - n * wedge.wedge().cylinder_average(stress_moment(wedge))).norm() / mf.norm();
    return d;
  };
  // The control: every particle of the turned cylinder, turned back, against the same one.
  const auto control_difference = [&] {
    const ParticleStore &pt = turned.particles(), &pf = full.particles();
    double f_scale = 0.0;
    for (std::size_t i = 0; i < pf.size(); ++i)
      f_scale = std::max(f_scale, pf.f[i].norm());
    RunDifference d;
    for (std::size_t i = 0; i < pt.size(); ++i) {
      const std::size_t j = static_cast<std::size_t>(pf.index_of(pt.id[i]));
      d.x = std::max(d.x, (turn.transpose() * pt.x[i] - pf.x[j]).norm() / R);
      d.f = std::max(d.f, (turn.transpose() * pt.f[i] - pf.f[j]).norm() / f_scale);
    }
    const double ff = full.wall(1).force().z();
    d.platen = std::abs(ff - turned.wall(1).force().z()) / std::abs(ff);
    const Mat3 mf = stress_moment(full);
    d.moment = (mf - turn.transpose() * stress_moment(turned) * turn).norm() / mf.norm();
    return d;
  };

  const std::uint64_t checkpoint = 250, steps = 2000;
  RunDifference worst_wedge, worst_control;
  for (std::uint64_t done = 0; done < steps; done += checkpoint) {
    for (DemSystem *s : {&wedge, &full, &turned})
      s->run(checkpoint);
    const RunDifference w = wedge_difference(), c = control_difference();
    worst_wedge = worst_wedge.max(w);
    worst_control = worst_control.max(c);
    std::printf("n = %d, step %4llu: wedge / control: position %.1e / %.1e, force %.1e / %.1e, platen %.1e / "
                "%.1e, stress moment %.1e / %.1e\n",
                n, static_cast<unsigned long long>(done + checkpoint), w.x, c.x, w.f, c.f, w.platen, c.platen,
                w.moment, c.moment);
    // The floor of a comparison: the control's largest difference so far (a single checkpoint
    // of a sum such as the platen force may happen to agree better), never below 1e-12: in the
    // first checkpoints both runs differ by a few hundred units in the last place, and which of
    // them happens to differ less is luck (wedge 1.9e-13 against control 1.4e-14 at step 250
    // after a harmless reordering of a torque product); a defect (a lost image contact, a wrong
    // fold) shows as 1e-3 or more.
    const auto at_floor = [&](double wedge_value, double control_value) {
      return wedge_value <= kFloorFactor * std::max(control_value, 1e-12);
    };
    EXPECT_TRUE(at_floor(w.x, worst_control.x)) << "position, step " << done + checkpoint;
    EXPECT_TRUE(at_floor(w.f, worst_control.f)) << "force, step " << done + checkpoint;
    EXPECT_TRUE(at_floor(w.platen, worst_control.platen)) << "platen force, step " << done + checkpoint;
    EXPECT_TRUE(at_floor(w.moment, worst_control.moment)) << "stress moment, step " << done + checkpoint;
  }
  ASSERT_EQ(wedge.time_step(), full.time_step());
  EXPECT_GT(wedge.neighbour_rebuilds(), 1u);
  EXPECT_GT(wedge.n_images(), 0u);
  // The control must be a real floor: the turned run differs by round-off, yet differs.
  EXPECT_GT(worst_control.f, 0.0);
  EXPECT_LT(worst_control.f, 1e-6);
  std::printf("n = %d: %zu particles per wedge, %zu near the axis, %zu images; worst wedge / control: position "
              "%.1e / %.1e, force %.1e / %.1e, platen %.1e / %.1e, stress moment %.1e / %.1e\n",
              n, N, near_axis, wedge.n_images(), worst_wedge.x, worst_control.x, worst_wedge.f, worst_control.f,
              worst_wedge.platen, worst_control.platen, worst_wedge.moment, worst_control.moment);
  EXPECT_NEAR(wedge.coordination_number(), full.coordination_number(), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Wedge, Replication, ::testing::Values(4, 6, 8));

class AxisContacts : public ::testing::TestWithParam<int> {};

// Spheres within one diameter of the axis, one of them as close as a sphere can sit (touching
// its own images; exactly on the axis it would coincide with them), the others at random: the
// physical contacts found in the wedge are those of the full cylinder, each once (a contact of
// a sphere with its half-turn image counts one half, and appears n/2 times in the full
// cylinder).
TEST_P(AxisContacts, AreThoseOfTheFullCylinder) {
  const int n = GetParam();
  const PeriodicWedge w(n);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> centres;
  // Self-contact at distance 2 rho sin(theta/2) = 1.99 r.
  const double rho0 = 0.995 * r / std::sin(0.5 * w.angle());
  centres.emplace_back(rho0 * std::cos(0.3 * w.angle()), rho0 * std::sin(0.3 * w.angle()), 0.0);
  for (int attempt = 0; attempt < 40000 && centres.size() < 24; ++attempt) {
    const double rho = 6 * r * std::sqrt(u(rng)), phi = w.angle() * u(rng);
    const Vec3 c(rho * std::cos(phi), rho * std::sin(phi), (u(rng) - 0.5) * 6 * r);
    bool ok = true; // no overlap beyond 1% of r with any copy of any sphere
    for (const Vec3 &q : centres)
      for (int k = 0; k < n; ++k)
        ok = ok && (w.rotation(k) * q - c).norm() > 1.99 * r;
    for (int k = 1; k < n; ++k)
      ok = ok && (w.rotation(k) * c - c).norm() > 1.99 * r;
    if (ok)
      centres.push_back(c);
  }
  // Grow the spheres so that neighbours closer than 2.06 r touch (overlaps <= 7% of the radius).
  const double radius = 1.03 * r;
  DemSettings ws, fs;
  ws.wedge_sectors = n;
  ws.input_overlap_limit = fs.input_overlap_limit = 0.1;
  DemSystem wedge(scenes::one_material(scenes::steel(), 0.3, 0.5), ws);
  DemSystem full(scenes::one_material(scenes::steel(), 0.3, 0.5), fs);
  const std::size_t N = centres.size();
  for (const Vec3 &c : centres)
    wedge.add_particle(c, radius, 0);
  for (int k = 0; k < n; ++k)
    for (const Vec3 &c : centres)
      full.add_particle(w.rotation(k) * c, radius, 0);
  wedge.initialize();
  full.initialize();

  std::set<DemSystem::ContactKey> expected;
  double weighted = 0.0; // contacts of the full cylinder / n
  for (const auto &[a, b] : full.contact_pairs()) {
    const std::int64_t ia = a % N, ib = b % N;
    const int ca = static_cast<int>(a / N), cb = static_cast<int>(b / N);
    DemSystem::ContactKey key{ia, ib, w.wrap_turn(cb - ca)};
    if (key.a > key.b || (key.a == key.b && 2 * key.k > n))
      key = {key.b, key.a, w.wrap_turn(-key.k)};
    expected.insert(key);
    weighted += 1.0 / n;
  }
  const std::vector<DemSystem::ContactKey> found = wedge.contact_keys();
  const std::set<DemSystem::ContactKey> found_set(found.begin(), found.end());
  EXPECT_EQ(found.size(), found_set.size()) << "a contact found twice";
  EXPECT_EQ(found_set, expected);
  std::size_t self = 0;
  for (const auto &k : found)
    self += k.a == k.b;
  EXPECT_GT(self, 0u) << "the sphere next to the axis touches its images";
  EXPECT_NEAR(wedge.coordination_number() * N / 2.0, weighted, 1e-12);
  std::printf("n = %d: %zu spheres, %zu contacts (%zu with own images)\n", n, N, found.size(), self);
}

INSTANTIATE_TEST_SUITE_P(Wedge, AxisContacts, ::testing::Values(4, 6, 8, 12));

/// The copies of particle row i moved by more than `jump` (m) since `before`: boundary crossings.
std::size_t crossings(const ParticleStore &p, const std::vector<Vec3> &before, double jump) {
  std::size_t c = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    c += (p.x[i] - before[i]).norm() > jump;
  return c;
}

// Frictionless, undamped (e = 1) spheres swirling in a 60 degree wedge inside a fixed
// frictionless cylinder wall between fixed platens: every force is central or radial, so the
// angular momentum about z, L_z = sum m (x x v)_z + I w_z, is conserved to round-off by the
// velocity Verlet scheme, and the energy to the integration error, across the crossings.
TEST(WedgeConservation, MassMomentumAboutZAndEnergyAcrossCrossings) {
  const int n = 6;
  const double R = 10 * r, H = 6 * r;
  DemSettings s;
  s.wedge_sectors = n;
  s.track_energy = true;
  DemSystem sys(scenes::one_material(scenes::steel(), 0.0, 1.0), s);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto region = std::make_shared<WedgeRegion>(R, 0.0, H, n);
  PackingSpec spec;
  spec.region = region;
  spec.sizes = SizeDistribution::uniform(1.6 * r, 2.0 * r);
  spec.target_porosity = 0.7;
  spec.seed = 3;
  const Packing pack = PackingGenerator(spec).run();
  const double omega = 400.0; // rad/s: a swirl that carries particles across the boundaries
  for (std::size_t i = 0; i < pack.radii.size(); ++i) {
    const Vec3 &x = pack.centres[i];
    const Vec3 v = omega * Vec3::UnitZ().cross(x) + 0.5 * Vec3(u(rng), u(rng), u(rng));
    sys.add_particle(x, pack.radii[i], 0, v, 1e3 * Vec3(u(rng), u(rng), u(rng)));
  }
  const auto [b, t] = add_platens(sys, H, 0.0);
  sys.set_cylinder_wall(CylinderWall::fixed(R, 0), b, t);
  auto angular_momentum = [&] {
    const ParticleStore &p = sys.particles();
    double L = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      L += p.m[i] * p.x[i].cross(p.v[i]).z() + p.w[i].z() / p.inv_inertia[i];
    return L;
  };
  auto mass = [&] {
    double m = 0.0;
    for (std::size_t i = 0; i < sys.particles().size(); ++i)
      m += sys.particles().m[i];
    return m;
  };
  sys.initialize();
  const double L0 = angular_momentum(), E0 = sys.energy().balance(), M0 = mass();
  std::size_t crossed = 0;
  for (int k = 0; k < 40; ++k) {
    const std::vector<Vec3> before = sys.particles().x;
    sys.run(250);
    crossed += crossings(sys.particles(), before, 2 * r);
  }
  const double dL = std::abs(angular_momentum() - L0) / std::abs(L0), dE = std::abs(sys.energy().balance() - E0) / E0;
  std::printf("%zu particles, %zu crossings in %llu steps: relative change of L_z %.2e, of energy %.2e\n",
              sys.particles().size(), crossed, static_cast<unsigned long long>(sys.steps_done()), dL, dE);
  EXPECT_GT(crossed, 20u);
  EXPECT_EQ(mass(), M0);
  EXPECT_LT(dL, 1e-10);
  EXPECT_LT(dE, 1e-3);
}

// Two spheres in sustained frictional contact straddling the wedge boundary, carried rigidly
// around the axis (prescribed x, v, w each step) while sliding slowly against each other
// along z: in the frame turning with the pair, normal and tangential force grow smoothly, so
// their second difference from step to step stays at round-off across every crossing.
TEST(WedgeCrossing, ContactForceIsContinuous) {
  const int n = 4;
  DemSettings s;
  s.wedge_sectors = n;
  s.time_step = 1e-7;
  s.force_time_step = true; // the very heavy spheres barely respond: the motion is prescribed
  Material heavy = scenes::steel();
  heavy.density = 1e12;
  // e = 1: no viscous damping, which would scale with the (huge) mass.
  DemSystem sys(scenes::one_material(heavy, 1.0, 1.0), s);
  const PeriodicWedge w(n);
  const double rho = 5 * r, half = 0.995 * r, slide = 2e-3; // slide: relative speed along z (m/s)
  const double omega = 2 * M_PI / (3000 * s.time_step);    // a full turn in 3,000 steps
  auto state = [&](int which, double t, Vec3 &x, Vec3 &v) {
    const double sign = which == 0 ? -1.0 : 1.0, phi = omega * t;
    const Vec3 radial(std::cos(phi), std::sin(phi), 0.0), tangent(-std::sin(phi), std::cos(phi), 0.0);
    x = rho * radial + sign * half * tangent + Vec3(0, 0, -sign * 0.5 * slide * t);
    v = omega * Vec3::UnitZ().cross(x) + Vec3(0, 0, -sign * 0.5 * slide);
  };
  // Spins at which the contact points move with the pair: (r w_0 + r w_1) x n = omega x d, |d| = 2 half.
  const Vec3 spin = (half / r) * omega * Vec3::UnitZ();
  Vec3 x, v;
  for (int which = 0; which < 2; ++which) {
    state(which, 0.0, x, v);
    sys.add_particle(x, r, 0, v, spin);
  }
  std::vector<Vec3> normal, tangential; // force on sphere 0 in the turning frame
  std::size_t crossed = 0;
  for (int k = 0; k < 9000; ++k) {
    ParticleStore &p = sys.particles();
    const std::vector<Vec3> before = p.x;
    for (std::size_t i = 0; i < p.size(); ++i) { // prescribe the state in the current representation
      state(static_cast<int>(p.id[i]), sys.time(), x, v);
      const int c = matching_copy(w, x, p.x[i]);
      p.x[i] = w.rotation(c) * x;
      p.v[i] = w.rotation(c) * v;
      p.w[i] = spin;
    }
    sys.step();
    crossed += crossings(sys.particles(), before, r);
    const std::size_t i0 = static_cast<std::size_t>(sys.particles().index_of(0));
    // The representation of sphere 0 is R^c of its true position; its force back in the true
    // frame, then in the frame turning with the pair.
    state(0, sys.time(), x, v);
    const int c = matching_copy(w, x, sys.particles().x[i0]);
    const Vec3 fr = Eigen::AngleAxisd(-omega * sys.time(), Vec3::UnitZ()).toRotationMatrix() *
                    (w.rotation(c).transpose() * sys.particles().f[i0]);
    normal.push_back(Vec3(0.0, fr.y(), 0.0)); // the pair lies along the turning tangent y
    tangential.push_back(Vec3(fr.x(), 0.0, fr.z()));
  }
  double worst_n = 0.0, worst_t = 0.0, fmax = 0.0;
  for (std::size_t k = 2; k < normal.size(); ++k) {
    worst_n = std::max(worst_n, (normal[k] - 2 * normal[k - 1] + normal[k - 2]).norm());
    worst_t = std::max(worst_t, (tangential[k] - 2 * tangential[k - 1] + tangential[k - 2]).norm());
    fmax = std::max(fmax, normal[k].norm());
  }
  std::printf("%zu crossings; largest second difference / |F_n|: normal %.2e, tangential %.2e; final F_t/F_n %.3f\n",
              crossed, worst_n / fmax, worst_t / fmax, tangential.back().norm() / normal.back().norm());
  EXPECT_GE(crossed, 6u);
  EXPECT_GT(tangential.back().norm(), 0.1 * normal.back().norm()); // the tangential spring is loaded
  EXPECT_LT(worst_n / fmax, 1e-6);
  EXPECT_LT(worst_t / fmax, 1e-6);
}
} // namespace
