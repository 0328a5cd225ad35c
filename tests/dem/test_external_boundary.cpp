// The external-boundary hook (external_boundary.h): bodies written outside the engine take
// part in the force evaluation like the built-in surfaces.
//  1. A top platen written in the test through the hook against the same platen as a built-in
//     PlaneWall, in a 90 degree wedge: identical trajectories, platen forces and recorded
//     contacts, bit for bit, through neighbour rebuilds and boundary crossings; the energy
//     books to round-off (their terms are summed in another order).
//  2. A spherical indenter straddling the periodic plane phi = 0, seen by the owned particles
//     and by their images (the particles near phi = theta touch it as image rows), against the
//     full cylinder with the indenter's n turned copies: the same indenter force and particle
//     positions, at the round-off floor of a control (the full cylinder turned by 0.3 rad).
//  3. A body whose search runs in the pair phase (begin_evaluation, search by every thread,
//     find_contacts), with or without its contacts' forces evaluated there through the run's
//     law (ParticleView::law), against the same body searching in find_contacts alone, on 2
//     threads in the wedge with its images: the same trajectories, indenter forces and energy
//     books bit for bit over 2,000 steps, every row searched at every step, both threads
//     taking part.
//  4. The same pair-phase body holding its forces for 3 steps (hold_steps): evaluated every 3rd
//     step and at the first evaluation after each rebuild, each evaluation's window the steps
//     since the last one (their sum the run's time), and on every held step the rows carry the
//     forces of the last evaluation as recorded then, bit for bit.
// Tests 2-4 drive the indenter down into the packing at 2 m/s from the height at which it first
// touches a sphere (first_touch_height): it is in contact from the first step on, and 2,000
// steps press it ~0.4 mm (nearly a particle radius) deep, on any build and seed.
#include "dem/system/dem_system.h"
#include "dem/packing/packing_generator.h"
#include "dem/packing/wedge_region.h"
#include "scenes.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

using namespace dem;

