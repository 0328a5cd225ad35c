#include "triaxial_run.h"

#include "entry_checks.h"
#include "history_columns.h"
#include "interrupt.h"
#include "packing_file.h"
#include "plots.h"
#include "specimen_packing.h"
#include "version.h"

#include "coupling/membrane_boundary.h"
#include "dem/io/atomic_file.h"
#include "fem/output/membrane_fields.h"
#include "fem/output/membrane_output.h"
#include "triaxial/unbalanced_force.h"

#include <deal.II/base/data_out_base.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace app {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// A number as a user would write it (%g): 0.3, 80000, 1e-05.
std::string fmt(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}
} // namespace

TriaxialRun::TriaxialRun(const TriaxialParameters &prm, const OutputFolder &output,
                         StageProgress::Mode progress)
    : prm_(prm), dir_(output.path()), progress_(progress, prm.output.progress_interval), results_(dir_) {
  const auto start = Clock::now();
  make_specimen();
  output.prepare();
  dem::write_text_atomically(output.file(parameters_file), prm_.effective);
  const std::string path = output.file(history_file);
  history_ = std::fopen(path.c_str(), "w");
  if (!history_)
    throw std::runtime_error("cannot create '" + path + "'");
  for (std::size_t c = 0; c < n_history_columns; ++c)
    std::fprintf(history_, "%s%s", c > 0 ? "," : "", history_columns[c].name);
  std::fputc('\n', history_);
  t_setup_ = seconds_since(start);
}

TriaxialRun::~TriaxialRun() {
  if (history_)
    std::fclose(history_);
}

void TriaxialRun::make_specimen() {
  const dem::PackingData packing = specimen_packing(prm_);
  if (packing.size() == 0)
    throw common::InputError("the specimen (Geometry, Particles) holds no particle");

  dem::MaterialTable mats;
  const ParticleParameters &pp = prm_.particles;
  const dem::Material solid{"particle", pp.density, pp.youngs_modulus, pp.poisson_ratio};
  // The walls are of the particles' elastic material; only the pair friction differs.  The
  // membrane in the contact law: a penalty modulus (Membrane/Contact/Contact modulus); the mould
  // of the membrane's specimen takes it on for the consolidation (attach_membrane's comment).
  const int ball = mats.add(solid), platen = mats.add(solid), cylinder = mats.add(solid);
  const fem::MaterialParameters &latex = prm_.membrane.material;
  const dem::Material penalty{"membrane", latex.density, prm_.membrane.contact_modulus, latex.poissons_ratio};
  const int membrane = mats.add(penalty);
  soft_mould_material_ = mats.add(penalty);
  ball_ = ball, cylinder_material_ = cylinder, platen_material_ = platen, membrane_material_ = membrane;
  const auto pair = [&](int a, int b, double mu, double mu_rolling) {
    dem::PairProperties p;
    p.friction = mu;
    p.rolling_friction = mu_rolling;
    p.restitution = prm_.contact.restitution;
    p.normal_stiffness = prm_.contact.normal_stiffness;
    p.tangential_stiffness = prm_.contact.tangential_stiffness;
    mats.set_pair(a, b, p);
  };
  // Rolling resistance between the particles only: the walls are smooth to rolling.
  pair(ball, ball, prm_.contact.friction, prm_.contact.rolling_friction);
  pair(ball, cylinder, prm_.lateral.friction, 0.0);
  pair(ball, soft_mould_material_, prm_.lateral.friction, 0.0);
  pair(ball, platen, prm_.platens.friction, 0.0);
  pair(ball, membrane, prm_.membrane.friction, 0.0);

  dem::DemSettings settings;
  settings.contact_model = prm_.contact.model;
  settings.time_step_factor = prm_.numerics.time_step_factor;
  settings.local_damping = prm_.numerics.consolidation_damping;
  settings.threads = static_cast<int>(prm_.numerics.threads);
  settings.wedge_sectors = static_cast<int>(prm_.geometry.n_sectors());
  const OutputParameters &o = prm_.output;
  settings.track_rotation =
      o.snapshot_rows > 0 && o.height_bins + o.radial_bins > 0; // the profiles' rotation
  settings.track_energy = o.energy_balance;
  sys_ = std::make_unique<dem::DemSystem>(mats, settings);
  for (std::size_t i = 0; i < packing.size(); ++i) {
    sys_->add_particle(packing.positions[i], packing.radii[i], ball,
                       packing.has_motion() ? packing.velocities[i] : common::Vec3::Zero(),
                       packing.has_motion() ? packing.spins[i] : common::Vec3::Zero());
    solid_volume_ += 4.0 / 3.0 * M_PI * std::pow(packing.radii[i], 3);
    mean_diameter_ += 2.0 * packing.radii[i] / static_cast<double>(packing.size());
  }

  // The walls start as the consolidation wants them; prepare() changes them for its stage.
  const double R = mould_radius(prm_, packing), H = mould_height(prm_),
               sigma3 = prm_.loading.confining_stress;
  if (R > prm_.geometry.radius)
    std::printf("the packing reaches %.3f mm from the axis, past Geometry/Radius = %.3f mm: the mould starts "
                "there\n",
                1e3 * R, 1e3 * prm_.geometry.radius);
  bottom_ = sys_->add_wall(dem::PlaneWall::fixed(common::Vec3::Zero(), common::Vec3::UnitZ(), platen));
  top_ = sys_->add_wall(dem::PlaneWall::servo(common::Vec3(0, 0, H), -common::Vec3::UnitZ(), platen,
                                              0.5 * sys_->wedge().angle() * R * R, servo(sigma3)));
  // The rigid cylinder, or the mould the membrane's specimen is made in.
  sys_->set_cylinder_wall(prm_.lateral.type == LateralKind::rigid_cylinder
                              ? dem::CylinderWall::servo(R, cylinder, servo(sigma3))
                              : dem::CylinderWall::fixed(R, cylinder),
                          bottom_, top_);
  try {
    sys_->initialize();
  } catch (const common::InputError &e) {
    // Overlaps across the periodic planes (packing_overlaps.h): the DEM numbers the particles in
    // file order.
    if (prm_.particles.source != PackingSource::file)
      throw;
    throw common::InputError(prm_.particles.file + ": " + e.what() + " (particle i is " +
                             packing_row_rule(prm_.particles.file) + ")");
  }
  cylinder_ = std::make_unique<triaxial::RigidCylinder>(*sys_, servo(sigma3));
  lateral_ = cylinder_.get();
  make_stages(!prm_.lateral.membrane()); // the membrane's mould: the bottom stays at z = 0
  interval_steps_ = prm_.output.unit == IntervalUnit::steps
                        ? static_cast<std::uint64_t>(prm_.output.interval)
                        : std::max<std::uint64_t>(1, std::llround(prm_.output.interval / sys_->time_step()));
  h_ref_ = height();
  v_ref_ = volume();
  previous_row_height_ = h_ref_;
  energy_start_ = sys_->energy().balance();
  std::printf("specimen: %zu particles in a %.1f degree wedge, R = %.2f mm, H = %.2f mm, porosity %.4f, "
              "dt = %.3g s\n",
              packing.size(), 180.0 / M_PI * sys_->wedge().angle(), 1e3 * R, 1e3 * H,
              1.0 - solid_volume_ / v_ref_, sys_->time_step());
}

