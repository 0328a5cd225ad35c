#include "dem/system/dem_system.h"

#include "dem/contact/contact_forces.h"
#include "dem/contact/contact_models.h"
#include "dem/common_names.h"
#include "dem/particles/integrator.h"
#include "dem/system/time_step.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <type_traits>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dem {

namespace {
/// Re-selects the candidates of a wall after a rebuild: the particles i with gap(i) < skin,
/// their histories carried through the re-ordering (new_index) in the scratch `carried`.
template <class Gap>
void select_candidates(std::vector<std::uint32_t> &candidates, std::vector<Vec3> &history,
                       const std::vector<std::uint32_t> &new_index, std::vector<Vec3> &carried, double skin,
                       Gap gap) {
  for (std::size_t q = 0; q < candidates.size(); ++q)
    carried[new_index[candidates[q]]] = history[q];
  std::vector<std::uint32_t> cand;
  std::vector<Vec3> hist;
  for (std::size_t i = 0; i < carried.size(); ++i)
    if (gap(i) < skin) {
      cand.push_back(static_cast<std::uint32_t>(i));
      hist.push_back(carried[i]);
      carried[i].setZero();
    }
  for (std::uint32_t i : candidates) // clear what was not picked up again
    carried[new_index[i]].setZero();
  candidates.swap(cand);
  history.swap(hist);
}

double normal_exponent(ContactModel m) {
  return with_contact_law(m, false, [](auto law) { return decltype(law)::normal_exponent; });
}
bool needs_springs(ContactModel m) {
  return with_contact_law(m, false, [](auto law) { return decltype(law)::needs_springs; });
}
} // namespace

