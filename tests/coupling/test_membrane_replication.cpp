// The wedge under its membrane replicates the full specimen: a 90 degree wedge of spheres in its
// periodic membrane (MembraneBoundary: the DEM's image rows at the seam, the membrane's periodic
// constraint) against the full cylinder of the 4 turned copies of the packing in the closed
// sleeve (fem n_wedges = 1) of 4x the cells around.  Over a consolidation under the vacuum and
// the first 0.1% of axial strain, the same particle positions, membrane contact forces, membrane
// displacements and platen force (x 4), at the floor of a control: the full specimen turned
// about the axis, particles and membrane, against itself turned back.
//
// The floor is not the double round-off: the closest-point search stops once its next step
// would move xi by less than 1e-7 (SurfaceQueries), so a contact's foot moves by jumps of up to
// 1e-7 h (0.5 nm) whose moments round-off decides, and its normal by 1e-7 h / r ~ 4e-7: the
// control's contact forces differ by 4e-12 at step 250 and 3e-11 later, its positions by 3e-14 R
// to 2e-12 R; the DEM amplifies them little in this quiet scene (packing seed 4).  Seed 3 has
// spheres on the membrane (70-77 deg, z = 17-19 mm) whose contacts amplify the differences up
// to 1e4-fold per 250 steps: by step 1,500 the control's contact forces differed by 2e-2 to
// 8e-2 and its positions by 2e-5 R, where no tolerance separates a defect from the floor.
#include "coupling/membrane_boundary.h"
#include "triaxial/rigid_cylinder.h"
#include "triaxial/loading/monotonic.h"
#include "triaxial/stages.h"

#include "dem/packing/packing_generator.h"
#include "dem/packing/wedge_region.h"
#include "dem/system/dem_system.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