void TriaxialRun::make_stages(bool bottom_servo) {
  triaxial::StageSettings stage;
  stage.both_platens = bottom_servo && prm_.loading.both_platens;
  stage.window = prm_.loading.consolidation_window;
  stage.tolerance = prm_.loading.consolidation_tolerance;
  stage.unbalanced = prm_.loading.consolidation_unbalanced;
  stage.creep_fraction = prm_.loading.consolidation_creep;
  stage.servo = servo(prm_.loading.confining_stress);
  stages_ = std::make_unique<triaxial::Stages>(*sys_, bottom_, top_, *lateral_, solid_volume_, stage, *this);
}

void TriaxialRun::attach_membrane() {
  const auto start = Clock::now();
  const double R = sys_->cylinder_wall().radius(), H = sys_->specimen_height();
  sys_->remove_cylinder_wall();
  const auto &radii = sys_->particles().r;
  const double largest = 2.0 * *std::max_element(radii.begin(), radii.begin() + sys_->particles().size());
  const double element =
      prm_.membrane.mesh.element_size > 0.0 ? prm_.membrane.mesh.element_size : 2.0 * largest;
  const unsigned int n = static_cast<unsigned int>(sys_->wedge().sectors());
  membrane_ = std::make_unique<coupling::MembraneBoundary>(*sys_, bottom_, top_,
                                                           prm_.membrane.fem_parameters(R, H, n, element),
                                                           membrane_material_, prm_.coupling.values);
  lateral_ = membrane_.get();
  make_stages(true);
  const fem::Membrane &m = membrane_->membrane();
  progress_.end_stage();
  std::printf("membrane: %u cells (%u x %u, degree %u), %u dofs, E = %g Pa, t = %g mm; the mould taken off; "
              "coupling: %s scheme, interval %s\n",
              m.n_cells(), m.parameters().mesh.n_phi(), m.parameters().mesh.n_z(), m.parameters().mesh.degree,
              static_cast<unsigned int>(m.n_dofs()), m.parameters().material.youngs_modulus,
              1e3 * m.parameters().material.thickness, membrane_->scheme().name(),
              prm_.coupling.values.interval > 0
                  ? (std::to_string(prm_.coupling.values.interval) + " DEM steps").c_str()
                  : "automatic");
  t_setup_ += seconds_since(start);
}

dem::StressServo TriaxialRun::servo(double stress) const {
  const LoadingParameters &l = prm_.loading;
  return dem::StressServo{stress, l.servo_gain, l.servo_speed, l.servo_window};
}

void TriaxialRun::set_frictions(double particles, double platens, double cylinder) {
  sys_->set_pair_friction(ball_, ball_, particles);
  sys_->set_pair_friction(ball_, platen_material_, platens);
  sys_->set_pair_friction(ball_, cylinder_material_, cylinder);
}

