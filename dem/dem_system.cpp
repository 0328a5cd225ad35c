#include "dem_system.h"

#include "contact_forces.h"
#include "error.h"
#include "integrator.h"
#include "time_step.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dem {

namespace {
double normal_exponent(ContactModel m) {
  return m == ContactModel::hertz_mindlin ? HertzMindlinLaw::normal_exponent : LinearSpringDashpotLaw::normal_exponent;
}
bool needs_springs(ContactModel m) {
  return m == ContactModel::hertz_mindlin ? HertzMindlinLaw::needs_springs : LinearSpringDashpotLaw::needs_springs;
}
} // namespace

DemSystem::DemSystem(MaterialTable materials, DemSettings s) : materials_(std::move(materials)), settings_(s) {
  require(s.gravity.allFinite(), "gravity (m/s^2)", s.gravity.norm(), "finite");
  require(s.skin >= 0.0, "neighbour skin (m)", s.skin, ">= 0 (0 = automatic)");
  require(s.time_step_factor > 0.0 && s.time_step_factor <= 1.0, "time step factor", s.time_step_factor,
          "in (0, 1]");
  require(s.time_step >= 0.0, "time step (s)", s.time_step, ">= 0 (0 = automatic)");
  set_local_damping(s.local_damping);
  require(s.overlap_limit > 0.0, "overlap limit (fraction of the radius)", s.overlap_limit, "> 0");
  require(s.input_overlap_limit >= 0.0, "input overlap limit (fraction of the radius)", s.input_overlap_limit,
          ">= 0");
  require(s.threads >= 1, "threads", s.threads, ">= 1");
  require(materials_.size() > 0, "number of materials", materials_.size(), ">= 1");
}

void DemSystem::set_local_damping(double alpha) {
  require(alpha >= 0.0 && alpha < 1.0, "local damping alpha", alpha, "in [0, 1)");
  settings_.local_damping = alpha;
}

std::int64_t DemSystem::add_particle(const Vec3 &x, double radius, int material, const Vec3 &v, const Vec3 &w) {
  if (initialized_)
    throw std::logic_error("DemSystem::add_particle: particles are added before the first step");
  const std::string who = "particle " + std::to_string(next_id_) + ": ";
  require(radius > 0.0 && std::isfinite(radius), who + "radius (m)", radius, "> 0 and finite");
  require(x.allFinite(), who + "position (m)", x.norm(), "finite");
  require(v.allFinite() && w.allFinite(), who + "velocity and spin", v.norm() + w.norm(), "finite");
  require(material >= 0 && material < materials_.size(), who + "material id", material,
          "in [0, " + std::to_string(materials_.size() - 1) + "]");
  p_.add(x, radius, materials_[material].density, material, next_id_, v, w);
  rebuild_pending_ = true;
  return next_id_++;
}

std::size_t DemSystem::add_wall(const PlaneWall &wall) {
  require(wall.material() < materials_.size(), "wall material id", wall.material(),
          "in [0, " + std::to_string(materials_.size() - 1) + "]");
  walls_.push_back(wall);
  rebuild_pending_ = true;
  return walls_.size() - 1;
}

double DemSystem::critical_time_step() const {
  return settings_.contact_model == ContactModel::hertz_mindlin ? critical_step_hertz(p_, materials_)
                                                                : critical_step_linear(p_, materials_);
}