namespace {

using dem::Mat3;
using dem::Vec3;

// The specimen: 2.7-3.3 mm spheres in a 90 degree wedge of R = 21 mm (7 d), H = 30 mm (10 d):
// ~420 spheres.  The membrane: 6 x 5 cells of 5.5 mm x 6 mm (~2 d) in the wedge.
constexpr int sectors = 4;
constexpr double R = 21e-3, H = 30e-3, d_min = 2.7e-3, d_max = 3.3e-3; // m
constexpr unsigned int cells_around = 6, cells_along_height = 5;
constexpr double sigma3 = 80e3;                                              // Pa, the vacuum
constexpr double strain_rate = 1.0, ramp_strain = 1e-4, final_strain = 1e-3; // 1/s, -, -
constexpr std::uint64_t consolidation_steps = 2000, checkpoint = 250;        // DEM steps
// The sphere on the mould nearest to the seam is turned to this distance from it (m), its
// contact's nearest points a few micrometres from the seam's cell edge (it does not cross: see
// the end of the test).
constexpr double seam_gap = 10e-6;

/// The materials: the spheres (soft, E = 5 GPa: a long time step), the platens of the same
/// elastic material, the membrane in the contact law (a penalty modulus, as the app's default).
struct Materials {
  dem::MaterialTable table;
  int ball, platen, membrane;
};

Materials materials() {
  Materials m;
  m.ball = m.table.add({"ball", 2500.0, 5e9, 0.25});
  m.platen = m.table.add({"platen", 2500.0, 5e9, 0.25});
  m.membrane = m.table.add({"membrane", 930.0, 2e9, 0.49});
  const auto pair = [&](int a, int b, double mu) {
    dem::PairProperties p;
    p.friction = mu;
    p.restitution = 0.5;
    m.table.set_pair(a, b, p);
  };
  pair(m.ball, m.ball, 0.3);
  pair(m.ball, m.platen, 0.2);
  pair(m.ball, m.membrane, 0.3);
  return m;
}

dem::StressServo servo(double stress) { return {stress, 0.2, 0.05, 25.0}; }

/// The compacted specimen in the wedge: every sphere's state, the platens' distance and the
/// mould's radius (a servo: no longer R).
struct Specimen {
  std::vector<Vec3> x, v, w;
  std::vector<double> r;
  double height = 0.0, radius = 0.0;
};

/// A random packing (porosity 0.42) consolidated in the wedge to rest at sigma_3 in a mould of
/// the membrane's contact stiffness (both it and the top platen stress servos, Cundall damping
/// 0.3), as the app consolidates a membrane specimen before the mould comes off: the membrane
/// then starts on the overlaps its own contacts will have.  Not part of the comparison: the
/// three runs start from this state (positions, velocities, spins; no tangential histories).
Specimen compacted_specimen() {
  dem::PackingSpec spec;
  spec.region = std::make_shared<dem::WedgeRegion>(R, 0.0, H, sectors);
  spec.sizes = dem::SizeDistribution::uniform(d_min, d_max);
  spec.target_porosity = 0.42;
  spec.seed = 4;
  const dem::Packing pack = dem::PackingGenerator(spec).run();
  Materials m = materials();
  dem::DemSettings s;
  s.wedge_sectors = sectors;
  s.local_damping = 0.3;
  dem::DemSystem sys(m.table, s);
  double solid = 0.0;
  for (std::size_t i = 0; i < pack.radii.size(); ++i) {
    sys.add_particle(pack.centres[i], pack.radii[i], m.ball);
    solid += 4.0 / 3.0 * M_PI * std::pow(pack.radii[i], 3);
  }
  const std::size_t bottom = sys.add_wall(dem::PlaneWall::fixed(Vec3::Zero(), Vec3::UnitZ(), m.platen));
  const std::size_t top = sys.add_wall(dem::PlaneWall::servo(
      Vec3(0, 0, H), -Vec3::UnitZ(), m.platen, 0.5 * sys.wedge().angle() * R * R, servo(sigma3)));
  sys.set_cylinder_wall(dem::CylinderWall::fixed(R, m.membrane), bottom, top);
  sys.initialize();
  triaxial::RigidCylinder mould(sys, servo(sigma3));
  triaxial::StageSettings settings;
  settings.window = 1000;
  settings.tolerance = 0.02;
  settings.servo = servo(sigma3);
  settings.both_platens = false; // as the app's mould: the membrane is mounted on a bottom at z = 0
  triaxial::StageObserver quiet;
  triaxial::Stages stages(sys, bottom, top, mould, solid, settings, quiet);
  triaxial::Window last;
  const bool at_rest = stages.consolidate(sigma3, true, strain_rate, 200000, last);
  EXPECT_TRUE(at_rest) << "the mould consolidation: sigma_axial " << last.axial << " Pa, sigma_radial "
                       << last.radial << " Pa, unbalanced " << last.unbalanced;
  const dem::ParticleStore &p = sys.particles();
  Specimen out;
  out.x.resize(p.size()), out.v.resize(p.size()), out.w.resize(p.size()), out.r.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t id = static_cast<std::size_t>(p.id[i]);
    out.x[id] = p.x[i], out.v[id] = p.v[i], out.w[id] = p.w[i], out.r[id] = p.r[i];
  }
  out.height = sys.wall(top).point().z();
  out.radius = sys.cylinder_wall().radius();
  std::printf("compacted in the mould: %zu spheres, R = %.3f mm, H = %.3f mm, %llu steps, sigma_axial %.1f "
              "kPa, sigma_radial "
              "%.1f kPa\n",
              p.size(), 1e3 * out.radius, 1e3 * out.height, static_cast<unsigned long long>(sys.steps_done()),
              last.axial / 1e3, last.radial / 1e3);
  return out;
}

/// The specimen turned about the axis (and back into the wedge) so that the sphere on the
/// mould nearest to a periodic plane lies `gap` (m) from it, on its own side: a small drift
/// carries it across, where it touches the membrane through its image row.
Specimen turned_to_the_seam(Specimen s, double gap) {
  const dem::PeriodicWedge wedge(sectors);
  double best = std::numeric_limits<double>::infinity(), delta = 0.0;
  for (std::size_t i = 0; i < s.r.size(); ++i) {
    const double rho = std::hypot(s.x[i][0], s.x[i][1]), phi = std::atan2(s.x[i][1], s.x[i][0]);
    if (rho + s.r[i] < s.radius - 0.01 * s.r[i])
      continue; // not on the mould (its contacts overlap by ~1e-3 r)
    const double to_first = rho * phi, to_last = rho * (wedge.angle() - phi);
    if (std::min(to_first, to_last) < best) {
      best = std::min(to_first, to_last);
      delta = to_first < to_last ? (gap - to_first) / rho : (to_last - gap) / rho;
    }
  }
  const Mat3 turn = Eigen::AngleAxisd(delta, Vec3::UnitZ()).toRotationMatrix();
  for (std::size_t i = 0; i < s.r.size(); ++i) {
    const Mat3 q = wedge.rotation(wedge.turn_into(turn * s.x[i])) * turn;
    s.x[i] = q * s.x[i], s.v[i] = q * s.v[i], s.w[i] = q * s.w[i];
  }
  return s;
}