std::array<double, 4> TriaxialRun::love_weber() const {
  // The particles' moments summed over the specimen and over those whose centres lie in the
  // band sigma_radial is measured on: a particle's whole moment counts where its centre is, so
  // a band's sum is unbiased for a uniform stress (the spheres it cuts are in or out in
  // proportion to their volume inside, on average).
  const triaxial::MeasuredBand band = lateral_->measured_band();
  const std::vector<common::Mat3> moments = sys_->particle_stress_moments();
  const dem::ParticleStore &p = sys_->particles();
  common::Mat3 all = common::Mat3::Zero(), in_band = common::Mat3::Zero();
  for (std::size_t i = 0; i < moments.size(); ++i) {
    all += moments[i];
    if (p.x[i].z() >= band.z_low && p.x[i].z() < band.z_high)
      in_band += moments[i];
  }
  const common::Mat3 s = sys_->wedge().cylinder_average(all) / volume(),
                     b = sys_->wedge().cylinder_average(in_band) / band.volume;
  return {s(2, 2), 0.5 * (s(0, 0) + s(1, 1)), b(2, 2), 0.5 * (b(0, 0) + b(1, 1))};
}

void TriaxialRun::write_snapshot(Stage stage) {
  // After the last history row, once: a stage's end that is also a periodic snapshot's row
  // is written once.
  if (prm_.output.snapshot_rows == 0 || results_.rows() == 0 || results_.has_snapshot_at(results_.rows() - 1))
    return;
  const auto start = Clock::now();
  Snapshot snapshot = particle_snapshot(*sys_, [&](std::size_t j) {
    return j < sys_->n_walls()         ? sys_->wall(j).material()
           : sys_->has_cylinder_wall() ? sys_->cylinder_wall().material()
                                       : membrane_material_;
  });
  snapshot.stage = triaxial::stage_name(stage);
  snapshot.history_row = results_.rows() - 1;
  if (membrane_) {
    fem::Membrane &m = membrane_->membrane_for_output();
    const fem::MembraneFields f = fem::membrane_fields(m, membrane_->contact_forces());
    for (std::size_t I = 0; I < f.position.size(); ++I)
      for (unsigned int i = 0; i < 3; ++i) {
        snapshot.node_position.push_back(f.position[I][i]);
        snapshot.node_displacement.push_back(f.displacement[I][i]);
      }
    snapshot.contact_pressure = f.contact_pressure;
    for (const auto &q : f.quads)
      snapshot.quads.insert(snapshot.quads.end(), q.begin(), q.end());
    snapshot.stretch_1 = f.stretch_1;
    snapshot.stretch_2 = f.stretch_2;
    membrane_profile(f, snapshot);
    // The same state as a .vtu series (ParaView's own reader, the curved cells and the stresses).
    char name[32];
    std::snprintf(name, sizeof name, "membrane_%05zu.vtu", series_.size());
    fem::write_membrane_vtu(m, f, dir_ + "/" + name);
    series_.emplace_back(sys_->time(), name);
    // The whole series again at each snapshot, atomically: a reader (ParaView while the run goes
    // on, or after an interrupted run) sees the last complete one.
    std::ostringstream pvd;
    dealii::DataOutBase::write_pvd_record(pvd, series_);
    dem::write_text_atomically(dir_ + "/" + membrane_series_file, pvd.str());
  }
  const double z_low = sys_->wall(bottom_).point().z(), z_high = sys_->wall(top_).point().z();
  if (prm_.output.height_bins > 0) {
    std::vector<double> area = snapshot.height_area;
    if (area.empty()) // the rigid boundary's cross-section
      area.assign(prm_.output.height_bins, lateral_->platen_area());
    snapshot.height = triaxial::height_profile(*sys_, z_low, z_high, area);
  }
  if (prm_.output.radial_bins > 0)
    snapshot.radial = triaxial::radial_profile(
        *sys_, prm_.output.radial_bins, membrane_ ? snapshot.membrane_radius : sys_->cylinder_wall().radius(),
        z_low, z_high);
  results_.write_snapshot(snapshot);
  t_output_ += seconds_since(start);
}

void TriaxialRun::membrane_profile(const fem::MembraneFields &f, Snapshot &snapshot) const {
  // The membrane's rings of nodes (one reference height each): their mean distance from the axis
  // and radial displacement, at their mean deformed height.
  std::map<long long, std::array<double, 4>> rings; // reference z (nm) -> sums of z, rho, u_r, count
  for (std::size_t I = 0; I < f.position.size(); ++I) {
    const dealii::Point<3> &x = f.position[I];
    const dealii::Tensor<1, 3> &u = f.displacement[I];
    const double rho = std::hypot(x[0], x[1]), ur = (x[0] * u[0] + x[1] * u[1]) / rho;
    std::array<double, 4> &ring = rings[std::llround(1e9 * (x[2] - u[2]))];
    ring[0] += x[2], ring[1] += rho, ring[2] += ur, ring[3] += 1.0;
  }
  std::vector<double> z, rho, ur;
  for (const auto &[key, ring] : rings) {
    z.push_back(ring[0] / ring[3]);
    rho.push_back(ring[1] / ring[3]);
    ur.push_back(ring[2] / ring[3]);
  }
  // At each height bin's middle, linearly between the rings: the bin's cross-section theta/2
  // rho^2 and the radial displacement; the whole membrane's mean radius for the radial bins.
  const unsigned int bins = prm_.output.height_bins;
  const double z_low = sys_->wall(bottom_).point().z(), z_high = sys_->wall(top_).point().z();
  const auto at = [&](const std::vector<double> &v, double zm) {
    const std::size_t k = std::min<std::size_t>(
        std::max<std::ptrdiff_t>(std::upper_bound(z.begin(), z.end(), zm) - z.begin(), 1), z.size() - 1);
    const double s = std::clamp((zm - z[k - 1]) / (z[k] - z[k - 1]), 0.0, 1.0);
    return (1.0 - s) * v[k - 1] + s * v[k];
  };
  for (unsigned int b = 0; b < bins; ++b) {
    const double zm = z_low + (b + 0.5) * (z_high - z_low) / bins;
    const double r = at(rho, zm);
    snapshot.height_area.push_back(0.5 * sys_->wedge().angle() * r * r);
    snapshot.membrane_radial_displacement.push_back(at(ur, zm));
  }
  snapshot.membrane_radius = std::accumulate(rho.begin(), rho.end(), 0.0) / static_cast<double>(rho.size());
}