DemSystem::DemSystem(MaterialTable materials, DemSettings s)
    : materials_(std::move(materials)), settings_(s), wedge_(s.wedge_sectors) {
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

void DemSystem::set_pair_friction(int a, int b, double mu) {
  PairProperties p = materials_.pair(a, b);
  p.friction = mu;
  materials_.set_pair(a, b, p); // validates
  if (initialized_)
    pair_constants_.set_friction(a, b, mu);
}

void DemSystem::clear_tangential_histories() {
  std::fill(list_.history.begin(), list_.history.end(), Vec3::Zero());
  std::fill(list_.mirror_history.begin(), list_.mirror_history.end(), Vec3::Zero());
  for (PlaneWall &w : walls_)
    std::fill(w.history.begin(), w.history.end(), Vec3::Zero());
  if (cylinder_)
    std::fill(cylinder_->history.begin(), cylinder_->history.end(), Vec3::Zero());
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
  // Walls act on the owned particles only, not on their images: in a periodic wedge that is
  // exact only for a wall every turn R_z(k theta) maps onto itself, a plane z = const (a
  // platen), moving along z.  Any other plane would be seen by a particle but not by the
  // image of it across the periodic boundary, so the wedge would no longer equal the cylinder.
  if (wedge_.periodic()) {
    const Vec3 &nw = wall.normal(), &vw = wall.velocity();
    if (std::abs(std::abs(nw.z()) - 1.0) > 1e-12 || std::hypot(vw.x(), vw.y()) > 0.0) {
      std::ostringstream s;
      s << "plane wall " << walls_.size() << " with normal (" << nw.x() << ", " << nw.y() << ", " << nw.z()
        << ") and velocity (" << vw.x() << ", " << vw.y() << ", " << vw.z() << ") m/s in a periodic wedge of "
        << wedge_.sectors() << " sectors: only horizontal walls (normal along z) moving along z are allowed there, "
        << "as walls see the owned particles only, not their periodic images";
      throw InputError(s.str());
    }
  }
  walls_.push_back(wall);
  rebuild_pending_ = true;
  return walls_.size() - 1;
}

double DemSystem::critical_time_step() const {
  return with_contact_model(settings_.contact_model,
                            [&](auto model) { return decltype(model)::critical_step(p_, materials_); });
}

void DemSystem::initialize() {
  if (initialized_)
    return;
  pair_constants_ = PairConstantsTable(materials_, normal_exponent(settings_.contact_model),
                                       needs_springs(settings_.contact_model));
  rolling_ = false; // the rolling law only where it acts: it needs the spins and inertias
  for (int a = 0; a < pair_constants_.size(); ++a)
    for (int b = 0; b < pair_constants_.size(); ++b)
      rolling_ = rolling_ || pair_constants_(a, b).rolling_friction > 0.0;
  skin_ = settings_.skin > 0.0 ? settings_.skin : 0.2 * p_.max_radius();
  const double critical = critical_time_step();
  if (settings_.time_step > 0.0) {
    if (settings_.time_step > critical && !settings_.force_time_step) {
      std::ostringstream s;
      s.precision(6);
      s << "time step = " << settings_.time_step << " s is above the critical step " << critical << " s ("
        << with_contact_model(settings_.contact_model, [](auto model) { return decltype(model)::critical_step_name; })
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
  for (std::size_t q = 0; q < list_.mirror_first.size(); ++q) { // a particle and its half-turn image
    const std::uint32_t i = list_.mirror_first[q], j = list_.mirror_second[q];
    const double overlap = p_.r[i] + p_.r[j] - (p_.x[i] - p_.x[j]).norm();
    if (overlap > 0.0)
      fail("particle " + std::to_string(p_.id[i]) + " and its image across the axis", overlap / p_.r[i]);
  }
  for_each_surface([&](const auto &surface, std::size_t index) {
    for (std::uint32_t i : surface.candidates) {
      const double overlap = -surface.gap(p_.x[i], p_.r[i]);
      if (overlap > 0.0)
        fail("particle " + std::to_string(p_.id[i]) + " and " + surface_name(index), overlap / p_.r[i]);
    }
  });
}

void DemSystem::rebuild() {
  external_held_valid_ = false; // the held forces' rows are renumbered
  const bool periodic = wedge_.periodic();
  if (periodic) {
    carry_.save(list_, p_, images_, wedge_);
    images_.clear(p_);
    turn_into_wedge();
  }
  const std::size_t n = p_.size();
  const bool first = rebuilds_ == 0;
  grid_.setup(p_.x, 2.0 * p_.max_radius() + skin_, 2 * n + 64);
  const std::vector<std::uint32_t> perm = grid_.sort(p_.x);
  p_.reorder(perm);
  new_index_.resize(n);
  for (std::size_t k = 0; k < n; ++k)
    new_index_[perm[k]] = static_cast<std::uint32_t>(k);
  if (periodic) {
    // An image matters if it can come within r_i + r_j of an owned particle before the next
    // build: owned centres are in the wedge now and move < skin/2 until then, and so do images.
    const auto images_start = std::chrono::steady_clock::now();
    image_grid_ = grid_;
    images_.create(p_, wedge_, 2.0 * p_.max_radius() + skin_, image_grid_);
    move_to_images(times_.search, PhaseClock::since(images_start));
    const ImageRows rows{&image_grid_, static_cast<std::uint32_t>(n), images_.owner().data(),
                         images_.turn().data(), wedge_.sectors()};
    list_.build(grid_, p_.x, p_.r, skin_, std::vector<std::uint32_t>(), &rows);
    carry_.restore(list_, p_, images_, wedge_, turn_of_id_);
  } else {
    list_.build(grid_, p_.x, p_.r, skin_, first ? std::vector<std::uint32_t>() : new_index_);
  }

  // Surface candidates: particles whose gap to the surface is below the skin; histories follow
  // their particles through the re-ordering.
  std::vector<Vec3> carried(n, Vec3::Zero());
  for_each_surface([&](auto &surface, std::size_t) {
    select_candidates(surface.candidates, surface.history, new_index_, carried, skin_,
                      [&](std::size_t i) { return surface.gap(p_.x[i], p_.r[i]); });
    surface.mark_built();
  });
  partition_threads();
  const RebuildMap map{new_index_, turn_of_id_, p_, wedge_};
  for (const auto &b : externals_)
    b->on_rebuild(map);
  x_ref_ = p_.x;
  rebuild_pending_ = false;
  ++rebuilds_;
}

void DemSystem::turn_into_wedge() {
  // A particle that left through one boundary re-enters through the other: x, v and w turned
  // together (a rigid rotation of its state), and so are its wall contact histories; its
  // particle contacts are re-keyed by WedgeHistoryCarry with the turns recorded here.
  turn_of_id_.assign(static_cast<std::size_t>(next_id_), 0);
  std::vector<int> turn_of_row(p_.size(), 0);
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const int m = wedge_.turn_into(p_.x[i]);
    if (m == 0)
      continue;
    const Mat3 &R = wedge_.rotation(m);
    p_.x[i] = R * p_.x[i];
    p_.v[i] = R * p_.v[i];
    p_.w[i] = R * p_.w[i];
    p_.rotation[i] = R * p_.rotation[i];
    turn_of_row[i] = m;
    turn_of_id_[static_cast<std::size_t>(p_.id[i])] = m;
  }
  auto turn_histories = [&](const std::vector<std::uint32_t> &candidates, std::vector<Vec3> &history) {
    for (std::size_t q = 0; q < candidates.size(); ++q)
      history[q] = wedge_.rotation(turn_of_row[candidates[q]]) * history[q];
  };
  for_each_surface([&](auto &surface, std::size_t) { turn_histories(surface.candidates, surface.history); });
}

void DemSystem::set_cylinder_wall(const CylinderWall &wall, std::size_t bottom_wall, std::size_t top_wall) {
  const double last = static_cast<double>(walls_.size()) - 1.0;
  require(bottom_wall < walls_.size(), "cylinder wall: bottom platen wall index", static_cast<double>(bottom_wall),
          "in [0, " + std::to_string(last) + "]");
  require(top_wall < walls_.size() && top_wall != bottom_wall, "cylinder wall: top platen wall index",
          static_cast<double>(top_wall), "in [0, " + std::to_string(last) + "] and not the bottom one");
  require(wall.material() < materials_.size(), "cylinder wall material id", wall.material(),
          "in [0, " + std::to_string(materials_.size() - 1) + "]");
  cylinder_ = wall;
  cylinder_bottom_ = bottom_wall;
  cylinder_top_ = top_wall;
  rebuild_pending_ = true;
}

void DemSystem::remove_cylinder_wall() {
  if (!externals_.empty())
    throw std::logic_error("DemSystem::remove_cylinder_wall: the external boundaries' surface indices follow it");
  cylinder_.reset();
  rebuild_pending_ = true;
}

double DemSystem::specimen_height() const {
  const PlaneWall &b = walls_.at(cylinder_bottom_), &t = walls_.at(cylinder_top_);
  return (t.point() - b.point()).dot(b.normal());
}

void DemSystem::compute_forces() {
  // One dispatch per force evaluation: the kernels are compiled for each law, with no branch on
  // the model or on the rolling resistance per contact.
  with_contact_law(settings_.contact_model, rolling_,
                   [&](auto law) { compute_forces_with<decltype(law)>(); });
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
    energy_.rolling_dissipated += tally.rolling_dissipated;
  } else {
    NoEnergyTally tally;
    compute_forces_impl<Law>(tally);
  }
}

// The force evaluation, phase by phase: reset, pair forces with the external boundaries'
// searches (threaded), mirror pairs, built-in surfaces, external boundaries' contacts (or
// their held forces), fold images, local damping, overlap check.  Images take part
// in every contact phase before they are folded, so that a force on an image row, whoever
// computed it, reaches its owner turned back.
template <class Law, class Tally> void DemSystem::compute_forces_impl(Tally &tally) {
  OverlapWatch watch;
  ContactRecord *record = reset_forces();
  // The external boundaries are evaluated together: after the least number of steps any of
  // them may hold its forces, and at the first evaluation after a rebuild (external_boundary.h).
  const bool external = !externals_.empty();
  const bool evaluate = external && (!external_held_valid_ || external_since_ >= external_hold_);
  const double window = evaluate ? external_since_ * dt_ : dt_;
  // Timed only when there is an external boundary: no clock read per step without one.
  const RunExternalLaw<Law, Tally> law(p_, pair_constants_, window);
  const ParticleView view{p_, images_.owner().data(), images_.turn().data(), wedge_, dt_, window, &law};
  unsigned int hold = std::numeric_limits<unsigned int>::max();
  if (evaluate) {
    const auto begin_start = std::chrono::steady_clock::now();
    // Not held with rolling resistance: its couple is capped to stop a spin within one step
    // (contact_law.h), and held for more it would turn the spin back.
    for (const auto &b : externals_) {
      hold = rolling_ ? 1u : std::min(hold, std::max(1u, b->hold_steps()));
      b->begin_evaluation(view);
    }
    times_.external += PhaseClock::since(begin_start);
  }
  pair_phase<Law>(tally, watch, record, view, evaluate);
  const bool periodic = p_.n_rows() > p_.size();
  if (periodic)
    mirror_pair_forces<Law>(p_, pair_constants_, list_, dt_, tally, watch, record);
  for_each_surface([&](auto &surface, std::size_t index) {
    surface_forces<Law>(p_, pair_constants_, surface, index, dt_, tally, watch, record);
  });
  const auto external_start = external ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point();
  if (evaluate) {
    held_external_.clear();
    for (std::size_t k = 0; k < externals_.size(); ++k) {
      ExternalBoundary &b = *externals_[k];
      external_contacts_.clear();
      b.find_contacts(view, external_contacts_);
      const std::size_t index = n_builtin_surfaces() + k;
      external_forces(p_, external_contacts_, law, b.material(), index, external_reactions_, tally, watch, record);
      if (hold > 1)
        for (std::size_t q = 0; q < external_contacts_.size(); ++q) {
          const ExternalContact &c = *external_contacts_[q];
          // A body that holds its forces evaluates them in its search (the torques are kept).
          const ExternalEvaluation *e = c.evaluated;
          if (!e)
            throw std::logic_error("an external boundary holding its forces must evaluate its contacts in its search");
          HeldExternalForce &h = held_external_.emplace_back();
          h.row = c.row, h.index = index, h.contact = c.contact, h.force = e->reaction.force;
          h.torque = e->torque + e->couple;
          h.elastic_normal = e->energy.elastic_normal, h.elastic_tangential = e->energy.elastic_tangential;
        }
      b.receive_reactions(external_contacts_, external_reactions_);
    }
    external_hold_ = hold, external_since_ = 1, external_held_valid_ = true;
  } else if (external) {
    apply_held_external_forces(tally, watch, record);
    for (const auto &b : externals_)
      b->hold_step();
    ++external_since_;
  }
  if (external)
    times_.external += PhaseClock::since(external_start);
  if (periodic) {
    const auto images_start = std::chrono::steady_clock::now();
    images_.fold_forces(p_, wedge_);
    move_to_images(times_.forces, PhaseClock::since(images_start));
  }
  if (settings_.local_damping > 0.0)
    apply_local_damping();
  check_overlaps(watch);
}

template <class Tally>
void DemSystem::apply_held_external_forces(Tally &tally, OverlapWatch &watch, ContactRecord *record) {
  // As evaluated: the force and torque on the row, the overlap watched, the contact recorded,
  // its elastic energy (the state it was evaluated in; the window's dissipation and work were
  // booked then).
  for (const HeldExternalForce &h : held_external_) {
    p_.f[h.row] += h.force;
    p_.t[h.row] += h.torque;
    tally.normal(h.elastic_normal);
    tally.tangential(h.elastic_tangential);
    note_surface_contact(h.row, p_.r[h.row], h.contact, h.force, h.index, watch, record);
  }
}

ContactRecord *DemSystem::reset_forces() {
  const std::size_t n = p_.size(), rows = p_.n_rows();
  if (rows > n) {
    const auto images_start = std::chrono::steady_clock::now();
    images_.refresh(p_, wedge_);
    move_to_images(times_.forces, PhaseClock::since(images_start));
  }
  const Vec3 g = settings_.gravity;
  for (std::size_t i = 0; i < n; ++i) {
    p_.f[i] = p_.m[i] * g;
    p_.t[i].setZero();
  }
  for (std::size_t i = n; i < rows; ++i) { // images collect reactions only: gravity acts on owners
    p_.f[i].setZero();
    p_.t[i].setZero();
  }
  ContactRecord *record = record_contacts_ ? &record_ : nullptr;
  if (record)
    record->clear();
  return record;
}

void DemSystem::partition_threads() {
  // Each thread takes a contiguous block of particles with about the same number of pairs: the
  // blocks change with the list only, so they are cut at the rebuilds.
  const int threads = settings_.threads;
  const std::size_t n = p_.size();
  thread_bounds_.assign(threads + 1, n);
  thread_bounds_[0] = 0;
  const double pairs = static_cast<double>(list_.n_pairs());
  for (int k = 1; k < threads; ++k)
    thread_bounds_[k] = static_cast<std::size_t>(
        std::lower_bound(list_.offsets.begin(), list_.offsets.end() - 1,
                         static_cast<std::uint32_t>(pairs * k / threads)) -
        list_.offsets.begin());
}

void DemSystem::external_searches(const ParticleView &view, double &seconds) {
  if (externals_.empty())
    return;
  const auto start = std::chrono::steady_clock::now();
  for (const auto &b : externals_)
    b->search(view);
  seconds = PhaseClock::since(start);
}

template <class Law, class Tally>
void DemSystem::pair_phase(Tally &tally, OverlapWatch &watch, ContactRecord *record, const ParticleView &view,
                           bool search) {
  const std::size_t n = p_.size(), rows = p_.n_rows();
  const int threads = settings_.threads;
  // The external boundaries' searches run in this phase, after each thread's pairs (see
  // external_boundary.h); their time counts as `external`: the mean over the threads of each
  // one's time in them, the wall time they would take shared evenly.
  thread_search_seconds_.assign(threads, 0.0);
  if (threads == 1) {
    pair_forces<Law>(p_, pair_constants_, list_, 0, n, dt_, p_.f.data(), p_.t.data(), tally, watch, record);
    if (search)
      external_searches(view, thread_search_seconds_[0]);
    times_.external += thread_search_seconds_[0];
    return;
  }
  // Each thread adds into its own buffers (thread 0 into the particle arrays); the buffers are
  // then summed in thread order, so the result depends on the thread count only.  Buffers,
  // watches, records and tallies are members: nothing is allocated once their sizes settle.
  thread_f_.resize(threads);
  thread_t_.resize(threads);
  watches_.assign(threads, OverlapWatch());
  if (record)
    thread_records_.resize(threads);
  constexpr bool energy = std::is_same_v<Tally, EnergyTally>;
  if constexpr (energy)
    thread_energy_.assign(threads, EnergyTally());
#pragma omp parallel num_threads(threads)
  {
    const int k = omp_get_thread_num();
    Vec3 *F = p_.f.data(), *T = p_.t.data();
    if (k > 0) {
      thread_f_[k].assign(rows, Vec3::Zero());
      thread_t_[k].assign(rows, Vec3::Zero());
      F = thread_f_[k].data();
      T = thread_t_[k].data();
    }
    ContactRecord *own_record = nullptr;
    if (record) {
      own_record = &thread_records_[k];
      own_record->clear();
    }
    Tally none; // NoEnergyTally: empty
    Tally &own_tally = [&]() -> Tally & {
      if constexpr (energy)
        return thread_energy_[k];
      else
        return none;
    }();
    pair_forces<Law>(p_, pair_constants_, list_, thread_bounds_[k], thread_bounds_[k + 1], dt_, F, T, own_tally,
                     watches_[k], own_record);
    if (search)
      external_searches(view, thread_search_seconds_[k]);
#pragma omp barrier
#pragma omp for schedule(static)
    for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(rows); ++i)
      for (int q = 1; q < threads; ++q) {
        p_.f[i] += thread_f_[q][i];
        p_.t[i] += thread_t_[q][i];
      }
  }
  for (int k = 0; k < threads; ++k) {
    times_.external += thread_search_seconds_[k] / threads;
    if constexpr (energy)
      tally += thread_energy_[k];
    if (watches_[k].worst > watch.worst)
      watch = watches_[k];
    if (record) // in thread order: the record, like the forces, depends on the thread count only
      record->insert(record->end(), thread_records_[k].begin(), thread_records_[k].end());
  }
}