namespace {

constexpr double r = 0.5e-3; // m

/// A rigid body of the tests: it keeps the total force of its contacts on it (N).
/// Its contacts are those collect() makes, kept until the reactions come.
class RigidTestBody : public ExternalBoundary {
public:
  void find_contacts(const ParticleView &view, std::vector<const ExternalContact *> &out) final {
    found_.clear();
    collect(view, found_);
    for (const ExternalContact &c : found_)
      out.push_back(&c);
  }
  void receive_reactions(const std::vector<const ExternalContact *> &,
                         const std::vector<ExternalReaction> &reactions) override {
    force_.setZero();
    for (const ExternalReaction &f : reactions)
      force_ -= f.force;
  }
  const Vec3 &force() const { return force_; }

protected:
  virtual void collect(const ParticleView &view, std::vector<ExternalContact> &out) = 0;

private:
  std::vector<ExternalContact> found_;
  Vec3 force_ = Vec3::Zero();
};

/// A horizontal plane z = z0 - u t with its normal down, as PlaneWall::moving computes it:
/// the same arithmetic, the contacts of every owned row in row order.  Its owner moves it
/// between steps (advance), as a coupling moves the membrane.
class HookPlaten : public RigidTestBody {
public:
  HookPlaten(double z0, double u, int material) : point_(0, 0, z0), velocity_(0, 0, -u), material_(material) {}
  int material() const override { return material_; }
  double displacement_since_build() const override { return (point_ - point_at_build_).norm(); }
  void on_rebuild(const RebuildMap &map) override {
    std::vector<Vec3> carried(map.particles.size(), Vec3::Zero());
    for (std::size_t old = 0; old < history_.size(); ++old) {
      const std::uint32_t now = map.new_index[old];
      const int m = map.turn_of_id.empty() ? 0 : map.turn_of_id[map.particles.id[now]];
      carried[now] = map.wedge.rotation(m) * history_[old];
    }
    history_.swap(carried);
    point_at_build_ = point_;
  }
  void advance(double dt) { point_ += dt * velocity_; } // as PlaneWall::advance
  void collect(const ParticleView &view, std::vector<ExternalContact> &out) override {
    const ParticleStore &p = view.particles;
    for (std::uint32_t i = 0; i < p.size(); ++i) { // a plane z = const is its own turned copy: owned rows only
      const double overlap = -((p.x[i] - point_).dot(normal_) - p.r[i]);
      if (overlap > 0.0)
        out.push_back({i, {normal_, overlap, velocity_, 0}, &history_[i]});
      else
        history_[i].setZero();
    }
  }

private:
  Vec3 point_, velocity_, point_at_build_ = Vec3::Zero();
  const Vec3 normal_ = -Vec3::UnitZ();
  int material_;
  std::vector<Vec3> history_;
};

/// A sphere of radius a moving at velocity u, touched by every row the view shows (owned and
/// image rows): each row is a distinct physical contact, the particle's copy in the wedge or in
/// a neighbouring one against this one indenter.  Histories are keyed by (particle id, turn of
/// the row), so that they survive the re-ordering of rows; a particle turned by m at a rebuild
/// meets the indenter as turn k - m.
class HookIndenter : public RigidTestBody {
public:
  HookIndenter(const Vec3 &centre, double radius, const Vec3 &u, int material)
      : centre_(centre), velocity_(u), radius_(radius), material_(material) {}
  int material() const override { return material_; }
  double displacement_since_build() const override { return (centre_ - centre_at_build_).norm(); }
  void advance(double dt) { centre_ += dt * velocity_; }
  void on_rebuild(const RebuildMap &map) override {
    std::map<std::pair<std::int64_t, int>, Vec3> carried;
    for (const auto &[key, h] : history_) {
      const int m = map.turn_of_id.empty() ? 0 : map.turn_of_id[key.first];
      carried[{key.first, map.wedge.wrap_turn(key.second - m)}] = h;
    }
    history_.swap(carried);
    centre_at_build_ = centre_;
  }
  void collect(const ParticleView &view, std::vector<ExternalContact> &out) override {
    for (std::uint32_t i = 0; i < view.particles.n_rows(); ++i)
      report(view, i, overlap(view.particles, i), out);
  }

protected:
  double overlap(const ParticleStore &p, std::uint32_t i) const { return radius_ + p.r[i] - (p.x[i] - centre_).norm(); }
  /// Row i's contact at `overlap` > 0.
  SurfaceContact contact(const ParticleView &view, std::uint32_t i, double overlap) const {
    const Vec3 d = view.particles.x[i] - centre_;
    return {d / d.norm(), overlap, velocity_, 0};
  }
  /// Row i's tangential history (a new contact's starts at zero: Eigen leaves a Vec3 unset).
  Vec3 &history(const ParticleView &view, std::uint32_t i) {
    return history_.try_emplace(key(view, i), Vec3::Zero()).first->second;
  }
  /// Row i's contact, if its overlap is > 0 (else its history ends).
  void report(const ParticleView &view, std::uint32_t i, double overlap, std::vector<ExternalContact> &out) {
    if (overlap > 0.0)
      out.push_back({i, contact(view, i, overlap), &history(view, i)});
    else
      history_.erase(key(view, i));
  }

private:
  std::pair<std::int64_t, int> key(const ParticleView &view, std::uint32_t i) const {
    const ParticleStore &p = view.particles;
    return {p.id[i], i < p.size() ? 0 : view.image_turn[i - p.size()]};
  }
  Vec3 centre_, velocity_, centre_at_build_ = Vec3::Zero();
  double radius_;
  int material_;
  std::map<std::pair<std::int64_t, int>, Vec3> history_;
};

/// The indenter with its overlaps found by a worksharing loop over the rows (each row's into
/// its own entry, the thread that took it noted), either in find_contacts() (outside any
/// parallel region: serially) or in the pair phase (search()), there with the contacts' forces
/// too if asked (ParticleView::law; each row's history made beforehand, serially, in
/// begin_evaluation), its contacts then made of them in row order.  One compiled loop for all,
/// so that they agree bit for bit (with -march=native, the same arithmetic inlined in two
/// places may be contracted into FMAs differently).
class LoopIndenter : public HookIndenter {
public:
  enum class Mode { serial, pair_phase, pair_phase_forces };
  LoopIndenter(const Vec3 &centre, double radius, const Vec3 &u, Mode mode)
      : HookIndenter(centre, radius, u, 0), mode_(mode) {}
  void begin_evaluation(const ParticleView &view) override {
    windows.push_back(view.window);
    const std::uint32_t rows = view.particles.n_rows();
    overlaps_.assign(rows, 0.0);
    searched_by_.assign(rows, -1);
    evaluated_by_.assign(rows, -1);
    contacts_.resize(rows);
    evaluations_.resize(rows);
    if (mode_ == Mode::pair_phase_forces)
      for (std::uint32_t i = 0; i < rows; ++i)
        contacts_[i].history = &history(view, i);
  }
  void search(const ParticleView &view) override {
    if (mode_ != Mode::serial)
      overlaps_of_rows(view);
  }
  /// Holding its forces `steps` steps (1: not at all); the windows of its evaluations (s).
  void set_hold(unsigned int steps) { hold_ = steps; }
  unsigned int hold_steps() const override { return hold_; }
  void hold_step() override { ++held_; }
  long held_steps() const { return held_; }
  void collect(const ParticleView &view, std::vector<ExternalContact> &out) override {
    if (mode_ == Mode::serial)
      overlaps_of_rows(view);
    for (std::uint32_t i = 0; i < view.particles.n_rows(); ++i) {
      if (searched_by_[i] < 0)
        throw std::logic_error("row " + std::to_string(i) + " not searched");
      by_thread_[std::min(searched_by_[i], 1)] += 1;
      report(view, i, overlaps_[i], out);
      if (mode_ == Mode::pair_phase_forces && overlaps_[i] > 0.0) {
        out.back().evaluated = &evaluations_[i];
        forces_by_thread_[std::min(evaluated_by_[i], 1)] += 1;
      }
    }
  }
  /// Rows searched by thread 0 and by the others, over the run.
  const std::array<long, 2> &rows_by_thread() const { return by_thread_; }
  std::vector<double> windows; // view.window of every evaluation (s)
  /// Contacts whose forces thread 0 and the others evaluated, over the run.
  const std::array<long, 2> &forces_by_thread() const { return forces_by_thread_; }

private:
  void overlaps_of_rows(const ParticleView &view) {
    const std::int64_t rows = static_cast<std::int64_t>(view.particles.n_rows());
#pragma omp for schedule(static)
    for (std::int64_t i = 0; i < rows; ++i) {
      overlaps_[i] = overlap(view.particles, static_cast<std::uint32_t>(i));
      searched_by_[i] = omp_get_thread_num();
    }
    if (mode_ != Mode::pair_phase_forces)
      return;
    // The touching rows dealt to the threads in turn: whichever rows touch, two or more of them
    // give every thread of two a contact to evaluate.
#pragma omp single
    {
      touching_.clear();
      for (std::int64_t i = 0; i < rows; ++i)
        if (overlaps_[i] > 0.0)
          touching_.push_back(static_cast<std::uint32_t>(i));
    }
    const std::int64_t touching = static_cast<std::int64_t>(touching_.size());
#pragma omp for schedule(static, 1) nowait
    for (std::int64_t k = 0; k < touching; ++k) {
      ExternalContact &c = contacts_[touching_[k]];
      c.row = touching_[k];
      c.contact = contact(view, c.row, overlaps_[c.row]);
      view.law->evaluate(c, material(), evaluations_[c.row]);
      evaluated_by_[c.row] = omp_get_thread_num();
    }
  }
  Mode mode_;
  std::vector<double> overlaps_;
  std::vector<int> searched_by_, evaluated_by_;
  std::vector<std::uint32_t> touching_;
  std::vector<ExternalContact> contacts_;
  std::vector<ExternalEvaluation> evaluations_;
  std::array<long, 2> by_thread_{0, 0}, forces_by_thread_{0, 0};
  unsigned int hold_ = 1;
  long held_ = 0;
};

/// A packing in the 90 degree wedge of radius 6 mm, height 6 mm.
Packing wedge_packing(int n, unsigned seed) {
  PackingSpec spec;
  spec.region = std::make_shared<WedgeRegion>(12 * r, 0.0, 12 * r, n);
  spec.sizes = SizeDistribution::uniform(1.6 * r, 2.0 * r);
  spec.target_porosity = 0.45;
  spec.seed = seed;
  return PackingGenerator(spec).run();
}

DemSettings two_threads_in_the_wedge() {
  DemSettings s;
  s.wedge_sectors = 4;
  s.threads = 2;
  return s;
}

/// The height (m) at which a sphere of radius a, coming down the vertical line through (x, y),
/// first touches one of the packing's spheres in any of the n turned copies of the wedge.
double first_touch_height(const Packing &pack, int n, double x, double y, double a) {
  const PeriodicWedge wedge(n);
  double z = 0.0;
  for (int k = 0; k < n; ++k)
    for (std::size_t i = 0; i < pack.radii.size(); ++i) {
      const Vec3 c = wedge.rotation(k) * pack.centres[i];
      const double reach = a + pack.radii[i], rho2 = std::pow(c.x() - x, 2) + std::pow(c.y() - y, 2);
      if (rho2 < reach * reach)
        z = std::max(z, c.z() + std::sqrt(reach * reach - rho2));
    }
  return z;
}

/// The indenter's descent: 2 m/s down, from where it first touches the packing, its centre on
/// the vertical line through (x, y).
const Vec3 descent(0.0, 0.0, -2.0);
Vec3 indenter_start(const Packing &pack, double x, double y, double a) {
  return Vec3(x, y, first_touch_height(pack, 4, x, y, a));
}

/// The packing in the cylinder of radius R between fixed platens at z = 0 and z = H.
void in_closed_cylinder(DemSystem &sys, const Packing &pack, double R, double H) {
  for (std::size_t i = 0; i < pack.radii.size(); ++i)
    sys.add_particle(pack.centres[i], pack.radii[i], 0);
  const std::size_t bottom = sys.add_wall(PlaneWall::fixed(Vec3::Zero(), Vec3::UnitZ(), 0));
  const std::size_t top = sys.add_wall(PlaneWall::fixed(Vec3(0, 0, H), -Vec3::UnitZ(), 0));
  sys.set_cylinder_wall(CylinderWall::fixed(R, 0), bottom, top);
}

} // namespace

