#include "membrane_boundary.h"

#include "explicit_staggered.h"
#include "stabilised_staggered.h"

#include "fem/membrane/fem_error.h"
#include "fem/geometry/wedge_surface_mesh.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace coupling {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The coupling's safety thresholds.
namespace limits {
// The support floor: a node carries its share of the vacuum p A_node within this fraction of
// the smallest particle radius, k* = p A_node / (0.1 r): unsupported, it moves by at most 0.1 r
// an exchange.
constexpr double floor_travel = 0.1;
// The membrane rests on the specimen once its contacts carry this share of the vacuum's load
// p A; below, it approaches it (the speed limit sets its motion, and the overlaps start at 0).
constexpr double resting_share = 0.5;
// The interval (DEM steps) while the membrane keeps its shape (a mould, or no vacuum yet) and
// none is set: nothing is exchanged, so only the cost of the exchanges counts.
constexpr unsigned int shape_kept_interval = 100;
// The automatic interval: the contact period over this many intervals, so that a contact's
// oscillation is sampled ~20 times a period.
constexpr double intervals_per_period = 20.0;
// The specimen outruns the speed limit: the contacts carry more than 1.25 p A_r at the limit
// 50 exchanges in a row.  At the default limit they carry at most 1.03 p A_r (the tiny
// specimen's whole run; the physical specimen's middle rows 1.02, its whole membrane 1.006 at
// 10% strain); a limit below the specimen's speed read 1.26 at 0.4% strain (sigma_radial
// 148 kPa for sigma_3 = 80 kPa at 0.02 m/s).
constexpr double outrun_load_ratio = 1.25;
constexpr unsigned int outrun_exchanges = 50;
// Too long an interval: the membrane moves by more than max_motion_fraction of the deepest
// overlap 5 exchanges in a row (a single one happens as it reaches the specimen), or once by 10
// times as much (an interval that long may see few exchanges in all).
constexpr unsigned int too_fast_exchanges = 5;
constexpr double too_fast_once_factor = 10.0;
// Nodes held at the speed limit: at most one free node in 10 (a local event: most of the
// membrane outrunning the limit is the membrane settling, scaled back whole; on Thornton's FCC
// array 34 of 36 nodes outran it at once, and held each on its own they left the lateral stress
// 37-500% off sigma_3), by springs 1e3 times the stiffest contact or support floor (the node
// within ~1e-3 of its free motion of the limit, a few nm, while the rest finds its balance).
constexpr std::size_t held_nodes_divisor = 10;
constexpr double held_node_stiffness_factor = 1e3;
// A growing oscillation of the exchanged loads: over blocks of 20 exchanges, the increments'
// rms grows by more than 2x 4 blocks in a row (16x over 80 exchanges: noise has a steady rms, a
// loading ramp's changes grow by far less), they alternate (lag-1 autocorrelation below -0.3;
// white noise's increments have -0.5), and the last block's rms exceeds 25% of the load.
constexpr std::size_t oscillation_block = 20;
constexpr double oscillation_growth = 2.0;
constexpr unsigned int oscillation_blocks = 4;
constexpr double oscillation_correlation = -0.3;
constexpr double oscillation_share = 0.25;
} // namespace limits
} // namespace

