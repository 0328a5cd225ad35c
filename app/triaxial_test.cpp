#include "triaxial_test.h"

#include "consolidation_progress.h"
#include "entry_checks.h"
#include "interrupt.h"
#include "packing_file.h"
#include "specimen_packing.h"
#include "unbalanced_force.h"
#include "version.h"

#include "dem/atomic_file.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace app {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
const char *stage_name(bool shear) { return shear ? "shear" : "consolidation"; }
} // namespace

TriaxialTest::TriaxialTest(const TriaxialParameters &prm, const OutputFolder &output)
    : prm_(prm), dir_(output.path()) {
  const auto start = Clock::now();
  make_specimen();
  output.prepare();
  const std::string path = output.file(history_file);
  history_ = std::fopen(path.c_str(), "w");
  if (!history_)
    throw std::runtime_error("cannot create '" + path + "'");
  std::fprintf(history_, "time,stage,axial_strain,volumetric_strain,sigma_axial,sigma_radial,deviator,stress_ratio,"
                         "mean_stress,porosity,coordination_number,kinetic_energy,unbalanced_force_ratio\n");
  t_setup_ = seconds_since(start);
}

TriaxialTest::~TriaxialTest() {
  if (history_)
    std::fclose(history_);
}

double TriaxialTest::platen_area() const {
  const double R = sys_->cylinder_wall().radius();
  return 0.5 * sys_->wedge().angle() * R * R;
}

double TriaxialTest::volume() const { return platen_area() * sys_->specimen_height(); }

void TriaxialTest::make_specimen() {
  const dem::PackingData packing = specimen_packing(prm_);
  if (packing.size() == 0)
    throw dem::InputError("the specimen (Geometry, Particles) holds no particle");

  dem::MaterialTable mats;
  const ParticleParameters &pp = prm_.particles;
  const dem::Material solid{"particle", pp.density, pp.youngs_modulus, pp.poisson_ratio};
  // The walls are of the particles' elastic material; only the pair friction differs.
  const int ball = mats.add(solid), cylinder = mats.add(solid), platen = mats.add(solid);
  const auto pair = [&](int a, int b, double mu) {
    dem::PairProperties p;
    p.friction = mu;
    p.restitution = prm_.contact.restitution;
    p.normal_stiffness = prm_.contact.normal_stiffness;
    p.tangential_stiffness = prm_.contact.tangential_stiffness;
    mats.set_pair(a, b, p);
  };
  pair(ball, ball, prm_.contact.friction);
  pair(ball, cylinder, prm_.lateral.friction);
  pair(ball, platen, prm_.platens.friction);

  dem::DemSettings settings;
  settings.contact_model = prm_.contact.model == ContactLawKind::linear ? dem::ContactModel::linear_spring_dashpot
                                                                        : dem::ContactModel::hertz_mindlin;
  settings.time_step_factor = prm_.numerics.time_step_factor;
  settings.local_damping = prm_.numerics.consolidation_damping;
  settings.threads = static_cast<int>(prm_.numerics.threads);
  settings.wedge_sectors = static_cast<int>(prm_.geometry.n_sectors());
  sys_ = std::make_unique<dem::DemSystem>(mats, settings);
  for (std::size_t i = 0; i < packing.size(); ++i) {
    sys_->add_particle(packing.positions[i], packing.radii[i], ball,
                       packing.has_motion() ? packing.velocities[i] : dem::Vec3::Zero(),
                       packing.has_motion() ? packing.spins[i] : dem::Vec3::Zero());
    solid_volume_ += 4.0 / 3.0 * M_PI * std::pow(packing.radii[i], 3);
  }

  const double R = prm_.geometry.radius, H = prm_.geometry.height, sigma3 = prm_.loading.confining_stress;
  dem::StressServo servo{sigma3, prm_.loading.servo_gain, prm_.loading.servo_speed};
  bottom_ = sys_->add_wall(dem::PlaneWall::fixed(dem::Vec3::Zero(), dem::Vec3::UnitZ(), platen));
  top_ = sys_->add_wall(
      dem::PlaneWall::servo(dem::Vec3(0, 0, H), -dem::Vec3::UnitZ(), platen, 0.5 * sys_->wedge().angle() * R * R, servo));
  sys_->set_cylinder_wall(prm_.lateral.type == LateralKind::servo ? dem::CylinderWall::servo(R, cylinder, servo)
                                                                  : dem::CylinderWall::fixed(R, cylinder),
                          bottom_, top_);
  try {
    sys_->initialize();
  } catch (const dem::InputError &e) {
    // Overlaps across the periodic planes (packing_overlaps.h): the DEM numbers the particles in
    // file order.
    if (prm_.particles.source != PackingSource::file)
      throw;
    throw dem::InputError(prm_.particles.file + ": " + e.what() + " (particle i is " +
                          packing_row_rule(prm_.particles.file) + ")");
  }
  interval_steps_ = prm_.output.unit == IntervalUnit::steps
                        ? static_cast<std::uint64_t>(prm_.output.interval)
                        : std::max<std::uint64_t>(1, std::llround(prm_.output.interval / sys_->time_step()));
  h_ref_ = sys_->specimen_height();
  v_ref_ = volume();
  std::printf("specimen: %zu particles in a %.1f degree wedge, R = %.2f mm, H = %.2f mm, porosity %.4f, "
              "dt = %.3g s\n",
              packing.size(), 180.0 / M_PI * sys_->wedge().angle(), 1e3 * R, 1e3 * H, 1.0 - solid_volume_ / v_ref_,
              sys_->time_step());
}