TEST(ExternalBoundary, HookPlatenEqualsTheBuiltInPlaten) {
  const Packing pack = wedge_packing(4, 11);
  DemSettings s;
  s.wedge_sectors = 4;
  s.track_energy = true;
  const double H = 12 * r, u = 2.0; // the platen presses the packing at 2 m/s
  DemSystem built_in(scenes::one_material(scenes::steel(), 0.3, 0.5), s), hooked(built_in.materials(), s);
  for (DemSystem *sys : {&built_in, &hooked}) {
    for (std::size_t i = 0; i < pack.radii.size(); ++i)
      sys->add_particle(pack.centres[i], pack.radii[i], 0);
    sys->add_wall(PlaneWall::fixed(Vec3::Zero(), Vec3::UnitZ(), 0));
    sys->set_record_contacts(true);
  }
  built_in.add_wall(PlaneWall::moving(Vec3(0, 0, H), -Vec3::UnitZ(), 0, Vec3(0, 0, -u)));
  auto platen = std::make_shared<HookPlaten>(H, u, 0);
  EXPECT_EQ(hooked.add_external_boundary(platen), 1u); // surface 1, like the built-in top wall
  std::size_t contacts = 0;
  hooked.initialize(); // the time step
  for (int step = 0; step < 3000; ++step) {
    built_in.step();
    platen->advance(hooked.time_step()); // the wall moves inside step(), before the forces
    hooked.step();
    ASSERT_EQ(built_in.wall(1).force(), platen->force()) << "step " << step;
    contacts += built_in.wall(1).reaction().stiffness > 0.0;
  }
  const ParticleStore &a = built_in.particles(), &b = hooked.particles();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.id[i], b.id[i]);
    EXPECT_EQ(a.x[i], b.x[i]) << "particle " << a.id[i];
    EXPECT_EQ(a.v[i], b.v[i]) << "particle " << a.id[i];
    EXPECT_EQ(a.w[i], b.w[i]) << "particle " << a.id[i];
  }
  // The same contacts recorded (stress moments), the same energy books to round-off: an
  // external contact's terms are summed apart and then added (ExternalEvaluation::energy),
  // a built-in wall's straight into the books, so the sums' order differs.  The books add
  // ~1e5 terms over the run; each addition rounds by 2^-53 relative, so their difference is
  // far below 1e-12 of a book (the wall work of one step is ~1e-6 of it).
  ASSERT_EQ(built_in.recorded_contacts().size(), hooked.recorded_contacts().size());
  const auto ma = built_in.particle_stress_moments(), mb = hooked.particle_stress_moments();
  for (std::size_t i = 0; i < ma.size(); ++i)
    EXPECT_EQ(ma[i], mb[i]) << "row " << i;
  const EnergyBook ea = built_in.energy(), eb = hooked.energy();
  EXPECT_NEAR(ea.wall_work, eb.wall_work, 1e-12 * std::abs(ea.wall_work));
  EXPECT_NEAR(ea.friction_dissipated, eb.friction_dissipated, 1e-12 * std::abs(ea.friction_dissipated));
  EXPECT_NEAR(ea.damping_dissipated, eb.damping_dissipated, 1e-12 * std::abs(ea.damping_dissipated));
  std::printf("energy books, relative difference: wall work %.2g, friction %.2g, damping %.2g\n",
              std::abs(ea.wall_work - eb.wall_work) / std::abs(ea.wall_work),
              std::abs(ea.friction_dissipated - eb.friction_dissipated) / std::abs(ea.friction_dissipated),
              std::abs(ea.damping_dissipated - eb.damping_dissipated) / std::abs(ea.damping_dissipated));
  EXPECT_NE(ea.wall_work, 0.0);
  // The scene exercised what it is meant to: platen contacts, rebuilds, crossings.
  EXPECT_GT(contacts, 1000u);
  EXPECT_GT(built_in.neighbour_rebuilds(), 3u);
  EXPECT_GT(built_in.n_images(), 0u);
}