/// One particle's state at a checkpoint: its centre, and its membrane contact (the position of
/// the row it touches the membrane through, and the force on it), if any.
struct ParticleState {
  Vec3 x = Vec3::Zero(), contact_x = Vec3::Zero(), contact_f = Vec3::Zero();
  bool touching = false;
};

struct Snapshot {
  std::uint64_t step = 0;
  std::vector<ParticleState> particles; // by id
  std::vector<Vec3> u;                  // membrane nodal displacements, by node (dof / 3)
};

struct RunRecord {
  std::size_t n_particles = 0; // owned by the DEM (the wedge: N, the full cylinder: 4 N)
  std::vector<Vec3> nodes;     // the membrane's reference nodes (m)
  std::vector<Snapshot> snapshots;
  std::vector<double> platen_force; // top platen's axial force after each step (N)
  std::uint64_t image_contacts = 0; // membrane contacts seen through an image row, all steps
  // The bottom platen, a servo in the consolidation (StageSettings::both_platens): its rise (m),
  // the largest |u_z - rise| of the membrane's bottom edge then, how far the platen can move
  // between two exchanges (the edge follows it at each), and its travel in the shear.
  double bottom_rise = 0.0, bottom_edge_error = 0.0, bottom_lag_bound = 0.0, bottom_shear_travel = 0.0;
  double seconds = 0.0;
};

/// Keeps the run's record: the platen force every step, a snapshot every `checkpoint` steps,
/// the membrane contacts seen through image rows (every step's contacts are recorded).
class Recorder : public triaxial::StageObserver {
public:
  Recorder(const dem::DemSystem &sys, std::size_t top, const coupling::MembraneBoundary &membrane,
           RunRecord &run)
      : sys_(sys), top_(top), membrane_(membrane), run_(run) {}
  bool record_contacts(triaxial::Stage, bool) override { return true; }
  void after_step(triaxial::Stage) override {
    run_.platen_force.push_back(sys_.wall(top_).force().z());
    for (const dem::RecordedContact &c : sys_.recorded_contacts())
      run_.image_contacts += c.wall && c.j == membrane_surface() && c.i >= sys_.particles().size();
    if (sys_.steps_done() % checkpoint == 0)
      run_.snapshots.push_back(snapshot());
  }

private:
  /// The membrane is the one external boundary, after the two platens (no cylinder wall).
  std::uint32_t membrane_surface() const { return static_cast<std::uint32_t>(sys_.n_walls()); }

  Snapshot snapshot() const {
    const dem::ParticleStore &p = sys_.particles();
    Snapshot s;
    s.step = sys_.steps_done();
    s.particles.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
      s.particles[static_cast<std::size_t>(p.id[i])].x = p.x[i];
    for (const dem::RecordedContact &c : sys_.recorded_contacts())
      if (c.wall && c.j == membrane_surface()) {
        ParticleState &q = s.particles[static_cast<std::size_t>(p.id[c.i])];
        EXPECT_FALSE(q.touching) << "two membrane contacts of particle " << p.id[c.i];
        q.touching = true;
        q.contact_x = p.x[c.i];
        q.contact_f = c.force;
      }
    const dealii::Vector<double> &u = membrane_.membrane().displacement();
    for (dealii::types::global_dof_index k = 0; k + 2 < u.size(); k += 3)
      s.u.emplace_back(u[k], u[k + 1], u[k + 2]);
    return s;
  }

  const dem::DemSystem &sys_;
  std::size_t top_;
  const coupling::MembraneBoundary &membrane_;
  RunRecord &run_;
};