void DemSystem::initialize() {
  if (initialized_)
    return;
  pair_constants_ = PairConstantsTable(materials_, normal_exponent(settings_.contact_model),
                                       needs_springs(settings_.contact_model));
  skin_ = settings_.skin > 0.0 ? settings_.skin : 0.2 * p_.max_radius();
  const double critical = critical_time_step();
  if (settings_.time_step > 0.0) {
    if (settings_.time_step > critical && !settings_.force_time_step) {
      std::ostringstream s;
      s.precision(6);
      s << "time step = " << settings_.time_step << " s is above the critical step " << critical << " s ("
        << (settings_.contact_model == ContactModel::hertz_mindlin ? "Rayleigh time" : "2 sqrt(m/k)")
        << "): choose a step <= " << critical << " s, leave it 0 for the automatic "
        << settings_.time_step_factor * critical << " s, or force it explicitly";
      throw InputError(s.str());
    }
    dt_ = settings_.time_step;
  } else {
    require(std::isfinite(critical), "critical time step (s) (are there particles and springs?)", critical,
            "finite");
    dt_ = settings_.time_step_factor * critical;
  }
  rebuild();
  check_input_packing();
  compute_forces();
  initialized_ = true;
}

void DemSystem::check_input_packing() const {
  auto fail = [&](const std::string &what, double rel) {
    require(rel <= settings_.input_overlap_limit, "input packing: overlap of " + what + " / smaller radius", rel,
            "<= " + std::to_string(settings_.input_overlap_limit) + " (input overlap limit)");
  };
  for (std::size_t i = 0; i < p_.size(); ++i)
    for (std::uint32_t k = list_.offsets[i]; k < list_.offsets[i + 1]; ++k) {
      const std::uint32_t j = list_.neighbours[k];
      const double overlap = p_.r[i] + p_.r[j] - (p_.x[i] - p_.x[j]).norm();
      if (overlap > 0.0)
        fail("particles " + std::to_string(p_.id[i]) + " and " + std::to_string(p_.id[j]),
             overlap / std::min(p_.r[i], p_.r[j]));
    }
  for (std::size_t wi = 0; wi < walls_.size(); ++wi)
    for (std::uint32_t i : walls_[wi].candidates) {
      const double overlap = p_.r[i] - (p_.x[i] - walls_[wi].point()).dot(walls_[wi].normal());
      if (overlap > 0.0)
        fail("particle " + std::to_string(p_.id[i]) + " and wall " + std::to_string(wi), overlap / p_.r[i]);
    }
}

void DemSystem::rebuild() {
  const std::size_t n = p_.size();
  const bool first = rebuilds_ == 0;
  grid_.setup(p_.x, 2.0 * p_.max_radius() + skin_, 2 * n + 64);
  const std::vector<std::uint32_t> perm = grid_.sort(p_.x);
  p_.reorder(perm);
  new_index_.resize(n);
  for (std::size_t k = 0; k < n; ++k)
    new_index_[perm[k]] = static_cast<std::uint32_t>(k);
  list_.build(grid_, p_.x, p_.r, skin_, first ? std::vector<std::uint32_t>() : new_index_);

  // Wall candidates: particles whose gap to the plane is below the skin; histories follow
  // their particles through the re-ordering.
  std::vector<Vec3> carried(n, Vec3::Zero());
  for (PlaneWall &w : walls_) {
    for (std::size_t q = 0; q < w.candidates.size(); ++q)
      carried[new_index_[w.candidates[q]]] = w.history[q];
    std::vector<std::uint32_t> cand;
    std::vector<Vec3> hist;
    for (std::size_t i = 0; i < n; ++i)
      if ((p_.x[i] - w.point()).dot(w.normal()) - p_.r[i] < skin_) {
        cand.push_back(static_cast<std::uint32_t>(i));
        hist.push_back(carried[i]);
        carried[i].setZero();
      }
    for (std::uint32_t i : w.candidates) // clear what was not picked up again
      carried[new_index_[i]].setZero();
    w.candidates.swap(cand);
    w.history.swap(hist);
    w.mark_built();
  }
  x_ref_ = p_.x;
  rebuild_pending_ = false;
  ++rebuilds_;
}

void DemSystem::compute_forces() {
  if (settings_.contact_model == ContactModel::hertz_mindlin)
    compute_forces_with<HertzMindlinLaw>();
  else
    compute_forces_with<LinearSpringDashpotLaw>();
}