bool TriaxialRun::record_contacts(Stage, bool last) {
  // A signal noticed now makes this step the last (interrupt.h); it records the contacts for
  // the row's contact forces, as the last step of every row does.
  signalled_ = interrupt_signal() != 0;
  return last || signalled_ || row_.n + 1 == interval_steps_;
}

void TriaxialRun::after_step(Stage stage) {
  row_.add(stages_->axial_stress(), lateral_->radial_stress());
  if (sys_->steps_done() % 64 == 0) // a clock read and a few divisions: negligible every 64 steps
    report_progress(stage);
  if (row_.n == interval_steps_) {
    write_row(stage, row_);
    row_ = StressMean();
  }
  if (signalled_) { // finish the current row, then stop
    if (row_.n > 0)
      write_row(stage, row_);
    row_ = StressMean();
    if (stage == Stage::preparation)
      preparation_steps_ = sys_->steps_done();
    else if (stage == Stage::consolidation)
      consolidation_steps_ = sys_->steps_done() - preparation_steps_;
    throw RunInterrupted();
  }
}

void TriaxialRun::after_window(Stage stage, const triaxial::Window &w) {
  // The targets: the preparation's stress, an isotropic hold's pressure, else sigma_3.
  const double sigma3 = prm_.loading.confining_stress;
  const double lateral = stage == Stage::isotropic ? stages_->held_stress() : sigma3;
  const double target =
      stage == Stage::preparation && prm_.preparation.stress > 0.0 ? prm_.preparation.stress : lateral;
  char text[160];
  std::snprintf(
      text, sizeof text,
      "sigma_axial/target - 1 = %+.4f, sigma_radial/target - 1 = %+.4f, unbalanced force ratio %.3g, "
      "porosity %.4f",
      w.axial / target - 1.0, w.radial / lateral - 1.0, w.unbalanced, w.porosity);
  progress_detail_ = text;
  report_progress(stage);
}

void TriaxialRun::report_progress(Stage stage) {
  const double eps_a = 1.0 - height() / h_ref_;
  const bool loading = stage == Stage::shear || stage == Stage::isotropic;
  if (stage != progress_stage_) { // the strain restarts at 0; the last stage's figures are gone
    progress_stage_ = stage;
    progress_strain_ = eps_a;
    progress_detail_.clear();
  }
  if (loading) // the path travelled: strain turns count both ways
    loading_travel_ += std::abs(eps_a - progress_strain_);
  progress_strain_ = eps_a;
  const double ratio = row_.n > 0 ? row_.mean_axial() / row_.mean_radial()
                                  : stages_->axial_stress() / lateral_->radial_stress();
  const double done =
      loading && loading_path_ > 0.0 ? std::min(1.0, loading_travel_ / loading_path_) : std::nan("");
  progress_.update(triaxial::stage_name(stage), sys_->steps_done(), eps_a, ratio, done, progress_detail_);
}

double TriaxialRun::energy_balance_error() const {
  // The books' drift over the energy that went through them: the work of the walls and the
  // membrane on the particles, what was dissipated, and the mechanical energy at the start.
  if (!prm_.output.energy_balance)
    return std::nan("");
  const dem::EnergyBook e = sys_->energy();
  const double through = std::abs(e.wall_work) + e.dissipated() + std::abs(energy_start_);
  return through > 0.0 ? (e.balance() - energy_start_) / through : 0.0;
}