void TriaxialTest::step(Stage stage, bool closing) {
  sys_->wall(top_).set_area(platen_area());
  // A signal noticed now makes this step the last (interrupt.h); it records the contacts for
  // the row's contact forces, as the last step of every row does.
  const bool last = interrupt_signal() != 0;
  sys_->set_record_contacts(closing || last || row_.n + 1 == interval_steps_);
  sys_->step();
  row_.add(sys_->wall(top_).normal_stress(), sys_->radial_stress());
  if (row_.n == interval_steps_) {
    write_row(stage, row_);
    row_ = StressMean();
  }
  if (last) { // finish the current row, then stop
    if (row_.n > 0)
      write_row(stage, row_);
    row_ = StressMean();
    if (stage == Stage::consolidation)
      consolidation_steps_ = sys_->steps_done();
    throw RunInterrupted();
  }
}

void TriaxialTest::write_row(Stage stage, const StressMean &s) {
  const auto start = Clock::now();
  const double sa = s.mean_axial(), sr = s.mean_radial(), p = (sa + 2.0 * sr) / 3.0, v = volume();
  const double z = sys_->coordination_number();
  const double ratio = sa / sr, eps_a = 1.0 - sys_->specimen_height() / h_ref_;
  std::fprintf(history_, "%.9g,%s,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.6g,%.9g,%.6g\n", sys_->time(),
               stage_name(stage == Stage::shear), eps_a, 1.0 - v / v_ref_, sa, sr, sa - sr, ratio, p,
               1.0 - solid_volume_ / v, z, sys_->energy().kinetic(), unbalanced_force_ratio(*sys_));
  std::fflush(history_);
  if (stage == Stage::shear && ++shear_rows_ % progress_rows_ == 0)
    std::printf("  shear: axial strain %.2f%%, sigma_axial %.2f kPa, sigma_radial %.2f kPa, ratio %.3f\n",
                100.0 * eps_a, sa / 1e3, sr / 1e3, ratio);
  if (stage == Stage::shear && ratio > peak_ratio_) {
    peak_ratio_ = ratio;
    strain_at_peak_ = eps_a;
  }
  t_output_ += seconds_since(start);
}

void TriaxialTest::consolidate() {
  const auto start = Clock::now();
  const LoadingParameters &l = prm_.loading;
  const bool servo = prm_.lateral.type == LateralKind::servo;
  bool done = false;
  double sa = 0.0, sr = 0.0;
  ConsolidationProgress progress;
  while (!done && sys_->steps_done() + l.consolidation_window <= l.consolidation_max_steps) {
    StressMean window;
    for (unsigned int k = 0; k < l.consolidation_window; ++k) {
      step(Stage::consolidation, k + 1 == l.consolidation_window);
      window.add(sys_->wall(top_).normal_stress(), sys_->radial_stress());
    }
    sa = window.mean_axial();
    sr = window.mean_radial();
    const double tol = l.consolidation_tolerance, s3 = l.confining_stress;
    progress.window(sys_->steps_done(), sa / s3 - 1.0, sr / s3 - 1.0, unbalanced_force_ratio(*sys_));
    done = std::abs(sa / s3 - 1.0) < tol && (!servo || std::abs(sr / s3 - 1.0) < tol);
  }
  t_consolidation_ = seconds_since(start);
  if (!done)
    throw std::runtime_error("consolidation did not reach Loading/Confining stress = " +
                             std::to_string(l.confining_stress) + " Pa within Loading/Consolidation tolerance = " +
                             std::to_string(l.consolidation_tolerance) + " in " + std::to_string(sys_->steps_done()) +
                             " steps (Loading/Consolidation maximum steps): last window sigma_axial = " +
                             std::to_string(sa) + " Pa, sigma_radial = " + std::to_string(sr) + " Pa");
  consolidation_steps_ = sys_->steps_done();
  consolidated_porosity_ = 1.0 - solid_volume_ / volume();
  std::printf("consolidated after %llu steps (%.2f s): sigma_axial = %.2f kPa, sigma_radial = %.2f kPa, "
              "H = %.3f mm, porosity %.4f, coordination %.3f\n",
              static_cast<unsigned long long>(consolidation_steps_), t_consolidation_, sa / 1e3, sr / 1e3,
              1e3 * sys_->specimen_height(), consolidated_porosity_, sys_->coordination_number());
}