/// The specimen's n_copies turned copies (copy c: R^c, then `turn`) in a DEM of `wedge_sectors`
/// under the membrane of cells_around * n_copies cells around: the vacuum for
/// consolidation_steps, then the top platen shears to final_strain.  Single-threaded, no Cundall
/// damping (it acts per Cartesian component: the turned control would be another run).
RunRecord run_specimen(const Specimen &specimen, int wedge_sectors, const Mat3 &turn) {
  const auto start = std::chrono::steady_clock::now();
  const int n_copies = sectors / wedge_sectors;
  const dem::PeriodicWedge copies(sectors);
  Materials m = materials();
  dem::DemSettings s;
  s.wedge_sectors = wedge_sectors;
  s.threads = 1;
  dem::DemSystem sys(m.table, s);
  double solid = 0.0;
  for (int c = 0; c < n_copies; ++c)
    for (std::size_t i = 0; i < specimen.r.size(); ++i) {
      const Mat3 q = turn * copies.rotation(c);
      sys.add_particle(q * specimen.x[i], specimen.r[i], m.ball, q * specimen.v[i], q * specimen.w[i]);
      solid += 4.0 / 3.0 * M_PI * std::pow(specimen.r[i], 3);
    }
  // As TriaxialRun::attach_membrane: the platens, no cylinder wall, the bottom platen at z = 0.
  const std::size_t bottom = sys.add_wall(dem::PlaneWall::fixed(Vec3::Zero(), Vec3::UnitZ(), m.platen));
  const std::size_t top = sys.add_wall(
      dem::PlaneWall::servo(Vec3(0, 0, specimen.height), -Vec3::UnitZ(), m.platen,
                            0.5 * sys.wedge().angle() * specimen.radius * specimen.radius, servo(sigma3)));
  sys.initialize();
  fem::MembraneParameters mp;
  mp.mesh.radius = specimen.radius;
  mp.mesh.cells_around = cells_around * static_cast<unsigned int>(n_copies);
  mp.mesh.cells_along_height = cells_along_height;
  // The membrane solved to a tight balance at every exchange: the coupling's own tolerance
  // (a 1e-4 balance, one Newton iteration) leaves the soft, wrinkled membrane's state to the
  // tangent's round-off, which the turned control then shows as a floor of ~1e-5 in the contact
  // forces (measured), above what a broken seam makes in this short run.
  coupling::CouplingParameters coupling;
  coupling.resolve_tolerance = 1e-8;
  coupling::MembraneBoundary membrane(sys, bottom, top, mp, m.membrane, coupling);
  RunRecord out;
  out.n_particles = sys.particles().size();
  const auto &X = membrane.membrane().support_points();
  for (std::size_t k = 0; k + 2 < X.size(); k += 3)
    out.nodes.emplace_back(X[k][0], X[k][1], X[k][2]);
  Recorder recorder(sys, top, membrane, out);
  triaxial::StageSettings settings;
  settings.window = static_cast<unsigned int>(consolidation_steps);
  settings.servo = servo(sigma3);
  triaxial::Stages stages(sys, bottom, top, membrane, solid, settings, recorder);
  // A fixed number of steps (no rest criterion): the runs compared step by step.
  triaxial::Window w;
  stages.consolidate(sigma3, true, strain_rate, consolidation_steps, w,
                     [](const triaxial::Window &) { return false; });
  out.bottom_rise = sys.wall(bottom).point().z();
  const dealii::Vector<double> &u = membrane.membrane().displacement();
  for (std::size_t k = 0; k < out.nodes.size(); ++k)
    if (out.nodes[k].z() == 0.0)
      out.bottom_edge_error = std::max(out.bottom_edge_error, std::abs(u[3 * k + 2] - out.bottom_rise));
  out.bottom_lag_bound = servo(sigma3).max_speed * membrane.interval() * sys.time_step();
  triaxial::shear(stages, strain_rate, ramp_strain, final_strain);
  out.bottom_shear_travel = sys.wall(bottom).point().z() - out.bottom_rise;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "%d sector(s): %zu particles, membrane %u cells, %lu exchanges (%lu solves), interval %u, %llu steps, "
      "%llu neighbour rebuilds, %llu membrane contacts through image rows, %.1f s\n",
      wedge_sectors, out.n_particles, membrane.membrane().n_cells(), membrane.exchanges(), membrane.solves(),
      membrane.interval(), static_cast<unsigned long long>(sys.steps_done()),
      static_cast<unsigned long long>(sys.neighbour_rebuilds()),
      static_cast<unsigned long long>(out.image_contacts), out.seconds);
  return out;
}

/// Largest differences of a run from the reference run at one checkpoint: positions over R,
/// membrane contact forces over the reference's largest one, membrane displacements over its
/// largest one, and the platen force history (so far) over the reference's force.
struct Difference {
  double x = 0.0, f = 0.0, u = 0.0, platen = 0.0;
  Difference max(const Difference &o) const {
    return {std::max(x, o.x), std::max(f, o.f), std::max(u, o.u), std::max(platen, o.platen)};
  }
};

