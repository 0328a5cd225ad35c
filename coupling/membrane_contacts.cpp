#include "membrane_contacts.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numeric>

namespace coupling {

using dealii::Point;
using dealii::Tensor;

namespace {
Point<3> point(const common::Vec3 &x) { return Point<3>(x[0], x[1], x[2]); }
common::Vec3 vec(const Tensor<1, 3> &t) { return common::Vec3(t[0], t[1], t[2]); }
} // namespace

MembraneContacts::MembraneContacts(const fem::Membrane &membrane, const fem::SurfaceQueries &surface, int material,
                                   double skin)
    : membrane_(membrane), surface_(surface), material_(material), skin_(skin) {
  impulse_.reinit(membrane_.n_dofs());
  held_forces_.reinit(membrane_.n_dofs());
  corners_.resize(membrane_.triangulation().n_vertices());
  neighbour_.resize(membrane_.n_cells());
  vertex_.resize(membrane_.n_cells());
  for (const auto &cell : membrane_.triangulation().active_cell_iterators()) {
    const unsigned int c = cell->active_cell_index();
    for (unsigned int v = 0; v < 4; ++v) {
      corners_[cell->vertex_index(v)].emplace_back(c, v);
      vertex_[c][v] = cell->vertex_index(v);
    }
    for (unsigned int f = 0; f < 4; ++f)
      neighbour_[c][f] = cell->at_boundary(f) ? no_cell : cell->neighbor(f)->active_cell_index();
  }
  cell_size_.resize(membrane_.n_cells());
  for (unsigned int c = 0; c < membrane_.n_cells(); ++c)
    cell_size_[c] = {surface_.position(c, Point<2>(1, 0.5)).distance(surface_.position(c, Point<2>(0, 0.5))),
                     surface_.position(c, Point<2>(0.5, 1)).distance(surface_.position(c, Point<2>(0.5, 0)))};
  vertex_kink_tan_.resize(corners_.size());
  corner_normal_.resize(membrane_.n_cells());
  measure_kinks();
}

void MembraneContacts::measure_kinks(int threads) {
  // Corner v of a quad sits at xi = (v % 2, v / 2).  A vertex's kink: the largest angle between
  // the normals there of the cells meeting at it (the creases of its edges end there).  Each
  // cell's corner normals once (4 evaluations a cell, not 2 per pair of cells at a vertex).
  // Cell by cell, then vertex by vertex, on `threads` (each writes its own entries).  For unit
  // normals a, b at an angle alpha, tan(alpha / 2) = sin(alpha) / (1 + cos(alpha)) =
  // |a x b| / (1 + a . b), increasing in alpha on [0, pi): the largest of the pairs' is the
  // vertex's, with one division a pair (with atan2 and tan the pass took 34.6 us an exchange of
  // the physical specimen's shear on 2 threads, now 29 us; the same history.csv).
  const int n_cells = static_cast<int>(corner_normal_.size()), n_vertices = static_cast<int>(corners_.size());
#pragma omp parallel num_threads(threads)
  {
#pragma omp for schedule(static)
    for (int c = 0; c < n_cells; ++c)
      for (unsigned int v = 0; v < 4; ++v)
        corner_normal_[c][v] = surface_.evaluate(static_cast<unsigned int>(c), Point<2>(v % 2, v / 2)).normal;
#pragma omp for schedule(static)
    for (int vertex = 0; vertex < n_vertices; ++vertex) {
      const auto &at = corners_[vertex];
      double kink = 0.0;
      for (std::size_t i = 0; i < at.size(); ++i)
        for (std::size_t j = i + 1; j < at.size(); ++j) {
          const Tensor<1, 3> &a = corner_normal_[at[i].first][at[i].second],
                             &b = corner_normal_[at[j].first][at[j].second];
          kink = std::max(kink, cross_product_3d(a, b).norm() / (1.0 + a * b));
        }
      vertex_kink_tan_[vertex] = kink;
    }
  }
}

MembraneContacts::Touch &MembraneContacts::touch(std::int64_t id) {
  if (static_cast<std::size_t>(id) >= touch_.size()) {
    touch_.resize(static_cast<std::size_t>(id) + 1);
    histories_.resize(touch_.size(), common::Vec3::Zero());
  }
  return touch_[static_cast<std::size_t>(id)];
}

void MembraneContacts::on_rebuild(const dem::RebuildMap &map) {
  // A particle turned back into the wedge by R^m is seen where it was through the row of turn
  // k - m: the warm start follows it; its history (mesh frame) stays as it is.
  n_sectors_ = map.wedge.sectors();
  if (!map.turn_of_id.empty())
    for (std::size_t id = 0; id < touch_.size() && id < map.turn_of_id.size(); ++id)
      if (touch_[id].turn >= 0)
        touch_[id].turn = ((touch_[id].turn - map.turn_of_id[id]) % n_sectors_ + n_sectors_) % n_sectors_;
  moved_since_build_ = interval_motion_;
  stale_ = true;
}

void MembraneContacts::surface_moved(double distance, int threads) {
  measure_kinks(threads);
  interval_motion_ = distance;
  moved_since_build_ += distance;
  travel_ += distance;
}

void MembraneContacts::build_candidates(const dem::ParticleView &view) {
  // A sphere can reach the surface before the next rebuild only if its gap is below the skin
  // now: the DEM rebuilds once particle and surface have together closed the skin.  Spheres
  // well inside the inner radius of the surface's boxes are skipped without a tree search.
  const dem::ParticleStore &p = view.particles;
  const double inner = surface_.inner_radius();
  rows_.clear();
  cells_.clear();
  cells_begin_.assign(1, 0);
  // The candidates in (particle id, row) order: a particle's rows side by side, its owner's (the
  // lowest row) first, so that each particle's rows are one range (a group, search()) and the
  // threads of search() take ranges of the per-candidate arrays.  (Taken in row order, a group's
  // candidates lay apart, and the two threads wrote into the same cache lines all the time.)
  std::vector<std::uint32_t> order(p.n_rows());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t a, std::uint32_t b) { return p.id[a] != p.id[b] ? p.id[a] < p.id[b] : a < b; });
  groups_.clear();
  group_id_.clear();
  for (const std::uint32_t row : order) {
    const double reach = p.r[row] + skin_;
    const common::Vec3 &x = p.x[row];
    if (std::hypot(x[0], x[1]) + reach < inner)
      continue;
    const std::vector<unsigned int> near = surface_.cells_near(point(x), reach);
    if (near.empty())
      continue;
    if (rows_.empty() || p.id[rows_.back()] != p.id[row]) {
      groups_.push_back(static_cast<std::uint32_t>(rows_.size()));
      group_id_.push_back(p.id[row]);
    }
    rows_.push_back(row);
    cells_.insert(cells_.end(), near.begin(), near.end());
    cells_begin_.push_back(static_cast<std::uint32_t>(cells_.size()));
  }
  groups_.push_back(static_cast<std::uint32_t>(rows_.size()));
  clearance_.assign(rows_.size(), Clearance{});
  planes_.assign(rows_.size(), fem::TangentPlane{});
  hits_.assign(rows_.size(), RowHit{}); // none points at a plane of the old candidates
  slot_xi_.resize(cells_.size());
  slot_step_.assign(cells_.size(), no_step);
  // Every id gets its record now: the contacts point at the histories, which must not move.
  for (std::uint32_t row = 0; row < p.n_rows(); ++row)
    touch(p.id[row]);
  // A contact ends in record_touch() when its particle's rows touch no more; one whose
  // particle is no candidate now ends here.
  std::vector<char> grouped(touch_.size(), 0);
  for (const std::int64_t id : group_id_)
    grouped[static_cast<std::size_t>(id)] = 1;
  for (std::size_t id = 0; id < touch_.size(); ++id)
    if (!grouped[id] && touch_[id].turn >= 0) {
      touch_[id].turn = -1;
      histories_[id].setZero();
    }
  stale_ = false;
}