void TriaxialTest::shear() {
  const auto start = Clock::now();
  if (row_.n > 0) // the partial interval closes the consolidation
    write_row(Stage::consolidation, row_);
  row_ = StressMean();
  h_ref_ = sys_->specimen_height();
  v_ref_ = volume();
  sys_->set_local_damping(prm_.numerics.shear_damping);
  sys_->wall(top_).set_velocity(dem::Vec3(0, 0, -prm_.loading.strain_rate * h_ref_));
  const auto steps = static_cast<std::uint64_t>(
      std::ceil(prm_.loading.final_axial_strain / prm_.loading.strain_rate / sys_->time_step()));
  // About ten progress lines, each with the stresses of a history row (interval averages).
  progress_rows_ = std::max<std::uint64_t>(1, steps / interval_steps_ / 10);
  for (std::uint64_t k = 1; k <= steps; ++k)
    step(Stage::shear, k == steps);
  if (row_.n > 0)
    write_row(Stage::shear, row_);
  t_shear_ = seconds_since(start);
}

void TriaxialTest::write_final_packing() const {
  const dem::ParticleStore &ps = sys_->particles();
  std::vector<std::size_t> order(ps.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ps.id[a] < ps.id[b]; });
  dem::PackingData out;
  for (const std::size_t i : order) {
    // The turn that maps the centre into the wedge also turns its velocity and spin.
    const dem::Mat3 &q = sys_->wedge().rotation(sys_->wedge().turn_into(ps.x[i]));
    out.positions.push_back(q * ps.x[i]);
    out.radii.push_back(ps.r[i]);
    out.velocities.push_back(q * ps.v[i]);
    out.spins.push_back(q * ps.w[i]);
  }
  write_packing_file(dir_ + "/" + prm_.output.final_packing, out);
}

void TriaxialTest::write_summary() const {
  const dem::PhaseTimes &t = sys_->phase_times();
  const double wall = t_setup_ + t_consolidation_ + t_shear_;
  const double n = static_cast<double>(sys_->particles().size()), steps = static_cast<double>(sys_->steps_done());
  char text[4096];
  std::snprintf(text, sizeof text,
                "{\n"
                "  \"version\": \"%s\",\n"
                "  \"completed\": %s,\n"
                "  \"interrupted\": %s,\n"
                "  \"n_particles\": %zu,\n"
                "  \"wedge_angle_deg\": %.17g,\n"
                "  \"time_step\": %.17g,\n"
                "  \"steps\": %llu,\n"
                "  \"consolidation_steps\": %llu,\n"
                "  \"shear_steps\": %llu,\n"
                "  \"consolidated_porosity\": %.17g,\n"
                "  \"final_porosity\": %.17g,\n"
                "  \"peak_stress_ratio\": %.17g,\n"
                "  \"axial_strain_at_peak\": %.17g,\n"
                "  \"wall_seconds\": %.6g,\n"
                "  \"particle_steps_per_second\": %.6g,\n"
                "  \"timing\": {\"setup\": %.6g, \"consolidation\": %.6g, \"shear\": %.6g, \"history_output\": %.6g, "
                "\"neighbour_search\": %.6g, \"forces\": %.6g, \"integration\": %.6g}\n"
                "}\n",
                version, interrupted_ ? "false" : "true", interrupted_ ? "true" : "false", sys_->particles().size(),
                180.0 / M_PI * sys_->wedge().angle(), sys_->time_step(),
                static_cast<unsigned long long>(sys_->steps_done()),
                static_cast<unsigned long long>(consolidation_steps_),
                static_cast<unsigned long long>(sys_->steps_done() - consolidation_steps_), consolidated_porosity_,
                1.0 - solid_volume_ / volume(), peak_ratio_, strain_at_peak_, wall, n * steps / t.total(), t_setup_,
                t_consolidation_, t_shear_, t_output_, t.search, t.forces, t.integration);
  const std::string path = dir_ + "/" + summary_file;
  dem::write_atomically(path, [&](const std::string &temporary) {
    std::FILE *f = std::fopen(temporary.c_str(), "w");
    if (!f || std::fputs(text, f) < 0 || std::fclose(f) != 0)
      throw std::runtime_error("cannot write '" + temporary + "' (for '" + path + "')");
  });
}

void TriaxialTest::print_timing() const {
  const dem::PhaseTimes &t = sys_->phase_times();
  const double n = static_cast<double>(sys_->particles().size()), steps = static_cast<double>(sys_->steps_done());
  std::printf("peak stress ratio %.3f at %.2f%% axial strain\n", peak_ratio_, 100.0 * strain_at_peak_);
  std::printf("timing (s): setup %.2f, consolidation %.2f, shear %.2f (of which history output %.2f); stepping: "
              "neighbour search %.2f, forces %.2f, integration %.2f; %.0f steps, %.3g particle-steps/s\n",
              t_setup_, t_consolidation_, t_shear_, t_output_, t.search, t.forces, t.integration, steps,
              n * steps / t.total());
}

void TriaxialTest::run() {
  catch_interrupts(); // from here on a signal leaves the state reached (interrupt.h)
  try {
    consolidate();
    shear();
  } catch (const RunInterrupted &) {
    interrupted_ = true;
    std::printf("interrupted by signal %d after %llu steps: writing the state reached\n", interrupt_signal(),
                static_cast<unsigned long long>(sys_->steps_done()));
  }
  write_final_packing();
  write_summary();
  print_timing();
}

} // namespace app