/// The run `other` against `reference`, each reference particle J against other's particle
/// J mod N turned by whichever of `turns` brings it nearest (the wedge: the four quarter turns;
/// the control: the one turn back), each reference node against the node of `other` the same
/// turn brings onto it, the reference's platen force against other's times the number of
/// reference particles per particle of other (the wedge: 4).
class Comparison {
public:
  Comparison(const RunRecord &reference, const RunRecord &other, std::vector<Mat3> turns)
      : ref_(reference), other_(other), turns_(std::move(turns)) {
    const double tol = 1e-9 * R;
    for (const Vec3 &X : ref_.nodes) {
      Node n{-1, 0};
      for (std::size_t k = 0; k < other_.nodes.size() && n.node < 0; ++k)
        for (std::size_t q = 0; q < turns_.size(); ++q)
          if ((turns_[q] * other_.nodes[k] - X).norm() < tol) {
            n = {static_cast<long>(k), q};
            break;
          }
      if (n.node < 0) // the sleeve's mesh must have 4x the wedge's cells around
        throw std::logic_error("no node of the compared membrane at a reference node");
      node_.push_back(n);
    }
  }

  Difference at(std::size_t snapshot) {
    const Snapshot &a = ref_.snapshots.at(snapshot), &b = other_.snapshots.at(snapshot);
    EXPECT_EQ(a.step, b.step);
    const std::size_t n = other_.n_particles;
    Difference d;
    double f_scale = 0.0, u_scale = 0.0;
    for (const ParticleState &p : a.particles)
      f_scale = std::max(f_scale, p.contact_f.norm());
    for (const Vec3 &u : a.u)
      u_scale = std::max(u_scale, u.norm());
    for (std::size_t J = 0; J < a.particles.size(); ++J) {
      const ParticleState &p = a.particles[J], &o = b.particles[J % n];
      d.x = std::max(d.x, (turns_[nearest(o.x, p.x)] * o.x - p.x).norm() / R);
      if (p.touching != o.touching)
        d.f = std::max(d.f, std::max(p.contact_f.norm(), o.contact_f.norm()) / f_scale); // a contact lost
      else if (p.touching)
        d.f = std::max(d.f, (turns_[nearest(o.contact_x, p.contact_x)] * o.contact_f - p.contact_f).norm() /
                                f_scale);
    }
    for (std::size_t k = 0; k < a.u.size(); ++k)
      d.u = std::max(d.u, (turns_[node_[k].turn] * b.u[node_[k].node] - a.u[k]).norm() / u_scale);
    const double copies = static_cast<double>(a.particles.size() / n);
    for (std::uint64_t step = platen_checked_; step < a.step; ++step)
      platen_ = std::max(platen_, std::abs(copies * other_.platen_force[step] - ref_.platen_force[step]) /
                                      std::abs(ref_.platen_force[step]));
    platen_checked_ = a.step;
    d.platen = platen_;
    return d;
  }

private:
  struct Node {
    long node;
    std::size_t turn;
  };
  std::size_t nearest(const Vec3 &o, const Vec3 &p) const {
    std::size_t best = 0;
    for (std::size_t q = 1; q < turns_.size(); ++q)
      if ((turns_[q] * o - p).norm() < (turns_[best] * o - p).norm())
        best = q;
    return best;
  }
  const RunRecord &ref_, &other_;
  std::vector<Mat3> turns_;
  std::vector<Node> node_;
  std::uint64_t platen_checked_ = 0;
  double platen_ = 0.0;
};

} // namespace