// Test 3 (see the file's head).
TEST(ExternalBoundary, SearchInThePairPhaseEqualsTheSerialSearch) {
  const double R = 12 * r, H = 12 * r;
  const Packing pack = wedge_packing(4, 5);
  DemSettings s = two_threads_in_the_wedge();
  s.track_energy = true;
  const MaterialTable mats = scenes::one_material(scenes::steel(), 0.3, 0.5);
  using Mode = LoopIndenter::Mode;
  const Vec3 c0 = indenter_start(pack, 0.5 * R, -0.25 * r, r);
  std::vector<std::unique_ptr<DemSystem>> systems;
  std::vector<std::shared_ptr<LoopIndenter>> bodies;
  for (const Mode mode : {Mode::serial, Mode::pair_phase, Mode::pair_phase_forces}) {
    systems.push_back(std::make_unique<DemSystem>(mats, s));
    bodies.push_back(std::make_shared<LoopIndenter>(c0, r, descent, mode));
    DemSystem &sys = *systems.back();
    sys.add_external_boundary(bodies.back());
    in_closed_cylinder(sys, pack, R, H);
    sys.initialize();
  }
  int touching = 0;
  for (int step = 0; step < 2000; ++step) {
    for (std::size_t m = 0; m < systems.size(); ++m) {
      bodies[m]->advance(systems[m]->time_step());
      systems[m]->step();
    }
    for (std::size_t m = 1; m < bodies.size(); ++m)
      ASSERT_EQ(bodies[0]->force(), bodies[m]->force()) << "step " << step << ", mode " << m;
    touching += bodies[0]->force().norm() > 0.0;
  }
  const ParticleStore &pa = systems[0]->particles();
  for (std::size_t m = 1; m < systems.size(); ++m) {
    const ParticleStore &pb = systems[m]->particles();
    ASSERT_EQ(pa.size(), pb.size());
    for (std::size_t i = 0; i < pa.size(); ++i) {
      EXPECT_EQ(pa.x[i], pb.x[i]) << "particle " << pa.id[i] << ", mode " << m;
      EXPECT_EQ(pa.v[i], pb.v[i]) << "particle " << pa.id[i] << ", mode " << m;
      EXPECT_EQ(pa.w[i], pb.w[i]) << "particle " << pa.id[i] << ", mode " << m;
    }
    const EnergyBook ea = systems[0]->energy(), eb = systems[m]->energy();
    EXPECT_EQ(ea.wall_work, eb.wall_work) << "mode " << m;
    EXPECT_EQ(ea.friction_dissipated, eb.friction_dissipated) << "mode " << m;
    EXPECT_EQ(ea.damping_dissipated, eb.damping_dissipated) << "mode " << m;
    EXPECT_EQ(ea.elastic_normal, eb.elastic_normal) << "mode " << m;
  }
  std::printf("steps in contact %d of 2000; forces evaluated by thread 0 / 1: %ld / %ld\n", touching,
              bodies[2]->forces_by_thread()[0], bodies[2]->forces_by_thread()[1]);
  EXPECT_GT(touching, 1900);                        // in contact from the first steps on
  EXPECT_GT(systems[0]->n_images(), 0u);            // image rows were searched too
  for (std::size_t m = 1; m < bodies.size(); ++m) { // both threads searched in the pair phase
    EXPECT_GT(bodies[m]->rows_by_thread()[0], 0);
    EXPECT_GT(bodies[m]->rows_by_thread()[1], 0);
  }
  EXPECT_EQ(bodies[0]->rows_by_thread()[1], 0);     // and one outside it
  EXPECT_GT(bodies[2]->forces_by_thread()[0], 100); // forces evaluated in the search by both threads
  EXPECT_GT(bodies[2]->forces_by_thread()[1], 100);
}