template <class Law> void DemSystem::compute_forces_with() {
  if (settings_.track_energy) {
    EnergyTally tally;
    compute_forces_impl<Law>(tally);
    energy_.elastic_normal = tally.elastic_normal;
    energy_.elastic_tangential = tally.elastic_tangential;
    energy_.damping_dissipated += tally.damping_dissipated;
    energy_.friction_dissipated += tally.friction_dissipated;
    energy_.wall_work += tally.wall_work;
  } else {
    NoEnergyTally tally;
    compute_forces_impl<Law>(tally);
  }
}

template <class Law, class Tally> void DemSystem::compute_forces_impl(Tally &tally) {
  const std::size_t n = p_.size();
  const int threads = settings_.threads;
  const Vec3 g = settings_.gravity;
  for (std::size_t i = 0; i < n; ++i) {
    p_.f[i] = p_.m[i] * g;
    p_.t[i].setZero();
  }
  OverlapWatch watch;
  if (threads == 1) {
    pair_forces<Law>(p_, pair_constants_, list_, 0, n, dt_, p_.f.data(), p_.t.data(), tally, watch);
  } else {
    // Each thread takes a contiguous block of particles with about the same number of pairs
    // and adds into its own buffers (thread 0 into the particle arrays); the buffers are then
    // summed in thread order, so the result depends on the thread count only.
    thread_f_.resize(threads);
    thread_t_.resize(threads);
    std::vector<Tally> tallies(threads);
    std::vector<OverlapWatch> watches(threads);
    std::vector<std::size_t> bounds(threads + 1, n);
    bounds[0] = 0;
    const double pairs = static_cast<double>(list_.n_pairs());
    for (int k = 1; k < threads; ++k)
      bounds[k] = static_cast<std::size_t>(
          std::lower_bound(list_.offsets.begin(), list_.offsets.end() - 1,
                           static_cast<std::uint32_t>(pairs * k / threads)) -
          list_.offsets.begin());
#pragma omp parallel num_threads(threads)
    {
      const int k = omp_get_thread_num();
      Vec3 *F = p_.f.data(), *T = p_.t.data();
      if (k > 0) {
        thread_f_[k].assign(n, Vec3::Zero());
        thread_t_[k].assign(n, Vec3::Zero());
        F = thread_f_[k].data();
        T = thread_t_[k].data();
      }
      pair_forces<Law>(p_, pair_constants_, list_, bounds[k], bounds[k + 1], dt_, F, T, tallies[k], watches[k]);
#pragma omp barrier
#pragma omp for schedule(static)
      for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i)
        for (int q = 1; q < threads; ++q) {
          p_.f[i] += thread_f_[q][i];
          p_.t[i] += thread_t_[q][i];
        }
    }
    for (int k = 0; k < threads; ++k) {
      tally += tallies[k];
      if (watches[k].worst > watch.worst)
        watch = watches[k];
    }
  }
  for (std::size_t wi = 0; wi < walls_.size(); ++wi)
    wall_forces<Law>(p_, pair_constants_, walls_[wi], wi, dt_, tally, watch);
  if (settings_.local_damping > 0.0)
    apply_local_damping();

  if (watch.worst > settings_.overlap_limit) {
    std::ostringstream s;
    s.precision(4);
    s << "numerical instability at step " << steps_ << " (t = " << time_ << " s): the overlap of particle "
      << p_.id[watch.i] << " with " << (watch.wall ? "wall " : "particle ")
      << (watch.wall ? static_cast<std::int64_t>(watch.j) : p_.id[watch.j]) << " is " << 100.0 * watch.worst
      << "% of the radius, above the limit of " << 100.0 * settings_.overlap_limit
      << "%; reduce the time step (now " << dt_ << " s) or the loading rate";
    throw NumericalInstability(s.str());
  }
}