MembraneBoundary::MembraneBoundary(dem::DemSystem &sys, std::size_t bottom_platen, std::size_t top_platen,
                                   fem::MembraneParameters membrane, int material, const CouplingParameters &coupling)
    : sys_(sys), bottom_(bottom_platen), top_(top_platen), parameters_(coupling) {
  if (sys_.has_cylinder_wall())
    throw std::logic_error("MembraneBoundary: remove the cylinder wall (the mould) first");
  if (!(sys_.time_step() > 0.0))
    throw std::logic_error("MembraneBoundary: initialise the DemSystem first (its step and skin)");
  z_bottom0_ = sys_.wall(bottom_).point().z();
  z_top0_ = sys_.wall(top_).point().z();
  if (std::abs(z_bottom0_) > 1e-9 * (z_top0_ - z_bottom0_))
    throw std::logic_error("MembraneBoundary: the bottom platen must be at z = 0 (the membrane's reference)");
  // Mounted with an axial pre-stretch lambda_0: the stress-free sleeve is H / lambda_0 tall and
  // starts stretched uniformly to the platens, u_z = (lambda_0 - 1) Z.
  if (!(parameters_.axial_prestretch >= 1.0))
    throw std::logic_error("MembraneBoundary: the axial pre-stretch must be >= 1");
  const double lambda0 = parameters_.axial_prestretch;
  membrane.mesh.height = (z_top0_ - z_bottom0_) / lambda0;
  membrane.mesh.n_wedges = static_cast<unsigned int>(sys_.wedge().sectors());
  membrane_ = std::make_unique<fem::Membrane>(membrane);
  membrane_->set_threads(static_cast<unsigned int>(sys_.settings().threads));
  if (lambda0 > 1.0) {
    fem::MembraneLoads mounted;
    mounted.top_displacement = (z_top0_ - z_bottom0_) - membrane.mesh.height;
    membrane_->set_loads(mounted);
    dealii::Vector<double> &u = membrane_->displacement();
    const auto &X = membrane_->support_points();
    for (dealii::types::global_dof_index k = 2; k < u.size(); k += 3)
      u[k] = (lambda0 - 1.0) * X[k][2];
    membrane_->constraints().distribute(u);
  }
  z_top0_ = z_bottom0_ + membrane.mesh.height; // the reference of the top edge's displacement
  top_w_ = sys_.wall(top_).point().z() - z_top0_;
  surface_ = std::make_unique<fem::SurfaceQueries>(*membrane_);
  contacts_ = std::make_shared<MembraneContacts>(*membrane_, *surface_, material, sys_.skin());
  sys_.add_external_boundary(contacts_);
  sys_.invalidate_neighbours();
  if (parameters_.scheme == SchemeKind::stabilised)
    scheme_ = std::make_unique<StabilisedStaggered>(*membrane_, membrane.newton, parameters_.resolve_tolerance);
  else
    scheme_ = std::make_unique<ExplicitStaggered>(membrane.explicit_dynamics);
  // The cells measured (CouplingParameters::measured_height_fraction), at least the middle row.
  middle_.assign(membrane_->n_cells(), 0);
  std::vector<double> centre(membrane_->n_cells()); // the cells' reference centre heights (m)
  {
    const double H0 = membrane.mesh.height, h = H0 / membrane_->parameters().mesh.n_z();
    for (unsigned int c = 0; c < membrane_->n_cells(); ++c) {
      centre[c] = membrane_->geometry().evaluate(c, dealii::Point<2>(0.5, 0.5)).X[2];
      // (With an even number of rows the two middle ones lie h / 2 off mid-height: both, not
      // neither by round-off.)
      middle_[c] = std::abs(centre[c] - 0.5 * H0) <= std::max(0.5 * parameters_.measured_height_fraction * H0,
                                                              0.5 * h * (1.0 + 1e-9))
                       ? 1
                       : 0;
    }
  }
  if (std::find(middle_.begin(), middle_.end(), 1) == middle_.end())
    throw std::logic_error("MembraneBoundary: no membrane cell in the measured band");
  // Each node's share of its area in the measured cells: sum over the marked cells around it of
  // int_c N_I dA over the sum over all of them.  A sleeve cell's Jacobian is constant (R dphi
  // dz on the cylinder), so int_c N_I dA = |dX_0 x dX_1| int_unit N_b dxi, the latter by 3 x 3
  // Gauss points (exact for the degree-2 basis).
  {
    const double g[3] = {0.5 - std::sqrt(0.15), 0.5, 0.5 + std::sqrt(0.15)}, gw[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};
    double unit[9] = {0.0}, N[9];
    unsigned int nb = 0;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j) {
        nb = surface_->shape_values(dealii::Point<2>(g[i], g[j]), N);
        for (unsigned int b = 0; b < nb; ++b)
          unit[b] += gw[i] * gw[j] * N[b];
      }
    std::vector<double> marked(membrane_->n_dofs(), 0.0), all(membrane_->n_dofs(), 0.0);
    for (unsigned int c = 0; c < membrane_->n_cells(); ++c) {
      const fem::ReferencePoint r = membrane_->geometry().evaluate(c, dealii::Point<2>(0.5, 0.5));
      const double area = dealii::cross_product_3d(r.dX[0], r.dX[1]).norm();
      for (unsigned int b = 0; b < nb; ++b) {
        const auto dof = membrane_->dof(c, b, 0);
        all[dof] += area * unit[b];
        marked[dof] += middle_[c] ? area * unit[b] : 0.0;
      }
    }
    std::vector<double> weight(membrane_->n_dofs(), 0.0);
    for (std::size_t k = 0; k < all.size(); ++k)
      weight[k] = all[k] > 0.0 ? marked[k] / all[k] : 0.0;
    contacts_->set_band_weights(std::move(weight));
  }
  // The band's edges: the rows of the measured cells with the lowest and the highest centres.
  {
    double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
    for (unsigned int c = 0; c < membrane_->n_cells(); ++c)
      if (middle_[c])
        lowest = std::min(lowest, centre[c]), highest = std::max(highest, centre[c]);
    for (unsigned int c = 0; c < membrane_->n_cells(); ++c) {
      if (middle_[c] && centre[c] == lowest)
        band_bottom_cells_.push_back(c);
      if (middle_[c] && centre[c] == highest)
        band_top_cells_.push_back(c);
    }
  }
  m0_ = measure();
  m1_ = m0_;
  interval_ = parameters_.interval > 0 ? parameters_.interval : 1;
  const dem::ParticleStore &p = sys_.particles();
  r_min_ = *std::min_element(p.r.begin(), p.r.begin() + p.size());
  // The nodes that can move (x dof not constrained), each once.
  const fem::Membrane &m = *membrane_;
  std::vector<char> seen(m.n_dofs(), 0);
  for (unsigned int c = 0; c < m.n_cells(); ++c)
    for (unsigned int b = 0; b < m.nodes_per_cell(); ++b) {
      const auto dof = m.dof(c, b, 0);
      if (m.homogeneous_constraints().is_constrained(dof) || seen[dof])
        continue;
      seen[dof] = 1;
      nodes_.push_back({c, b, dof});
    }
}