void TriaxialRun::write_row(Stage stage, const StressMean &s) {
  const auto start = Clock::now();
  const double sa = s.mean_axial(), sr = s.mean_radial(), p = (sa + 2.0 * sr) / 3.0, v = volume();
  const double z = sys_->coordination_number();
  const double ratio = sa / sr, eps_a = 1.0 - height() / h_ref_;
  const std::array<double, 4> lw = love_weber();
  const double row_time = sys_->time() - previous_row_time_;
  const double strain_rate =
      row_time > 0.0 ? std::abs(std::log(height() / previous_row_height_)) / row_time : 0.0;
  const double inertial = strain_rate * mean_diameter_ * std::sqrt(prm_.particles.density / p);
  previous_row_time_ = sys_->time(), previous_row_height_ = height();
  HistoryRow row;
  row.stage = triaxial::stage_name(stage);
  row.value = {sys_->time(),
               std::nan(""),
               eps_a,
               1.0 - v / v_ref_,
               sa,
               sr,
               sa - sr,
               ratio,
               p,
               1.0 - solid_volume_ / v,
               z,
               sys_->energy().kinetic(),
               triaxial::unbalanced_force_ratio(*sys_),
               lw[0],
               lw[1],
               lw[2],
               lw[3],
               static_cast<double>(stages_->segment()),
               inertial,
               energy_balance_error()};
  for (std::size_t c = 0; c < n_history_columns; ++c) {
    if (c > 0)
      std::fputc(',', history_);
    if (c == stage_column)
      std::fputs(row.stage.c_str(), history_);
    else
      std::fprintf(history_, history_columns[c].format, row.value[c]);
  }
  std::fputc('\n', history_);
  std::fflush(history_);
  results_.add_row(row);
  if (prm_.output.snapshot_rows > 0 && results_.rows() % prm_.output.snapshot_rows == 0)
    write_snapshot(stage);
  const bool loading = stage == Stage::shear || stage == Stage::isotropic;
  if (loading) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "segment %u, volumetric strain %+.3f%%, sigma_axial %.2f kPa, sigma_radial %.2f kPa",
                  stages_->segment(), 100.0 * (1.0 - v / v_ref_), sa / 1e3, sr / 1e3);
    progress_detail_ = text;
  }
  if (loading && progress_rows_ > 0 && ++shear_rows_ % progress_rows_ == 0 &&
      progress_.mode() != StageProgress::Mode::quiet && (progress_.clear_line(), true))
    std::printf("  %s: segment %u, axial strain %.2f%%, volumetric strain %+.3f%%, sigma_axial %.2f kPa, "
                "sigma_radial %.2f kPa, ratio %.3f\n",
                triaxial::stage_name(stage), stages_->segment(), 100.0 * eps_a, 100.0 * (1.0 - v / v_ref_),
                sa / 1e3, sr / 1e3, ratio);
  if (loading) {
    max_inertial_number_ = std::max(max_inertial_number_, inertial);
    if (inertial > 1e-3 && !warned_inertial_) {
      warned_inertial_ = true;
      progress_.clear_line();
      std::printf(
          "warning: inertial number I = %.2g > 1e-3 at axial strain %.3f%% (strain rate %.3g 1/s): the "
          "loading is not quasi-static; lower Loading/Strain rate\n",
          inertial, 100.0 * eps_a, strain_rate);
    }
  }
  // The peak is a property of the material response: rows within the start-up ramp are
  // tracked apart, so that a start-up transient can be reported but never taken for it.
  if (stage == Stage::shear && eps_a < prm_.loading.ramp_strain) {
    ramp_peak_ratio_ = std::max(ramp_peak_ratio_, ratio);
  } else if (stage == Stage::shear && ratio > peak_ratio_) {
    peak_ratio_ = ratio;
    strain_at_peak_ = eps_a;
  }
  t_output_ += seconds_since(start);
}

void TriaxialRun::prepare() {
  const PreparationParameters &p = prm_.preparation;
  if (p.method == PreparationMethod::none)
    return;
  const auto start = Clock::now();
  const LoadingParameters &l = prm_.loading;
  const double stress = p.stress > 0.0 ? p.stress : l.confining_stress;
  // In the mould: the lateral wall fixed at R, the top platen compacting, every contact at the
  // preparation friction.
  set_frictions(p.friction, p.friction, p.friction);
  sys_->reset_rotations(); // the profiles' rotation: since the stage began
  const double R = sys_->cylinder_wall().radius();
  triaxial::Window w;
  const bool to_target = p.target_porosity > 0.0;
  const triaxial::Stages::Outcome outcome =
      stages_->compact(stress, p.target_porosity, p.porosity_tolerance, p.max_steps, w);
  const bool done = outcome != triaxial::Stages::Outcome::max_steps;
  if (!done)
    throw std::runtime_error("preparation did not reach " +
                             (to_target ? "Preparation/Target porosity = " + fmt(p.target_porosity)
                                        : std::string("rest (Preparation/Target porosity = 0)")) +
                             " within Preparation/Maximum steps = " + std::to_string(p.max_steps) +
                             ": porosity " + fmt(w.porosity) + ", sigma_axial " + fmt(w.axial) +
                             " Pa, unbalanced force ratio " + fmt(w.unbalanced));
  if (to_target && outcome == triaxial::Stages::Outcome::rest)
    throw common::InputError(
        "Preparation/Target porosity = " + fmt(p.target_porosity) +
        " is denser than this preparation reaches: the packing came to rest at porosity " + fmt(w.porosity) +
        " with Preparation/Friction = " + fmt(p.friction) + " under " + fmt(stress) +
        " Pa; lower Preparation/Friction or raise the target porosity");
  if (std::abs(sys_->cylinder_wall().radius() - R) > 0.0)
    throw std::logic_error("TriaxialRun::prepare: the mould moved");
  // The test: its frictions from zero tangential forces (the consolidation sets the walls).
  set_frictions(prm_.contact.friction, prm_.platens.friction, prm_.lateral.friction);
  sys_->clear_tangential_histories();
  if (row_.n > 0) // the partial interval closes the preparation
    write_row(Stage::preparation, row_);
  row_ = StressMean();
  write_snapshot(Stage::preparation);
  preparation_steps_ = sys_->steps_done();
  prepared_porosity_ = w.porosity;
  prepared_height_ = height();
  t_preparation_ = seconds_since(start);
  progress_.end_stage();
  std::printf(
      "prepared after %llu steps (%.2f s): porosity %.4f, H = %.3f mm, sigma_axial = %.2f kPa, unbalanced "
      "force ratio %.2g\n",
      static_cast<unsigned long long>(preparation_steps_), t_preparation_, prepared_porosity_, 1e3 * height(),
      w.axial / 1e3, w.unbalanced);
}