TEST(ExternalBoundary, IndenterAcrossThePeriodicPlaneSeesTheImages) {
  const int n = 4;
  const double R = 12 * r, H = 12 * r, a = r, alpha = 0.3;
  const PeriodicWedge wedge(n);
  // The indenter straddles the plane phi = 0, its centre on the side phi < 0, where the
  // particles near phi = theta reach it only through their images; it comes down into the
  // packing, which fixed platens and a fixed cylinder wall hold.
  const Packing generated = wedge_packing(n, 5);
  const Vec3 c0 = indenter_start(generated, 0.5 * R, -0.25 * a, a), u = descent;
  const std::vector<Vec3> &x = generated.centres;
  const std::vector<double> &radii = generated.radii;
  const std::size_t N = x.size();
  const MaterialTable mats = scenes::one_material(scenes::steel(), 0.3, 0.5);
  DemSettings ws;
  ws.wedge_sectors = n;
  DemSystem in_wedge(mats, ws), full(mats, DemSettings()), turned(mats, DemSettings());
  const Mat3 turn = Eigen::AngleAxisd(alpha, Vec3::UnitZ()).toRotationMatrix();
  for (std::size_t i = 0; i < N; ++i)
    in_wedge.add_particle(x[i], radii[i], 0);
  std::vector<std::shared_ptr<HookIndenter>> bodies{std::make_shared<HookIndenter>(c0, a, u, 0)};
  in_wedge.add_external_boundary(bodies[0]);
  std::shared_ptr<HookIndenter> full_0, turned_0;
  for (int k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < N; ++i) {
      full.add_particle(wedge.rotation(k) * x[i], radii[i], 0);
      turned.add_particle(turn * wedge.rotation(k) * x[i], radii[i], 0);
    }
    bodies.push_back(std::make_shared<HookIndenter>(wedge.rotation(k) * c0, a, u, 0));
    full.add_external_boundary(bodies.back());
    bodies.push_back(std::make_shared<HookIndenter>(turn * wedge.rotation(k) * c0, a, u, 0));
    turned.add_external_boundary(bodies.back());
    if (k == 0)
      full_0 = bodies[1], turned_0 = bodies[2];
  }
  for (DemSystem *s : {&in_wedge, &full, &turned}) {
    const std::size_t bottom = s->add_wall(PlaneWall::fixed(Vec3::Zero(), Vec3::UnitZ(), 0));
    const std::size_t top = s->add_wall(PlaneWall::fixed(Vec3(0, 0, H), -Vec3::UnitZ(), 0));
    s->set_cylinder_wall(CylinderWall::fixed(R, 0), bottom, top);
    s->initialize();
  }
  // Positions of the wedge's particles against the copy of each that lies where it is, and of
  // the turned cylinder's, turned back, against the full cylinder's.
  const auto position_difference = [&](const DemSystem &a_sys, bool wedge_side) {
    const ParticleStore &pa = a_sys.particles(), &pf = full.particles();
    double d = 0.0;
    for (std::size_t i = 0; i < pa.size(); ++i) {
      const std::size_t j = static_cast<std::size_t>(pf.index_of(pa.id[i]));
      if (wedge_side) {
        double best = 1e300;
        for (int k = 0; k < n; ++k)
          best = std::min(best, (wedge.rotation(k) * pf.x[j] - pa.x[i]).norm());
        d = std::max(d, best / R);
      } else {
        d = std::max(d, (turn.transpose() * pa.x[i] - pf.x[j]).norm() / R);
      }
    }
    return d;
  };
  double worst_control_x = 0.0, worst_control_f = 0.0, images_touching = 0.0;
  int blocks_in_contact = 0;
  for (int block = 0; block < 8; ++block) {
    for (int step = 0; step < 250; ++step) {
      for (const auto &b : bodies)
        b->advance(in_wedge.time_step());
      for (DemSystem *s : {&in_wedge, &full, &turned})
        s->step();
      for (const RecordedContact &c : in_wedge.recorded_contacts())
        images_touching += c.wall && c.i >= in_wedge.particles().size();
      in_wedge.set_record_contacts(true);
    }
    const Vec3 f_full = full_0->force();
    if (f_full.norm() == 0.0) { // between contacts
      EXPECT_EQ(bodies[0]->force().norm(), 0.0) << "step " << 250 * (block + 1);
      continue;
    }
    ++blocks_in_contact;
    const double df = (bodies[0]->force() - f_full).norm() / f_full.norm();
    const double dx = position_difference(in_wedge, true);
    worst_control_f = std::max(worst_control_f, (turn.transpose() * turned_0->force() - f_full).norm() / f_full.norm());
    worst_control_x = std::max(worst_control_x, position_difference(turned, false));
    std::printf("step %d: wedge / control: indenter force %.1e / %.1e, position %.1e / %.1e\n", 250 * (block + 1), df,
                worst_control_f, dx, worst_control_x);
    // The control, the same cylinder turned, differs from the full cylinder by round-off that
    // the contacts amplify: its indenter force by at most 4e-11 over the run built with
    // -march=native and 1.5e-7 built without (the wedge by at most 1e-11 in both).  A
    // lost or doubled image contact changes the indenter force by a whole contact force, O(1e-1)
    // (ignoring the image rows: 100%); 1e-4 lies 600x above the control's largest difference
    // and 1,000x below that effect.  Positions are printed for the record: they follow from the
    // forces.
    EXPECT_LE(df, 1e-4) << "step " << 250 * (block + 1);
  }
  std::printf("blocks in contact %d of 8, image rows touching %.0f times\n", blocks_in_contact, images_touching);
  EXPECT_GE(blocks_in_contact, 7);
  EXPECT_GT(images_touching, 0.0); // image rows did touch the indenter
  EXPECT_GT(in_wedge.neighbour_rebuilds(), 1u);
}