void MembraneBoundary::add_support_floor(fem::MembraneLoads &loads) const {
  // A node whose contacts hold it with less than k* = p A_node / (0.1 r) (limits::floor_travel:
  // the stiffness that carries its share of the vacuum within a tenth of a particle radius) gets
  // a spring of the difference, relaxed where it is: a node no particle supports, or whose
  // contacts have just begun (a Hertz contact's stiffness 2 E* sqrt(r delta) vanishes with the
  // overlap), then moves
  // by at most 0.1 r per exchange instead of collapsing under the pressure (a membrane under
  // pressure without support has no equilibrium).  Consolidated, the contacts hold every node
  // far above k* (each ~1e5-1e6 N/m against k* ~ 3e4 N/m for 5 mm balls at 80 kPa): no floor,
  // no bias.  With CouplingParameters::support_every_node, k* on every node, also those the
  // contacts hold (a contact is one point spring on its cell's nodes, holding one combination).
  const fem::Membrane &m = *membrane_;
  const std::size_t n_contacts = loads.springs.size();
  std::vector<double> support(m.n_dofs(), 0.0);
  double N[9];
  for (std::size_t c = 0; c < n_contacts; ++c) {
    const fem::PointSpring &s = loads.springs[c];
    const double kn = s.stiffness[0][0] + s.stiffness[1][1] + s.stiffness[2][2]; // trace: k_n + 2 k_t
    const unsigned int nb = surface_->shape_values(s.xi, N);
    for (unsigned int b = 0; b < nb; ++b) {
      // A periodic image node's support belongs to its master node (dofs come in x, y, z).
      auto dof = m.dof(s.cell, b, 0);
      if (const auto *entries = m.homogeneous_constraints().get_constraint_entries(dof);
          entries != nullptr && !entries->empty())
        dof = entries->front().first - entries->front().first % 3;
      support[dof] += N[b] * kn;
    }
  }
  const auto &points = m.fe().base_element(0).get_unit_support_points();
  const double rho_t = m.parameters().material.density * m.parameters().material.thickness;
  const dealii::Vector<double> &u = m.displacement();
  const bool every = parameters_.support_every_node;
  for (const FreeNode &n : nodes_) {
    const double area = m.lumped_mass()[n.dof] / rho_t; // int N_I dA (m^2)
    const double needed = pressure_ * area / (limits::floor_travel * r_min_);
    if (!every && support[n.dof] >= needed)
      continue;
    fem::PointSpring s;
    s.cell = n.cell;
    s.xi = points[n.node];
    for (unsigned int i = 0; i < 3; ++i) {
      s.stiffness[i][i] = every ? needed : needed - support[n.dof];
      s.anchor[i] = u[m.dof(n.cell, n.node, i)];
    }
    loads.springs.push_back(s);
  }
}