triaxial::Window TriaxialRun::consolidate_stage(bool lateral_servo) {
  const LoadingParameters &l = prm_.loading;
  const double s3 = l.confining_stress, tol = l.consolidation_tolerance;
  triaxial::Window w;
  const bool done = stages_->consolidate(s3, lateral_servo, l.strain_rate, l.consolidation_max_steps, w);
  if (!done)
    throw std::runtime_error(
        "consolidation" + std::string(membrane_ ? " under the membrane" : "") +
        " did not reach Loading/Confining stress = " + fmt(s3) +
        " Pa within Loading/Consolidation tolerance = " + fmt(tol) +
        " and Loading/Consolidation unbalanced force ratio = " + fmt(l.consolidation_unbalanced) +
        " and Loading/Consolidation creep fraction = " + fmt(l.consolidation_creep) +
        " in Loading/Consolidation maximum steps = " + std::to_string(l.consolidation_max_steps) +
        ": last window sigma_axial = " + fmt(w.axial) + " Pa (the bottom platen " + fmt(w.bottom) +
        " Pa), sigma_radial = " + fmt(w.radial) + " Pa, unbalanced force ratio " + fmt(w.unbalanced) +
        ", creep rate " + fmt(w.creep_rate) + " 1/s");
  return w;
}

void TriaxialRun::consolidate() {
  const auto start = Clock::now();
  sys_->reset_rotations(); // the profiles' rotation: since the stage began
  const double z_bottom = sys_->wall(bottom_).point().z(), z_top = sys_->wall(top_).point().z();
  h_ref_ = height();
  v_ref_ = volume();
  // Consolidated: both stresses at sigma_3 and the specimen at rest, so that the shear starts
  // from equilibrium (stress ratio 1 up to the tolerance): see triaxial::Stages::consolidate.
  // The rigid cylinder holds sigma_3 as a stress servo (fixed: not at all).  The membrane's
  // specimen is consolidated in its mould first, the mould a servo at sigma_3 (the vacuum
  // applied with the mould still on) whose contacts have the membrane's stiffness, then the
  // mould is taken off and the membrane holds the vacuum until the specimen is at rest again:
  // the membrane starts on a specimen that presses on it with sigma_3 everywhere, with the
  // overlaps its own contacts will have (with a steel mould they are ~10x smaller, the contacts
  // ~20x softer: the membrane's first exchanges then fall in by most of an overlap and its
  // Newton fails), not on a loose packing it would have to be drawn onto.
  if (prm_.lateral.membrane()) // the mould with the membrane's contact stiffness, a servo at sigma_3
    sys_->set_cylinder_wall(dem::CylinderWall::servo(sys_->cylinder_wall().radius(), soft_mould_material_,
                                                     servo(prm_.loading.confining_stress)),
                            bottom_, top_);
  triaxial::Window w = consolidate_stage(prm_.lateral.type != LateralKind::fixed_cylinder);
  if (prm_.lateral.membrane()) {
    progress_.end_stage();
    std::printf(
        "consolidated in the mould after %llu steps: sigma_axial = %.2f kPa, sigma_radial = %.2f kPa\n",
        static_cast<unsigned long long>(sys_->steps_done() - preparation_steps_), w.axial / 1e3,
        w.radial / 1e3);
    attach_membrane();
    w = consolidate_stage(true);
  }
  t_consolidation_ = seconds_since(start);
  consolidation_steps_ = sys_->steps_done() - preparation_steps_;
  consolidated_porosity_ = stages_->porosity();
  shear_start_ratio_ = w.axial / w.radial;
  bottom_travel_ = sys_->wall(bottom_).point().z() - z_bottom;
  top_travel_ = sys_->wall(top_).point().z() - z_top;
  progress_.end_stage();
  std::printf("consolidated after %llu steps (%.2f s): sigma_axial = %.2f kPa (bottom platen %.2f kPa), "
              "sigma_radial = %.2f kPa, H = %.3f mm (the platens moved %+.1f / %+.1f um), porosity %.4f, "
              "coordination %.3f, unbalanced force ratio %.2g, creep rate %.2g 1/s\n",
              static_cast<unsigned long long>(consolidation_steps_), t_consolidation_, w.axial / 1e3,
              w.bottom / 1e3, w.radial / 1e3, 1e3 * height(), 1e6 * bottom_travel_, 1e6 * top_travel_,
              consolidated_porosity_, sys_->coordination_number(), w.unbalanced, w.creep_rate);
  if (row_.n > 0) // the partial interval closes the consolidation
    write_row(Stage::consolidation, row_);
  row_ = StressMean();
  write_snapshot(Stage::consolidation);
}