MembraneContacts::RowHit MembraneContacts::nearest(const dem::ParticleView &view, std::uint32_t q, std::int64_t id,
                                                   int turn) {
  const std::uint32_t row = rows_[q];
  const Point<3> x = point(view.particles.x[row]);
  const unsigned int *begin = &cells_[cells_begin_[q]], *end = &cells_[cells_begin_[q + 1]];
  RowHit hit;
  hit.row = row;
  hit.point.distance = std::numeric_limits<double>::infinity();
  // The last step's cell first: inside it, away from the edges across which a nearer point can
  // lie (see the header), its closest point is the surface's, the sphere having moved by a
  // fraction of the cell.
  const Touch *last = static_cast<std::size_t>(id) < touch_.size() ? &touch_[static_cast<std::size_t>(id)] : nullptr;
  const bool warm = last && last->turn == turn && std::find(begin, end, last->cell) != end;
  if (warm) {
    const unsigned int cell = last->cell;
    fem::TangentPlane &plane = planes_[q];
    if (!surface_.plane_holds(plane, cell, last->xi))
      plane = surface_.tangent_plane(cell, last->xi);
    hit.point = surface_.follow(plane, x, last->xi);
    // The velocity from the plane too where the point lies within its reach (not where the step
    // fell back to a descent, which can end anywhere in the cell).
    hit.plane = surface_.plane_holds(plane, cell, hit.point.xi) ? &plane : nullptr;
    // Faces 0, 1: xi_0 = 0, 1; 2, 3: xi_1 = 0, 1; an edge's margin 2 d tan(alpha / 2), alpha
    // the larger kink of its two vertices; an edge on the mesh's boundary has nothing across
    // (the seam's other side is another row's).
    const Point<2> &at = hit.point.xi;
    const std::array<double, 2> &size = cell_size_[cell];
    const std::array<unsigned int, 4> &v = vertex_[cell];
    const double gap[4] = {at[0] * size[0], (1.0 - at[0]) * size[0], at[1] * size[1], (1.0 - at[1]) * size[1]};
    const unsigned int ends[4][2] = {{0, 2}, {1, 3}, {0, 1}, {2, 3}};
    bool near = false;
    for (unsigned int f = 0; f < 4; ++f)
      near = near || (neighbour_[cell][f] != no_cell &&
                      gap[f] <= 2.0 * hit.point.distance *
                                        std::max(vertex_kink_tan_[v[ends[f][0]]], vertex_kink_tan_[v[ends[f][1]]]) +
                                    1e-9);
    if (!near && !hit.point.on_edge)
      return hit;
  }
  // Every candidate cell (the warm one searched already), from the cell's nearest point of the
  // last step where there is one (the row near an edge for some steps: one evaluation a cell),
  // else from the sphere's chart.
  Point<3> chart;
  bool charted = false;
  for (const unsigned int *c = begin; c != end; ++c) {
    if (warm && *c == last->cell)
      continue;
    // A cell whose box lies as far as the nearest point found cannot hold a nearer one (the
    // contacts found are the same: a cell is taken only if strictly nearer).
    if (surface_.box_squared_distance(*c, x) >= hit.point.distance * hit.point.distance)
      continue;
    const std::size_t slot = static_cast<std::size_t>(c - cells_.data());
    fem::ClosestPoint cp;
    if (slot_step_[slot] + 1 == steps_)
      cp = surface_.follow(*c, x, slot_xi_[slot]);
    else {
      if (!charted)
        chart = surface_.chart_of(x), charted = true;
      cp = surface_.closest_point_in_cell(*c, x, surface_.guess_in_chart(*c, chart));
    }
    slot_xi_[slot] = cp.xi;
    slot_step_[slot] = steps_;
    if (cp.distance < hit.point.distance)
      hit.point = cp, hit.plane = nullptr;
  }
  return hit;
}