double MembraneBoundary::height() const {
  const dem::PlaneWall &b = sys_.wall(bottom_), &t = sys_.wall(top_);
  return (t.point() - b.point()).dot(b.normal());
}

double MembraneBoundary::area() const { return now().whole; }

double MembraneBoundary::volume() const { return now().volume; }

triaxial::MeasuredBand MembraneBoundary::measured_band() const {
  // The band's edge heights (at the surface's present time): the mean over its edge rows of the
  // height of the cells' lowest (highest) edge midpoint; the edges stay level to a fraction of a
  // sphere (the membrane is dragged along the specimen evenly around).  Its volume is exact for
  // the band bounded by the horizontal rays from the axis to its deformed edges: the flux of
  // (x, y, 0) / 2 through such a ray surface is zero (the field lies in it), so the cells'
  // shares of the enclosed volume sum to it.  Found when asked (an output row), not at every
  // exchange.
  const dealii::Point<2> edges[4] = {{0.5, 0.0}, {0.5, 1.0}, {0.0, 0.5}, {1.0, 0.5}};
  const auto edge_height = [&](unsigned int c, bool lowest) {
    double z = lowest ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
    for (const dealii::Point<2> &xi : edges) {
      const double h = surface_->evaluate(c, xi).position[2];
      z = lowest ? std::min(z, h) : std::max(z, h);
    }
    return z;
  };
  triaxial::MeasuredBand b;
  b.z_low = b.z_high = 0.0;
  for (const unsigned int c : band_bottom_cells_)
    b.z_low += edge_height(c, true) / band_bottom_cells_.size();
  for (const unsigned int c : band_top_cells_)
    b.z_high += edge_height(c, false) / band_top_cells_.size();
  b.volume = now().band;
  return b;
}

MembraneBoundary::Measures MembraneBoundary::Measures::interpolate(const Measures &end, double s) const {
  const auto at = [s](double a, double b) { return a + s * (b - a); };
  Measures m;
  m.volume = at(volume, end.volume);
  m.whole = at(whole, end.whole);
  m.middle = at(middle, end.middle);
  m.band = at(band, end.band);
  return m;
}

MembraneBoundary::Measures MembraneBoundary::measure() {
  // The cells' shares on the DEM's threads (idle during the exchange), summed in cell order:
  // the same sums on any number of threads.
  const int n = static_cast<int>(membrane_->n_cells());
  cell_volume_.resize(n);
  cell_area_.resize(n);
#pragma omp parallel for num_threads(sys_.settings().threads) schedule(static)
  for (int c = 0; c < n; ++c)
    surface_->cell_measures(static_cast<unsigned int>(c), cell_volume_[c], cell_area_[c]);
  Measures m;
  for (int c = 0; c < n; ++c) {
    const double v = cell_volume_[c], a = cell_area_[c];
    m.volume += v;
    m.whole += a;
    if (middle_[c])
      m.middle += a, m.band += v;
  }
  return m;
}