void TriaxialRun::load() {
  const auto start = Clock::now();
  h_ref_ = height();
  v_ref_ = volume();
  sys_->set_local_damping(prm_.numerics.shear_damping);
  sys_->reset_rotations(); // the profiles' rotation: since the stage began
  const triaxial::LoadingProgram &program = *prm_.loading.program;
  const triaxial::LoadingContext c = prm_.loading.context();
  // About ten progress lines, each with the stresses of a history row (interval averages); a
  // stress-controlled path prints its windows instead.
  const double steps = program.path_strain(c) / (c.strain_rate * sys_->time_step());
  loading_path_ = program.path_strain(c);
  progress_rows_ =
      steps > 0.0 ? std::max<std::uint64_t>(1, static_cast<std::uint64_t>(steps / interval_steps_ / 10)) : 0;
  stages_->begin_loading();
  program.run(*stages_, c);
  progress_.end_stage();
  if (row_.n > 0)
    write_row(program.stage(), row_);
  t_shear_ = seconds_since(start);
  write_snapshot(program.stage());
  if (program.stage() == Stage::shear && ramp_peak_ratio_ > peak_ratio_)
    std::printf(
        "warning: the stress ratio within the start-up ramp (%.3f, Loading/Ramp strain = %g) exceeds the "
        "peak past it (%.3f): the start-up is not quasi-static; lower Loading/Strain rate or raise "
        "Loading/Ramp strain\n",
        ramp_peak_ratio_, c.ramp_strain, peak_ratio_);
  for (const triaxial::TurningPoint &t : stages_->turning_points())
    std::printf(
        "  turning point %u (%s): axial strain %.4f%%, sigma_axial %.2f kPa, sigma_radial %.2f kPa, q %.2f "
        "kPa\n",
        t.segment, t.target.c_str(), 100.0 * t.axial_strain, t.axial / 1e3, t.radial / 1e3,
        (t.axial - t.radial) / 1e3);
}

void TriaxialRun::write_final_packing() const {
  const dem::ParticleStore &ps = sys_->particles();
  std::vector<std::size_t> order(ps.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ps.id[a] < ps.id[b]; });
  dem::PackingData out;
  for (const std::size_t i : order) {
    // The turn that maps the centre into the wedge also turns its velocity and spin.
    const common::Mat3 &q = sys_->wedge().rotation(sys_->wedge().turn_into(ps.x[i]));
    out.positions.push_back(q * ps.x[i]);
    out.radii.push_back(ps.r[i]);
    out.velocities.push_back(q * ps.v[i]);
    out.spins.push_back(q * ps.w[i]);
  }
  write_packing_file(dir_ + "/" + prm_.output.final_packing, out);
}

void TriaxialRun::write_summary() const {
  const dem::PhaseTimes &t = sys_->phase_times();
  const double wall = t_setup_ + t_preparation_ + t_consolidation_ + t_shear_;
  const double n = static_cast<double>(sys_->particles().size()),
               steps = static_cast<double>(sys_->steps_done());
  // nlohmann::json writes a NaN (or an infinity) as null: a reader sees "not measured".
  using Json = nlohmann::ordered_json;
  Json lateral = "rigid cylinder";
  double membrane_s = 0.0, coupling_s = 0.0;
  if (membrane_) { // the membrane's discretisation and coupling
    const fem::Membrane &m = membrane_->membrane();
    const auto &radii = sys_->particles().r;
    const double r_min = *std::min_element(radii.begin(), radii.begin() + sys_->particles().size());
    membrane_s = membrane_->membrane_seconds();
    coupling_s = membrane_->coupling_seconds() + t.external;
    lateral = Json{{"type", "membrane"},
                   {"cells", m.n_cells()},
                   {"dofs", m.n_dofs()},
                   {"scheme", membrane_->scheme().name()},
                   {"interval_steps", membrane_->interval()},
                   {"contact_hold_steps", membrane_->contacts().hold_steps()},
                   {"exchanges", membrane_->exchanges()},
                   {"solves", membrane_->solves()},
                   {"held_at_speed_limit", membrane_->held_exchanges()},
                   {"contacts", membrane_->contacts().n_contacts()},
                   {"max_overlap_over_radius", membrane_->contacts().max_overlap() / r_min},
                   {"mean_overlap_over_radius", membrane_->contacts().mean_overlap() / r_min},
                   {"radial_stress_whole_membrane", membrane_->radial_stress_all()},
                   {"membrane_axial_strain", membrane_->membrane_axial_strain()},
                   {"membrane_axial_stress", membrane_->membrane_axial_stress()},
                   {"astm_membrane_correction", astm_correction()}};
  }
  Json turns = Json::array();
  for (const triaxial::TurningPoint &p : stages_->turning_points())
    turns.push_back(Json{{"segment", p.segment},
                         {"target", p.target},
                         {"time", p.time},
                         {"axial_strain", p.axial_strain},
                         {"sigma_axial", p.axial},
                         {"sigma_radial", p.radial},
                         {"deviator", p.axial - p.radial},
                         {"stress_ratio", p.axial / p.radial}});
  const std::uint64_t loading_steps = sys_->steps_done() - consolidation_steps_ - preparation_steps_;
  Json summary{{"version", version},
               {"completed", !interrupted_},
               {"interrupted", interrupted_},
               {"n_particles", sys_->particles().size()},
               {"lateral_boundary", lateral},
               {"wedge_angle_deg", 180.0 / M_PI * sys_->wedge().angle()},
               {"time_step", sys_->time_step()},
               {"steps", sys_->steps_done()},
               {"preparation_steps", preparation_steps_},
               {"consolidation_steps", consolidation_steps_},
               {"shear_steps", loading_steps},
               {"prepared_porosity", prepared_porosity_},
               {"prepared_height", prepared_height_},
               {"consolidated_porosity", consolidated_porosity_},
               {"shear_start_stress_ratio", shear_start_ratio_},
               {"consolidation_platen_travel", {{"bottom", bottom_travel_}, {"top", top_travel_}}},
               {"loading_program", prm_.loading.program->name()},
               {"turning_points", turns},
               {"max_inertial_number", max_inertial_number_},
               {"ramp_strain", prm_.loading.ramp_strain},
               {"ramp_peak_stress_ratio", ramp_peak_ratio_},
               {"final_porosity", 1.0 - solid_volume_ / volume()},
               {"peak_stress_ratio", peak_ratio_},
               {"axial_strain_at_peak", strain_at_peak_},
               {"wall_seconds", wall},
               {"particle_steps_per_second", n * steps / t.total()},
               {"timing",
                {{"setup", t_setup_},
                 {"preparation", t_preparation_},
                 {"consolidation", t_consolidation_},
                 {"shear", t_shear_},
                 {"history_output", t_output_},
                 {"neighbour_search", t.search},
                 {"forces", t.forces - t.external},
                 {"integration", t.integration},
                 {"images", t.images},
                 {"membrane", membrane_s},
                 {"coupling", coupling_s}}}};
  dem::write_text_atomically(dir_ + "/" + summary_file, summary.dump(2) + '\n');
}