TEST(MembraneReplication, WedgeUnderItsMembraneEqualsTheFullSpecimen) {
  const Specimen specimen = turned_to_the_seam(compacted_specimen(), seam_gap);
  const dem::PeriodicWedge wedge(sectors);
  // The control's turn: one cell of the full sleeve (2 pi / 24 = 0.26 rad), so that the turned
  // membrane is the sleeve's own mesh (make_wedge_surface starts at phi = 0), its nodes at the
  // turned nodes to round-off; for the DEM an arbitrary angle (no multiple of the quarter turn).
  const double alpha = 2.0 * M_PI / (sectors * cells_around);
  const Mat3 turn = Eigen::AngleAxisd(alpha, Vec3::UnitZ()).toRotationMatrix();
  const RunRecord in_wedge = run_specimen(specimen, sectors, Mat3::Identity());
  const RunRecord full = run_specimen(specimen, 1, Mat3::Identity());
  const RunRecord turned = run_specimen(specimen, 1, turn);
  // The shear's step count follows from the height in floating point: one step more or less.
  const std::size_t checkpoints =
      std::min({in_wedge.snapshots.size(), full.snapshots.size(), turned.snapshots.size()});
  EXPECT_GE(checkpoints + 1, full.snapshots.size());
  std::vector<Mat3> quarters;
  for (int k = 0; k < sectors; ++k)
    quarters.push_back(wedge.rotation(k));
  Comparison of_wedge(full, in_wedge, quarters), of_control(full, turned, {turn.transpose()});
  Difference worst_wedge, worst_control;
  for (std::size_t k = 0; k < checkpoints; ++k) {
    const Difference w = of_wedge.at(k), c = of_control.at(k);
    worst_wedge = worst_wedge.max(w);
    worst_control = worst_control.max(c);
    std::printf(
        "step %5llu: wedge / control: position %.1e / %.1e, contact force %.1e / %.1e, membrane %.1e / %.1e, "
        "platen force %.1e / %.1e\n",
        static_cast<unsigned long long>(full.snapshots[k].step), w.x, c.x, w.f, c.f, w.u, c.u, w.platen,
        c.platen);
    // Fixed tolerances between the control's floor and the defects they guard against (worst
    // over the run; 'turn' the tangential force not turned with its row across the seam,
    // 'seam' the membrane's periodic constraint dropped):
    //                 control   wedge    turn     seam
    //   position/R    2.5e-12   2.3e-12  1.5e-6   8.9e-4     tolerance 1e-9
    //   contact force 2.2e-11   2.0e-11  2.4e-4   2.4e-1     tolerance 5e-9
    //   membrane u    6.6e-12   4.2e-12  1.7e-4   4.2e-1     tolerance 5e-9
    //   platen force  1.6e-11   1.4e-11  3.4e-5   2.2e-2     tolerance 2e-8
    // (built with -march=native; without it the control reads 2.4e-12, 2.2e-11, 3.7e-11 and
    // 2.4e-12, the wedge 2.1e-12, 2.6e-10, 6.0e-10 and 1.1e-10).  The defect 'turn' first shows
    // at step 1,250, as the sphere slides over the seam (position 3.2e-7, contact force 2.2e-5,
    // membrane 1.6e-5); 'seam' at step 250 (1.7e-4, 1.6e-1, 3.0e-1).  A multiple of the control
    // is no bound here: wedge and control are two realisations of the closest-point jumps.
    // Dropping the image rows' contacts changes the results by 3x the floor only (platen 2.7e-7,
    // membrane 2.0e-6): a sphere 20 um across the seam meets the membrane's edge through its
    // owner row nearly where its image meets it, 1 - sqrt(1 + (s/d)^2) ~ 1e-4 of its distance d;
    // that is the unit test OneContactContinuousAcrossThePeriodicSeam's to guard.
    const unsigned long long step = full.snapshots[k].step;
    EXPECT_LT(w.x, 1e-9) << "position, step " << step;
    EXPECT_LT(w.f, 5e-9) << "membrane contact force, step " << step;
    EXPECT_LT(w.u, 5e-9) << "membrane displacement, step " << step;
    EXPECT_LT(w.platen, 2e-8) << "platen force, step " << step;
  }
  // The control must sit a decade below each tolerance (the contact force's: 4x): above it, the
  // scene has become too chaotic for the comparison to tell a defect from the floor (see seed 3
  // above).
  EXPECT_LT(worst_control.x, 1e-10);
  EXPECT_LT(worst_control.f, 5e-10);
  EXPECT_LT(worst_control.u, 5e-10);
  EXPECT_LT(worst_control.platen, 2e-9);
  EXPECT_GT(worst_control.f, 0.0); // the control differs: it is a floor, not an identity
  // The sphere turned to 10 um from the seam does not drift across it (0 membrane contacts
  // through image rows, printed above).  Turned to 0.5-2 um it crosses (800-1,700 image contacts), but
  // that scene is chaotic: the control's positions differ by 3e-6 to 1e-5 R, as with 3-7 um
  // where it does not cross, so no tolerance there tells the 'turn' defect from the floor.  The
  // seam's contact and the turned history are the unit tests' (OneContactContinuousAcross-
  // ThePeriodicSeam, and the history turned with its row in test_membrane_contacts.cpp).
  // Both platens are servos in the consolidation: the bottom one moves (the specimen is
  // compacted from both ends) and the membrane's sealed bottom edge with it, set to the
  // platen's place at every exchange, so at most the platen's travel in one interval behind it,
  // at its speed limit (a servo's travel follows the packing: 82 um built with -march=native,
  // 6.6 um without; SealedBottomEdgeFollowsADrivenPlaten drives it by a prescribed amount).  In
  // the shear the platen stays put.
  for (const RunRecord *run : {&in_wedge, &full, &turned}) {
    std::printf("bottom platen: moved %.3g um in the consolidation, the membrane's edge off it by %.2g um "
                "(one interval at the speed limit: %.2g um); moved %.1e m in the shear\n",
                1e6 * run->bottom_rise, 1e6 * run->bottom_edge_error, 1e6 * run->bottom_lag_bound,
                run->bottom_shear_travel);
    EXPECT_LE(run->bottom_edge_error, (1.0 + 1e-9) * run->bottom_lag_bound);
    EXPECT_EQ(run->bottom_shear_travel, 0.0);
  }
  std::printf(
      "worst wedge / control: position %.1e / %.1e, contact force %.1e / %.1e, membrane %.1e / %.1e, platen "
      "force %.1e / %.1e; runs %.1f s, %.1f s, %.1f s\n",
      worst_wedge.x, worst_control.x, worst_wedge.f, worst_control.f, worst_wedge.u, worst_control.u,
      worst_wedge.platen, worst_control.platen, in_wedge.seconds, full.seconds, turned.seconds);
}