double MembraneBoundary::radial_stress() const { return contacts_->band_radial_force() / now().middle; }

void MembraneBoundary::hold(double stress) {
  pressure_ = stress;
  fixed_ = false;
  steps_in_interval_ = interval_; // exchange before the next step
}

void MembraneBoundary::update() {
  if (!started_ || steps_in_interval_ >= interval_)
    exchange();
  ++steps_in_interval_;
  // The forces of the coming step are evaluated at its end.
  surface_->set_time(steps_in_interval_ * sys_.time_step());
}

double MembraneBoundary::contact_period() const {
  // 2 pi sqrt(m/k) of the lightest particle on the stiffest contact of the last evaluation.
  const double k = contacts_->max_stiffness();
  if (!(k > 0.0))
    return 0.0;
  double m = std::numeric_limits<double>::infinity();
  const dem::ParticleStore &p = sys_.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    m = std::min(m, p.m[i]);
  return 2.0 * M_PI * std::sqrt(m / k);
}

unsigned int MembraneBoundary::choose_interval(double period) const {
  if (parameters_.interval > 0)
    return parameters_.interval;
  if (!(period > 0.0))
    return interval_; // no contact yet: the interval unchanged
  // A twentieth of the contact period, capped by the scheme's stable interval.
  const double accurate = period / limits::intervals_per_period;
  const double stable = scheme_->stable_interval(*membrane_, contacts_->max_stiffness());
  const double steps = std::floor(std::min(accurate, stable) / sys_.time_step());
  return static_cast<unsigned int>(std::clamp(steps, 1.0, 1e6));
}

unsigned int MembraneBoundary::choose_hold(double period) const {
  if (parameters_.contact_hold > 0)
    return std::min(parameters_.contact_hold, interval_);
  if (!(period > 0.0))
    return 1;
  // A held force lags its contact by half the hold h: the damping ratio loses omega h dt / 4,
  // kept within automatic_hold_damping_share of the contacts' least damping ratio zeta.
  const double zeta = contacts_->min_damping_ratio();
  const double damped = 4.0 * automatic_hold_damping_share * zeta * period / (2.0 * M_PI);
  const double steps = std::floor(std::min(automatic_hold_fraction * period, damped) / sys_.time_step());
  return static_cast<unsigned int>(std::clamp(steps, 1.0, static_cast<double>(interval_)));
}

void MembraneBoundary::exchange() {
  const auto start = Clock::now();
  started_ = true;
  steps_in_interval_ = 0;
  ++exchanges_;
  if (fixed_ || pressure_ == 0.0 || contacts_->gathered_time() == 0.0) {
    keep_shape();
    coupling_seconds_ += seconds_since(start);
    return;
  }
  fem::MembraneLoads loads = gather_loads();
  double total = 0.0;
  for (const double f : loads.nodal_forces)
    total += f * f;
  u_previous_ = membrane_->displacement();
  const bool resting = contacts_->radial_force() >= limits::resting_share * pressure_ * area();
  const double limit = parameters_.approach_speed * interval_ * sys_.time_step();
  const auto solve = Clock::now();
  const double largest = solve_within_limit(loads, limit, resting);
  const double membrane_time = seconds_since(solve);
  membrane_seconds_ += membrane_time;
  const double radial_motion = scale_back(largest, limit);
  check_outrun(largest > limit);
  check_interval(move_surface(loads, radial_motion), resting);
  watch_oscillation(std::sqrt(total));
  close_interval();
  coupling_seconds_ += seconds_since(start) - membrane_time;
}