TEST(ExternalBoundary, HeldForcesActAsEvaluatedBetweenEvaluations) {
  const double R = 12 * r, H = 12 * r;
  const Packing pack = wedge_packing(4, 5);
  const DemSettings s = two_threads_in_the_wedge();
  const MaterialTable mats = scenes::one_material(scenes::steel(), 0.3, 0.5);
  DemSystem sys(mats, s);
  auto body = std::make_shared<LoopIndenter>(indenter_start(pack, 0.5 * R, -0.25 * r, r), r, descent,
                                             LoopIndenter::Mode::pair_phase_forces);
  const unsigned int hold = 3;
  body->set_hold(hold);
  sys.add_external_boundary(body);
  in_closed_cylinder(sys, pack, R, H);
  sys.set_record_contacts(true);
  sys.initialize();
  const std::uint32_t index = static_cast<std::uint32_t>(sys.n_walls() + 1); // the body's: after the walls and the cylinder
  const auto body_contacts = [&] {
    std::vector<RecordedContact> out;
    for (const RecordedContact &c : sys.recorded_contacts())
      if (c.wall && c.j == index)
        out.push_back(c);
    return out;
  };
  const int steps = 2000;
  std::vector<RecordedContact> evaluated = body_contacts(); // initialize()'s evaluation
  const std::size_t initial = body->windows.size();
  std::size_t evaluations = initial, forced = 0, held_with_contacts = 0;
  std::uint64_t rebuilds = sys.neighbour_rebuilds();
  unsigned int since = 0;
  int last_evaluated = 0; // steps up to and including the last evaluation
  for (int step = 0; step < steps; ++step) {
    body->advance(sys.time_step());
    sys.step();
    const bool rebuilt = sys.neighbour_rebuilds() != rebuilds;
    rebuilds = sys.neighbour_rebuilds();
    ++since;
    if (body->windows.size() > evaluations) { // evaluated at this step
      ASSERT_EQ(body->windows.size(), evaluations + 1);
      ASSERT_TRUE(since == hold || rebuilt || evaluations == 0) << "step " << step << ": " << since << " steps since";
      forced += since < hold;
      EXPECT_DOUBLE_EQ(body->windows.back(), since * sys.time_step()) << "step " << step;
      evaluations = body->windows.size();
      evaluated = body_contacts();
      since = 0;
      last_evaluated = step + 1;
    } else { // held: the last evaluation's contacts and forces, as they were
      ASSERT_LT(since, hold) << "step " << step;
      const std::vector<RecordedContact> now = body_contacts();
      ASSERT_EQ(now.size(), evaluated.size()) << "step " << step;
      for (std::size_t q = 0; q < now.size(); ++q) {
        EXPECT_EQ(now[q].i, evaluated[q].i);
        EXPECT_EQ(now[q].force, evaluated[q].force) << "step " << step;
        EXPECT_EQ(now[q].normal, evaluated[q].normal);
      }
      held_with_contacts += !now.empty();
    }
  }
  // Every step is an evaluation or a held step, and the windows add up to the run's time.
  EXPECT_EQ(static_cast<long>(body->windows.size() - initial) + body->held_steps(), steps);
  double total = 0.0;
  for (const double w : body->windows)
    total += w;
  EXPECT_NEAR(total, (last_evaluated + static_cast<double>(initial)) * sys.time_step(), 1e-12 * steps * sys.time_step());
  std::printf("held steps with contacts %zu, holds cut short by rebuilds %zu; forces evaluated by thread 0 / 1: "
              "%ld / %ld\n",
              held_with_contacts, forced, body->forces_by_thread()[0], body->forces_by_thread()[1]);
  EXPECT_GT(held_with_contacts, 1200u); // in contact on (nearly) all of the ~1,333 held steps
  EXPECT_GT(forced, 0u);               // rebuilds cut some holds short
  EXPECT_GT(body->forces_by_thread()[0], 50); // both threads evaluated
  EXPECT_GT(body->forces_by_thread()[1], 50);
}