double TriaxialRun::astm_correction() const {
  // ASTM D4767: the membrane as a compression shell, Delta sigma_1 = 4 E_m t_m eps / D, D the
  // membrane's diameter as mounted, eps its shortening since.
  const fem::MaterialParameters &mat = membrane_->membrane().parameters().material;
  const double D = 2.0 * membrane_->membrane().parameters().mesh.radius;
  return 4.0 * mat.youngs_modulus * mat.thickness * membrane_->membrane_axial_strain() / D;
}

void TriaxialRun::print_timing() const {
  const dem::PhaseTimes &t = sys_->phase_times();
  const double n = static_cast<double>(sys_->particles().size()),
               steps = static_cast<double>(sys_->steps_done());
  if (prm_.loading.program->stage() == Stage::shear)
    std::printf(
        "peak stress ratio %.3f at %.2f%% axial strain (past the %.2f%% start-up ramp; shear started at "
        "ratio %.4f)\n",
        peak_ratio_, 100.0 * strain_at_peak_, 100.0 * prm_.loading.ramp_strain, shear_start_ratio_);
  const double membrane_s = membrane_ ? membrane_->membrane_seconds() : 0.0;
  const double coupling_s = membrane_ ? membrane_->coupling_seconds() + t.external : 0.0;
  std::printf(
      "timing (s): setup %.2f, preparation %.2f, consolidation %.2f, shear %.2f (of which history output "
      "%.2f); stepping: neighbour search %.2f, forces %.2f, integration %.2f, images %.2f, membrane %.2f, "
      "coupling %.2f "
      "(contacts %.2f, exchanges %.2f); %.0f steps, %.3g particle-steps/s\n",
      t_setup_, t_preparation_, t_consolidation_, t_shear_, t_output_, t.search, t.forces - t.external,
      t.integration, t.images, membrane_s, coupling_s, t.external, coupling_s - t.external, steps,
      n * steps / t.total());
  if (membrane_)
    std::printf(
        "the membrane's own axial stress %.1f Pa at its shortening of %.2f%% (ASTM D4767's correction "
        "4 E t eps / D: %.1f Pa)\n",
        membrane_->membrane_axial_stress(), 100.0 * membrane_->membrane_axial_strain(), astm_correction());
  if (membrane_)
    std::printf(
        "membrane and coupling: %.1f%% of the run's time (%lu exchanges every %u DEM steps, the membrane "
        "contacts evaluated every %u; %lu re-solved with their fastest nodes held at Coupling/Membrane speed "
        "limit)\n",
        100.0 * (membrane_s + coupling_s) / (t_setup_ + t_preparation_ + t_consolidation_ + t_shear_),
        membrane_->exchanges(), membrane_->interval(), membrane_->contacts().hold_steps(),
        membrane_->held_exchanges());
}

void TriaxialRun::run() {
  catch_interrupts(); // from here on a signal leaves the state reached (interrupt.h)
  try {
    prepare();
    consolidate();
    load();
  } catch (const RunInterrupted &) {
    interrupted_ = true;
    progress_.end_stage();
    std::printf("interrupted by signal %d after %llu steps: writing the state reached\n", interrupt_signal(),
                static_cast<unsigned long long>(sys_->steps_done()));
  }
  results_.write_table();
  write_final_packing();
  write_summary();
  print_timing();
  if (prm_.output.plots)
    make_plots(dir_);
}

} // namespace app