void MembraneBoundary::keep_shape() {
  // A mould, or no vacuum yet, or no contact loads gathered yet (the first step under the
  // vacuum): the loads are dropped and the membrane keeps its shape; it is first solved with
  // the loads of an interval.
  const double dt = sys_.time_step();
  contacts_->take_loads(dt);
  interval_ = fixed_ || pressure_ == 0.0
                  ? (parameters_.interval > 0 ? parameters_.interval : limits::shape_kept_interval)
                  : 1;
  const dealii::Vector<double> &u = membrane_->displacement();
  surface_->update(u, u, interval_ * dt);
  contacts_->surface_moved(0.0, sys_.settings().threads);
  m0_ = m1_;
}

fem::MembraneLoads MembraneBoundary::gather_loads() {
  const double period = contact_period();
  interval_ = choose_interval(period);
  contacts_->set_hold_steps(choose_hold(period));
  ContactLoads gathered = contacts_->take_loads(interval_ * sys_.time_step());
  fem::MembraneLoads loads;
  loads.pressure = pressure_;
  loads.bottom_displacement = sys_.wall(bottom_).point().z() - z_bottom0_;
  loads.top_displacement = sys_.wall(top_).point().z() - z_top0_;
  contact_forces_ = gathered.nodal_forces;
  loads.nodal_forces = std::move(gathered.nodal_forces);
  loads.springs = std::move(gathered.springs);
  add_support_floor(loads);
  return loads;
}

double MembraneBoundary::solve_within_limit(fem::MembraneLoads &loads, double limit, bool resting) {
  // The speed limit, on the radial motion (towards or away from the axis).  Resting on the
  // specimen, the nodes that would move faster are held radially at the limit and the membrane
  // re-solved around them: a node whose particles moved off (held only by the support floor,
  // up to 0.1 r an interval) must not slow the rest.  Scaling the whole increment back instead
  // makes the membrane lag its bulging specimen: the physical specimen's, at 4.2% axial strain,
  // at ~half speed for 80 exchanges, its contact forces 12% up and sigma_axial 161 instead of
  // 142 kPa for one output row, the run's reported peak.
  advance(loads);
  double largest = largest_radial_motion();
  if (resting && scheme_->repeatable() && largest > limit && hold_fast_nodes(loads, limit)) {
    membrane_->displacement() = u_previous_;
    advance(loads);
    ++held_exchanges_;
    largest = largest_radial_motion();
  }
  return largest;
}

double MembraneBoundary::scale_back(double largest, double limit) {
  // Whatever motion is still above the limit, and all of it while the membrane approaches, is
  // scaled back whole, so that the membrane moves along the path of its solution: scaling back
  // the radial parts alone leaves the others whole (on Thornton's FCC array 11.6 um of motion in
  // one interval of 13 steps, 1.2 um of it radial: a state far from any equilibrium).  The
  // platens' values are restored.
  if (largest > limit) {
    dealii::Vector<double> &u = membrane_->displacement();
    const double s = limit / largest;
    for (dealii::types::global_dof_index k = 0; k < u.size(); ++k)
      u[k] = u_previous_[k] + s * (u[k] - u_previous_[k]);
    membrane_->constraints().distribute(u); // the platen values and the periodic images exactly
  }
  return std::min(largest, limit);
}

void MembraneBoundary::check_outrun(bool scaled_back) {
  // A speed limit below the specimen's own speed: the membrane, scaled back, cannot follow the
  // bulging specimen, which presses into it; its contacts then carry more than the vacuum's
  // load p A_r, silently.
  const double carried = contacts_->radial_force() / (pressure_ * area());
  outrun_ = scaled_back && carried > limits::outrun_load_ratio ? outrun_ + 1 : 0;
  if (outrun_ >= limits::outrun_exchanges) {
    std::ostringstream s;
    s << "the membrane cannot follow the specimen at Coupling/Membrane speed limit = " << parameters_.approach_speed
      << " m/s: scaled back to it " << outrun_ << " exchanges in a row, the specimen pressing on it with " << carried
      << " times the vacuum's load (raise Coupling/Membrane speed limit)";
    fail(s.str());
  }
}