double MembraneContacts::overlap(const RowHit &hit, double radius) {
  // The centre inside (signed distance <= 0): r - |x - x_c|; beyond the surface: r + |x - x_c|.
  return hit.point.signed_distance <= 0.0 ? radius - hit.point.distance : radius + hit.point.distance;
}

common::Vec3 MembraneContacts::inward_normal(const RowHit &hit, const common::Vec3 &x) {
  // From the closest point to the centre: the surface's normal where the point lies inside a
  // cell, the direction to the edge or vertex where the sphere touches a kink (continuous as
  // the sphere rolls over it); the inward surface normal for a centre beyond the surface.
  if (hit.point.signed_distance > 0.0 || !(hit.point.distance > 0.0))
    return -vec(hit.point.normal);
  return (x - vec(hit.point.point)) / hit.point.distance;
}

void MembraneContacts::begin_evaluation(const dem::ParticleView &view) {
  if (stale_)
    build_candidates(view);
  dt_ = view.dt;
  ++steps_;
  hits_.resize(rows_.size());
  winner_.resize(groups_.size() - 1);
  contact_.resize(winner_.size());
  evaluation_.resize(winner_.size());
  spread_.resize(winner_.size());
  stiffness_.resize(winner_.size());
}

void MembraneContacts::search(const dem::ParticleView &view) {
  // Particle by particle (a group: its owner row and its image rows), the nearest
  // point of each candidate row and, where it touches, the contact's normal, overlap and
  // surface velocity; then of the particle's rows the nearest wins and its record is updated.
  // The groups are shared out among the pair phase's threads as each finishes its pairs
  // (dynamic: the searches even out the pairs' imbalance); a group writes its own rows'
  // entries, its particle's records (touch, history) and its own entries (winner, contact,
  // evaluation, spread) only, and reads the surface and the last step's contacts: the same
  // contacts at any thread count and any sharing.
  const dem::ParticleStore &p = view.particles;
  const std::size_t owned = p.size();
  const std::int64_t n_groups = static_cast<std::int64_t>(groups_.size()) - 1;
#pragma omp for schedule(dynamic, 64) nowait
  for (std::int64_t g = 0; g < n_groups; ++g) {
    // The particle's records (by id, so scattered) asked for a few groups ahead.
    if (g + 4 < n_groups) {
      __builtin_prefetch(&touch_[static_cast<std::size_t>(group_id_[g + 4])]);
      __builtin_prefetch(&histories_[static_cast<std::size_t>(group_id_[g + 4])]);
    }
    const std::int64_t id = group_id_[g];
    // The nearest of the particle's touching rows wins, ties to the lower row (the owner): the
    // same contact every time.
    std::uint32_t best = no_row;
    for (std::uint32_t q = groups_[g]; q < groups_[g + 1]; ++q) {
      const std::uint32_t row = rows_[q];
      Clearance &clear = clearance_[q];
      const double slack = clear.gap - (travel_ - clear.travel);
      if (slack > 0.0 && (p.x[row] - clear.x).squaredNorm() < slack * slack)
        continue;
      const int turn = row < owned ? 0 : view.image_turn[row - owned];
      RowHit &hit = hits_[q];
      hit = nearest(view, q, id, turn);
      hit.overlap = overlap(hit, p.r[row]);
      if (!(hit.overlap > 0.0)) {
        clear = {p.x[row], -hit.overlap, travel_ - interval_motion_}; // the surface moves all through the interval
        continue;
      }
      clear.gap = 0.0;
      if (best == no_row || hit.point.distance < hits_[best].point.distance)
        best = q;
      hit.normal = inward_normal(hit, p.x[row]);
      hit.velocity = vec(hit.plane ? surface_.velocity(*hit.plane, hit.point.xi)
                                   : surface_.velocity(hit.point.cell, hit.point.xi));
    }
    record_touch(view, id, best);
    winner_[static_cast<std::size_t>(g)] = best;
    if (best == no_row)
      continue;
    // The winner's contact, and its force with the run's law where the DEM lends it (on this
    // thread: the group's history is its particle's alone); how its reaction will spread.
    const RowHit &b = hits_[best];
    spread(b.point, spread_[static_cast<std::size_t>(g)]);
    spread_[static_cast<std::size_t>(g)].mass = p.m[b.row];
    dem::ExternalContact &c = contact_[static_cast<std::size_t>(g)];
    c.row = b.row;
    c.contact.normal = b.normal;
    c.contact.overlap = b.overlap;
    c.contact.velocity = b.velocity;
    c.contact.feature = static_cast<int>(b.point.cell);
    c.history = &histories_[static_cast<std::size_t>(id)];
    c.evaluated = nullptr;
    if (view.law) {
      view.law->evaluate(c, material_, evaluation_[static_cast<std::size_t>(g)]);
      c.evaluated = &evaluation_[static_cast<std::size_t>(g)];
    }
  }
}