void DemSystem::apply_local_damping() {
  // Cundall's local non-viscous damping: each component of the force (torque) loses
  // alpha |F_k| in the direction opposing the velocity (spin) component.  Its power is
  // alpha |F_k| |v_k| per component.
  const double a = settings_.local_damping;
  double dissipated = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i)
    for (int d = 0; d < 3; ++d) {
      const double df = a * std::abs(p_.f[i][d]), dt = a * std::abs(p_.t[i][d]);
      const double v = p_.v[i][d], w = p_.w[i][d];
      p_.f[i][d] -= v > 0.0 ? df : (v < 0.0 ? -df : 0.0);
      p_.t[i][d] -= w > 0.0 ? dt : (w < 0.0 ? -dt : 0.0);
      dissipated += df * std::abs(v) + dt * std::abs(w);
    }
  energy_.local_damping_dissipated += dissipated * dt_;
}

void DemSystem::step() {
  if (!initialized_)
    initialize();
  PhaseClock clock;
  const int threads = settings_.threads;
  kick(p_, 0.5 * dt_, threads);
  const DriftResult moved = drift(p_, dt_, x_ref_, threads);
  double wall_moved = 0.0;
  for (PlaneWall &w : walls_) {
    w.advance(dt_);
    wall_moved = std::max(wall_moved, w.displacement_since_build());
  }
  clock.lap(times_.integration);
  if (!std::isfinite(moved.sum_d2)) {
    std::ostringstream s;
    s << "numerical instability at step " << steps_ << " (t = " << time_
      << " s): a particle position is no longer finite; reduce the time step (now " << dt_ << " s)";
    throw NumericalInstability(s.str());
  }
  // No pair or wall contact can appear unseen until two particles, or a particle and a wall,
  // have together closed the skin.
  const double d = std::sqrt(moved.max_d2);
  if (rebuild_pending_ || 2.0 * d > skin_ || d + wall_moved > skin_)
    rebuild();
  clock.lap(times_.search);
  compute_forces();
  clock.lap(times_.forces);
  kick(p_, 0.5 * dt_, threads);
  clock.lap(times_.integration);
  time_ += dt_;
  ++steps_;
}

void DemSystem::run(std::uint64_t steps) {
  for (std::uint64_t s = 0; s < steps; ++s)
    step();
}

EnergyBook DemSystem::energy() const {
  EnergyBook e = energy_;
  e.kinetic_translational = e.kinetic_rotational = e.gravity_potential = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    e.kinetic_translational += 0.5 * p_.m[i] * p_.v[i].squaredNorm();
    e.kinetic_rotational += 0.5 / p_.inv_inertia[i] * p_.w[i].squaredNorm();
    e.gravity_potential -= p_.m[i] * settings_.gravity.dot(p_.x[i]);
  }
  return e;
}

std::vector<std::pair<std::int64_t, std::int64_t>> DemSystem::contact_pairs() const {
  std::vector<std::pair<std::int64_t, std::int64_t>> out;
  for (std::size_t i = 0; i + 1 < list_.offsets.size(); ++i)
    for (std::uint32_t k = list_.offsets[i]; k < list_.offsets[i + 1]; ++k) {
      const std::uint32_t j = list_.neighbours[k];
      const double rs = p_.r[i] + p_.r[j];
      if ((p_.x[i] - p_.x[j]).squaredNorm() < rs * rs)
        out.emplace_back(std::min(p_.id[i], p_.id[j]), std::max(p_.id[i], p_.id[j]));
    }
  std::sort(out.begin(), out.end());
  return out;
}

std::size_t DemSystem::n_contacts() const { return contact_pairs().size(); }

std::size_t DemSystem::n_wall_contacts() const {
  std::size_t c = 0;
  for (const PlaneWall &w : walls_)
    for (std::uint32_t i : w.candidates)
      c += (p_.x[i] - w.point()).dot(w.normal()) < p_.r[i];
  return c;
}

} // namespace dem