void DemSystem::check_overlaps(const OverlapWatch &watch) const {
  if (watch.worst <= settings_.overlap_limit)
    return;
  std::ostringstream s;
  s.precision(4);
  s << "numerical instability at step " << steps_ << " (t = " << time_ << " s): the overlap of particle "
    << p_.id[watch.i] << " with "
    << (watch.wall ? surface_name(watch.j) : "particle " + std::to_string(p_.id[watch.j])) << " is "
    << 100.0 * watch.worst << "% of the radius, above the limit of " << 100.0 * settings_.overlap_limit
    << "%; reduce the time step (now " << dt_ << " s) or the loading rate";
  throw NumericalInstability(s.str());
}

std::string DemSystem::surface_name(std::size_t index) const {
  if (index < walls_.size())
    return "wall " + std::to_string(index);
  if (cylinder_ && index == walls_.size())
    return "the cylinder wall (wall " + std::to_string(index) + ")";
  return "external boundary " + std::to_string(index - n_builtin_surfaces()) + " (surface " + std::to_string(index) +
         ")";
}

std::size_t DemSystem::add_external_boundary(std::shared_ptr<ExternalBoundary> boundary) {
  if (!boundary)
    throw std::logic_error("DemSystem::add_external_boundary: null boundary");
  require(boundary->material() >= 0 && boundary->material() < materials_.size(), "external boundary material id",
          boundary->material(), "in [0, " + std::to_string(materials_.size() - 1) + "]");
  externals_.push_back(std::move(boundary));
  rebuild_pending_ = true;
  return n_builtin_surfaces() + externals_.size() - 1;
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
  const DriftResult moved = drift(p_, dt_, x_ref_, threads, settings_.track_rotation);
  for (PlaneWall &w : walls_)
    w.advance(dt_);
  if (cylinder_)
    cylinder_->advance(dt_, wedge_.angle(), specimen_height());
  double wall_moved = 0.0;
  for_each_surface([&](const auto &surface, std::size_t) {
    wall_moved = std::max(wall_moved, surface.displacement_since_build());
  });
  for (const auto &b : externals_)
    wall_moved = std::max(wall_moved, b->displacement_since_build());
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
  for (const ContactKey &c : contact_keys())
    out.emplace_back(c.a, c.b);
  return out;
}