double MembraneBoundary::move_surface(const fem::MembraneLoads &loads, double radial_motion) {
  surface_->update(u_previous_, membrane_->displacement(), interval_ * sys_.time_step());
  // The motion the contacts must follow: towards or away from the particles (radial), and the
  // sealed edges' with the platens, which drag the membrane along the specimen.  Not the whole
  // motion: along its surface a wrinkled membrane (nearly without stiffness in its plane) may
  // slide fast under the contacts' friction without threatening them (the physical specimen's
  // moved 11.7 um in 12 DEM steps at 9% axial strain, its radial motion within the speed limit).
  const double motion = std::max(radial_motion, std::max(std::abs(loads.top_displacement - top_w_),
                                                         std::abs(loads.bottom_displacement - bottom_w_)));
  top_w_ = loads.top_displacement, bottom_w_ = loads.bottom_displacement;
  contacts_->surface_moved(surface_->max_point_motion(), sys_.settings().threads);
  return motion;
}

void MembraneBoundary::check_interval(double motion, bool resting) {
  // Too long an interval: the membrane moves too far for the contact forces to follow.  Only
  // once the membrane rests on the specimen: while it approaches, the speed limit sets its
  // motion and the first contacts' overlaps start from zero (the membrane mounted just touching
  // the FCC array moves 12 um at its first exchange against an overlap of 8e-10 m).
  const double overlap = contacts_->max_overlap();
  too_fast_ = resting && motion > parameters_.max_motion_fraction * overlap ? too_fast_ + 1 : 0;
  if (too_fast_ >= limits::too_fast_exchanges ||
      (resting && motion > limits::too_fast_once_factor * parameters_.max_motion_fraction * overlap)) {
    std::ostringstream s;
    s << "the coupling interval of " << interval_ << " DEM steps is too long: the membrane moved " << motion
      << " m in one interval, more than " << parameters_.max_motion_fraction << " of the largest contact overlap ("
      << overlap << " m; " << limits::too_fast_exchanges << " exchanges in a row, or once by "
      << limits::too_fast_once_factor << " times that); the contact forces cannot follow it "
      << "(shorten Coupling/Interval, or use 0 = automatic)";
    fail(s.str());
  }
}

void MembraneBoundary::close_interval() {
  // The measures at the new interval's ends: where the last one ended, and the solved state.
  m0_ = m1_;
  surface_->set_time(interval_ * sys_.time_step());
  m1_ = measure();
  surface_->set_time(0.0);
}

void MembraneBoundary::advance(const fem::MembraneLoads &loads) {
  try {
    solves_ += scheme_->advance(*membrane_, loads, interval_ * sys_.time_step()) ? 1 : 0;
  } catch (const fem::ConvergenceError &e) {
    fail(std::string("the membrane could not follow its loads (") + scheme_->name() + " scheme): " + e.what());
  } catch (const fem::MaterialBreakdown &e) {
    fail(std::string("the membrane collapsed (") + e.what() + ")");
  }
  for (const double x : membrane_->displacement())
    if (!std::isfinite(x))
      fail("the membrane's displacement is no longer finite");
}

double MembraneBoundary::radial_motion(dealii::types::global_dof_index k) const {
  // k: a node's x dof; its motion since the last exchange along the reference e_r there.
  const auto &X = membrane_->support_points();
  const dealii::Vector<double> &u = membrane_->displacement();
  const double rho = std::hypot(X[k][0], X[k][1]);
  return (X[k][0] * (u[k] - u_previous_[k]) + X[k][1] * (u[k + 1] - u_previous_[k + 1])) / rho;
}

double MembraneBoundary::largest_radial_motion() const {
  double largest = 0.0;
  for (dealii::types::global_dof_index k = 0; k + 2 < membrane_->n_dofs(); k += 3)
    largest = std::max(largest, std::abs(radial_motion(k)));
  return largest;
}