void MembraneContacts::find_contacts(const dem::ParticleView &, std::vector<const dem::ExternalContact *> &contacts) {
  // In id order, the winners' contacts of search() are the step's contacts.
  contacts.clear();
  for (std::size_t g = 0; g < winner_.size(); ++g)
    if (winner_[g] != no_row)
      contacts.push_back(&contact_[g]);
}

void MembraneContacts::spread(const fem::ClosestPoint &point, Spread &out) const {
  out.cell = point.cell;
  out.nodes = surface_.shape_values(point.xi, out.N);
  out.band_share = 0.0;
  if (!band_weight_.empty())
    for (unsigned int b = 0; b < out.nodes; ++b)
      out.band_share += out.N[b] * band_weight_[membrane_.dof(out.cell, b, 0)];
  const Point<3> &at = point.point;
  const double rho = std::sqrt(at[0] * at[0] + at[1] * at[1]); // no overflow to guard against (std::hypot's cost)
  out.radial = Tensor<1, 3>({at[0] / rho, at[1] / rho, 0.0});
}

void MembraneContacts::record_touch(const dem::ParticleView &view, std::int64_t id, std::uint32_t best) {
  const dem::ParticleStore &p = view.particles;
  Touch &t = touch_[static_cast<std::size_t>(id)];
  if (best == no_row) {
    // A contact that ended forgets its tangential force and its place.
    if (t.turn >= 0) {
      t.turn = -1;
      histories_[static_cast<std::size_t>(id)].setZero();
    }
    return;
  }
  const RowHit &b = hits_[best];
  const int turn = b.row < p.size() ? 0 : view.image_turn[b.row - p.size()];
  // Seen through another row than at the last step (its nearest point crossed the seam
  // between two rebuilds): the tangential force, kept in the frame of the row it was seen
  // through, turns with the row, R^(k - k_last).  (Unturned, a circumferential force at one
  // plane is radial at the other, and the contact law projects it away: the wedge then lost
  // the friction of a sphere sliding over the seam that the full cylinder keeps.)
  if (t.turn >= 0 && t.turn != turn) {
    common::Vec3 &history = histories_[static_cast<std::size_t>(id)];
    history = view.wedge.rotation(turn - t.turn) * history;
    t.travel = view.wedge.rotation(turn - t.turn) * t.travel;
  }
  if (t.interval != taken_)
    t.travel.setZero(), t.time = 0.0, t.interval = taken_;
  t.travel += p.v[b.row] * view.window; // the velocity of the step for the window it stands for
  t.time += view.window;
  t.cell = b.point.cell;
  t.xi = b.point.xi;
  t.turn = turn;
}