std::size_t DemSystem::n_contacts() const { return contact_keys().size(); }

std::vector<DemSystem::ContactKey> DemSystem::contact_keys() const {
  std::vector<ContactKey> out;
  const std::size_t first = p_.size();
  auto add = [&](std::uint32_t i, std::uint32_t j) {
    const double rs = p_.r[i] + p_.r[j];
    if ((p_.x[i] - p_.x[j]).squaredNorm() >= rs * rs)
      return;
    // Keys are those of the particles as they would be in the wedge: a turn of i by m_i and of
    // j by m_j changes the relative turn k by m_i - m_j.
    const int k = j < first ? 0 : images_.turn()[j - first];
    const std::uint32_t oj = j < first ? j : images_.owner()[j - first];
    const int mi = wedge_.turn_into(p_.x[i]), mj = wedge_.turn_into(p_.x[oj]);
    ContactKey key{p_.id[i], p_.id[j], wedge_.wrap_turn(k + mi - mj)};
    if (key.a > key.b || (key.a == key.b && 2 * key.k > wedge_.sectors()))
      key = {key.b, key.a, wedge_.wrap_turn(-key.k)};
    out.push_back(key);
  };
  for (std::size_t i = 0; i + 1 < list_.offsets.size(); ++i)
    for (std::uint32_t q = list_.offsets[i]; q < list_.offsets[i + 1]; ++q)
      add(static_cast<std::uint32_t>(i), list_.neighbours[q]);
  for (std::size_t q = 0; q < list_.mirror_first.size(); ++q)
    add(list_.mirror_first[q], list_.mirror_second[q]);
  std::sort(out.begin(), out.end());
  return out;
}