bool MembraneBoundary::hold_fast_nodes(fem::MembraneLoads &loads, double limit) const {
  // A radial spring k e_r e_r on each free node that moved by more than `limit` towards or
  // away from the axis, relaxed at its last position moved by the limit that way; k and how
  // many nodes: limits::held_node_stiffness_factor, held_nodes_divisor.
  const fem::Membrane &m = *membrane_;
  std::vector<std::pair<const FreeNode *, double>> fast; // the node and its radial motion (m)
  for (const FreeNode &n : nodes_)
    if (const double dr = radial_motion(n.dof); std::abs(dr) > limit)
      fast.emplace_back(&n, dr);
  if (fast.empty() || limits::held_nodes_divisor * fast.size() > nodes_.size())
    return false;
  const auto &points = m.fe().base_element(0).get_unit_support_points();
  const auto &X = m.support_points();
  const double rho_t = m.parameters().material.density * m.parameters().material.thickness;
  for (const auto &[n, dr] : fast) {
    const double floor = pressure_ * m.lumped_mass()[n->dof] / rho_t / (limits::floor_travel * r_min_);
    const double k = limits::held_node_stiffness_factor * std::max(contacts_->max_stiffness(), floor);
    const double rho = std::hypot(X[n->dof][0], X[n->dof][1]);
    const dealii::Tensor<1, 3> e({X[n->dof][0] / rho, X[n->dof][1] / rho, 0.0});
    fem::PointSpring s;
    s.cell = n->cell;
    s.xi = points[n->node];
    for (unsigned int i = 0; i < 3; ++i) {
      s.anchor[i] = u_previous_[n->dof + i] + std::copysign(limit, dr) * e[i];
      for (unsigned int j = 0; j < 3; ++j)
        s.stiffness[i][j] = k * e[i] * e[j];
    }
    loads.springs.push_back(s);
  }
  return true;
}

void MembraneBoundary::watch_oscillation(double total_load) {
  // A growing oscillation of the exchanged loads, told from their noise and from the start of a
  // loading (the limits::oscillation_* thresholds).
  constexpr std::size_t block = limits::oscillation_block;
  loads_history_.push_back(total_load);
  if (loads_history_.size() < block + 1)
    return;
  double sum2 = 0.0, lag = 0.0, mean = 0.0;
  for (std::size_t k = 1; k < loads_history_.size(); ++k) {
    const double d = loads_history_[k] - loads_history_[k - 1];
    sum2 += d * d;
    if (k > 1)
      lag += d * (loads_history_[k - 1] - loads_history_[k - 2]);
    mean += loads_history_[k] / block;
  }
  loads_history_.erase(loads_history_.begin(), loads_history_.end() - 1); // the next block starts here
  const double rms = std::sqrt(sum2 / block), correlation = sum2 > 0.0 ? lag / sum2 : 0.0;
  const bool grew = previous_rms_ > 0.0 && rms > limits::oscillation_growth * previous_rms_ &&
                    correlation < limits::oscillation_correlation;
  growth_ = grew ? growth_ + 1 : 0;
  previous_rms_ = rms;
  if (growth_ >= limits::oscillation_blocks && rms > limits::oscillation_share * mean) {
    std::ostringstream s;
    s << "the loads exchanged with the membrane oscillate with a growing amplitude (rms of their changes " << rms
      << " N, " << 100.0 * rms / mean << "% of the load, growing " << limits::oscillation_growth << "x "
      << growth_ << " blocks of " << block << " exchanges in a row; " << scheme_->name() << " scheme, interval " << interval_
      << " DEM steps): the coupling is unstable (shorten Coupling/Interval or use Coupling/Scheme = stabilised)";
    fail(s.str());
  }
}

void MembraneBoundary::fail(const std::string &what) const {
  std::ostringstream s;
  s << "numerical instability at step " << sys_.steps_done() << " (t = " << sys_.time() << " s): " << what;
  throw common::NumericalInstability(s.str());
}

} // namespace coupling