void MembraneContacts::receive_reactions(const std::vector<const dem::ExternalContact *> &contacts,
                                         const std::vector<dem::ExternalReaction> &reactions) {
  // The reaction -F of each contact to the nodes, f_I += N_I(xi) (-F) dt; the stiffnesses of
  // this evaluation replace the last ones (the springs are made of the interval's last ones, in
  // take_loads).  The band's radial force with the same N: node I carries p int N_I dA of the
  // vacuum and, balanced, sum_c N_I(xi_c) F_c of the contacts, so a part of the membrane that
  // takes the share w_I of each node's area takes the share w_I of its contacts' loads.
  // (Counted by the cell a contact lies in, a band's reading carried the loads its edge rows'
  // contacts take for the cells beyond, or lacked those that contacts beyond take for it: with
  // about one contact a cell the tiny test specimen's middle band read -5.5% .. +8.0% of
  // sigma_3 over five packings.)
  add_held_impulse(); // the last evaluation's forces, for the steps they were held
  n_contacts_ = contacts.size();
  radial_force_ = 0.0, max_overlap_ = 0.0, sum_overlap_ = 0.0, max_stiffness_ = 0.0;
  band_radial_force_ = 0.0;
  min_damping_ratio2_ = std::numeric_limits<double>::infinity();
  const bool band = !band_weight_.empty();
  const bool held = hold_ > 1;
  if (held)
    held_forces_ = 0.0;
  for (std::size_t q = 0; q < contacts.size(); ++q) {
    assert(contacts[q] >= contact_.data() && contacts[q] < contact_.data() + contact_.size()); // find_contacts'
    const std::size_t g = static_cast<std::size_t>(contacts[q] - contact_.data());
    const Spread &s = spread_[g];
    const common::Vec3 &F = reactions[q].force;
    for (unsigned int b = 0; b < s.nodes; ++b)
      for (unsigned int i = 0; i < 3; ++i)
        impulse_[membrane_.dof(s.cell, b, i)] -= s.N[b] * F[i] * dt_;
    if (held)
      for (unsigned int b = 0; b < s.nodes; ++b)
        for (unsigned int i = 0; i < 3; ++i)
          held_forces_[membrane_.dof(s.cell, b, i)] -= s.N[b] * F[i];
    const double radial = -(F[0] * s.radial[0] + F[1] * s.radial[1]);
    radial_force_ += radial;
    if (band)
      band_radial_force_ += radial * s.band_share;
    max_overlap_ = std::max(max_overlap_, contacts[q]->contact.overlap);
    sum_overlap_ += contacts[q]->contact.overlap;
    stiffness_[g] = {reactions[q].normal_stiffness, reactions[q].tangential_stiffness, reactions[q].normal_damping};
    max_stiffness_ = std::max(max_stiffness_, reactions[q].normal_stiffness);
    const double gamma = reactions[q].normal_damping, k = reactions[q].normal_stiffness;
    if (k > 0.0)
      min_damping_ratio2_ = std::min(min_damping_ratio2_, gamma * gamma / (4.0 * k * s.mass));
  }
  elapsed_ += dt_;
}