double DemSystem::coordination_number() const {
  if (p_.size() == 0)
    return 0.0;
  double contacts = 0.0;
  for (const ContactKey &c : contact_keys())
    contacts += c.a == c.b && 2 * c.k == wedge_.sectors() ? 0.5 : 1.0;
  return 2.0 * contacts / static_cast<double>(p_.size());
}

void DemSystem::set_record_contacts(bool on) {
  record_contacts_ = on;
  if (!on)
    record_.clear();
}

std::vector<Mat3> DemSystem::particle_stress_moments() const {
  if (!record_contacts_)
    throw std::logic_error("DemSystem::particle_stress_moments: call set_record_contacts(true) before the step");
  const std::size_t n = p_.size();
  std::vector<Mat3> moments(n, Mat3::Zero());
  // Both sides of a contact add arm n (x) f: i sees -arm_i n to the contact point and the force
  // f, j sees +arm_j n and -f.  An image's share is turned back into its owner's frame.
  // A surface contact may be on an image row too (an external boundary's).
  const auto add = [&](std::size_t row, const Mat3 &m) {
    if (row < n) {
      moments[row] += m;
    } else {
      const std::size_t g = row - n;
      const Mat3 &R = wedge_.rotation(images_.turn()[g]);
      moments[images_.owner()[g]] += R.transpose() * m * R;
    }
  };
  for (const RecordedContact &c : record_) {
    const Mat3 nf = c.normal * c.force.transpose();
    add(c.i, c.arm_i * nf);
    if (!c.wall)
      add(c.j, c.arm_j * nf);
  }
  return moments;
}

std::size_t DemSystem::n_wall_contacts() const {
  std::size_t c = 0;
  for_each_surface([&](const auto &surface, std::size_t) {
    for (std::uint32_t i : surface.candidates)
      c += surface.gap(p_.x[i], p_.r[i]) < 0.0;
  });
  return c;
}

} // namespace dem