// The membrane's sealed bottom edge follows its platen: the compacted specimen under the vacuum,
// the bottom platen driven up at 10 mm/s over 2,000 steps (a prescribed rise of ~20 um), the top
// one fixed.  The edge is set to the platen's place at every exchange, so it lies at most the
// platen's travel in one interval behind it (exactly that at the step before each exchange: the
// platen's speed is constant); left behind, it would lag by the whole rise, 2,000 / interval
// times that bound by construction.
TEST(MembraneReplication, SealedBottomEdgeFollowsADrivenPlaten) {
  const Specimen specimen = compacted_specimen();
  Materials m = materials();
  dem::DemSettings s;
  s.wedge_sectors = sectors;
  s.threads = 1;
  dem::DemSystem sys(m.table, s);
  for (std::size_t i = 0; i < specimen.r.size(); ++i)
    sys.add_particle(specimen.x[i], specimen.r[i], m.ball, specimen.v[i], specimen.w[i]);
  const double speed = 0.01; // m/s
  const std::size_t bottom =
      sys.add_wall(dem::PlaneWall::moving(Vec3::Zero(), Vec3::UnitZ(), m.platen, Vec3(0, 0, speed)));
  const std::size_t top = sys.add_wall(dem::PlaneWall::fixed(Vec3(0, 0, specimen.height), -Vec3::UnitZ(), m.platen));
  sys.initialize();
  fem::MembraneParameters mp;
  mp.mesh.radius = specimen.radius;
  mp.mesh.cells_around = cells_around;
  mp.mesh.cells_along_height = cells_along_height;
  coupling::MembraneBoundary membrane(sys, bottom, top, mp, m.membrane, coupling::CouplingParameters());
  membrane.hold(sigma3);
  const auto &X = membrane.membrane().support_points();
  double worst = 0.0;
  for (int step = 0; step < 2000; ++step) {
    membrane.update();
    sys.step();
    const dealii::Vector<double> &u = membrane.membrane().displacement();
    for (std::size_t k = 0; k + 2 < X.size(); k += 3)
      if (X[k][2] == 0.0)
        worst = std::max(worst, std::abs(u[k + 2] - sys.wall(bottom).point().z()));
  }
  const double rise = sys.wall(bottom).point().z(), bound = speed * membrane.interval() * sys.time_step();
  std::printf("bottom platen driven up %.3g um; the edge at most %.3g um behind it (bound %.3g um, interval %u)\n",
              1e6 * rise, 1e6 * worst, 1e6 * bound, membrane.interval());
  EXPECT_NEAR(rise, 2000 * speed * sys.time_step(), 1e-9 * rise);
  EXPECT_LE(worst, (1.0 + 1e-9) * bound);
  EXPECT_GT(rise, 100.0 * bound); // the check tells an edge left behind apart
}