void MembraneContacts::add_held_impulse() {
  if (held_steps_ == 0)
    return;
  impulse_.add(held_steps_ * dt_, held_forces_);
  elapsed_ += held_steps_ * dt_;
  held_steps_ = 0;
}

ContactLoads MembraneContacts::take_loads(double interval) {
  add_held_impulse(); // up to now; the rest of their hold counts for the next interval
  ContactLoads loads;
  loads.elapsed = elapsed_;
  loads.nodal_forces = impulse_;
  if (elapsed_ > 0.0)
    loads.nodal_forces /= elapsed_;
  // Relaxed where the membrane keeps the contact as it is (its overlap and its tangential
  // spring) while the particle goes on at its mean velocity v of the interval: at u_h(xi) now
  // plus v T.  A particle held still by its springs (anchor u_h) made a membrane that follows a
  // moving specimen lag, and the springs then carried a standing share (k_n + gamma_n / T) v_n T
  // of the normal force (in the tiny specimen's shear 2.3 N of the 86 N the contacts put on the
  // membrane, sigma_radial +3%; anchored on v_n T n, 0.01 N) and k_t v_t T of the tangential one:
  // the membrane, held back along the specimen's axial motion, added friction to the axial
  // stress (the tiny specimen's mean ratio over 1-3% strain 1.395 / 1.426 / 1.480 / 1.562 for
  // m = 1 / 2 / 4 / 16 with v_n only; 1.357 / 1.362 / 1.372 / 1.390 with v).
  const dealii::Vector<double> &u = membrane_.displacement();
  loads.springs.reserve(n_contacts_);
  // The membrane moves to its new state at the speed Delta / T over the next interval T, and
  // the viscous normal force -gamma_n v_n answers that speed: the interval's mean contact force
  // changes by -(k_n + gamma_n / T) Delta_n.  Without gamma_n / T the membrane's Newton sees
  // contacts softer than they are and, on short intervals, overshoots: for one node with the
  // geometry interpolated over the interval, its error goes as e_{n+2} = (1 - a/2 - b) e_{n+1} +
  // (b - a/2) e_n, a = k_n / K, b = gamma_n / (T K), K the Newton's spring: with K = k_n it
  // diverges with period 2 once gamma_n / T > k_n; with K = k_n + gamma_n / T it converges.
  // (Measured in the tiny specimen's shear, m = 2: two nodes flipped in turn at every exchange,
  // the speed limit clipped them and scaled the whole membrane's increment by ~0.3, and the
  // membrane stayed 3.6 N out of balance with its 84 N of contact loads: sigma_radial +7%.)
  //
  // The tangential spring also while the contact slides: a sliding contact's true tangent is 0
  // along the slip, but a membrane node held by a contact that then slides and sticks in turn
  // flips by (its load / the latex's stiffness) at each exchange (measured: a node +-5.5 um,
  // period 2, tangential); with k_t the membrane moves along the slip by what the spring lets
  // it, an under-relaxation that changes nothing at rest (the springs are relaxed where the
  // membrane is).
  for (std::size_t g = 0; g < winner_.size(); ++g) {
    if (winner_[g] == no_row)
      continue;
    const fem::ClosestPoint &at = hits_[winner_[g]].point;
    fem::PointSpring &s = loads.springs.emplace_back();
    s.cell = at.cell;
    s.xi = at.xi;
    const Stiffness &k = stiffness_[g];
    const double normal = k.normal + k.damping / interval;
    const Tensor<1, 3> &n = at.normal;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        s.stiffness[i][j] = (normal - k.tangential) * n[i] * n[j] + (i == j ? k.tangential : 0.0);
    const Spread &spread = spread_[g]; // the shape values at the point, made in the search
    s.anchor = Tensor<1, 3>();
    for (unsigned int b = 0; b < spread.nodes; ++b)
      for (unsigned int i = 0; i < 3; ++i)
        s.anchor[i] += spread.N[b] * u[membrane_.dof(s.cell, b, i)];
    const Touch &t = touch_[static_cast<std::size_t>(group_id_[g])];
    if (t.interval == taken_ && t.time > 0.0) {
      for (unsigned int i = 0; i < 3; ++i)
        s.anchor[i] += t.travel[i] * (interval / t.time);
    }
  }
  ++taken_;
  impulse_ = 0.0;
  elapsed_ = 0.0;
  return loads;
}

} // namespace coupling
