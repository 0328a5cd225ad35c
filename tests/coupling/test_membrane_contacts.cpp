// The sphere-membrane contact (coupling::MembraneContacts) on a deformed, curved membrane: one
// contact per sphere wherever it is, its overlap (hence its force) continuous across element
// edges, vertices and the periodic seam, and the reactions conserved on the way to the nodes.
#include "coupling/membrane_contacts.h"

#include "dem/periodic/periodic_wedge.h"
#include "fem/membrane/membrane.h"
#include "fem/geometry/surface_queries.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <cstdio>
#include <vector>

namespace {

using dealii::Point;
using dealii::Tensor;

constexpr double R = 0.05, H = 0.1, r = 2.5e-3, a = 0.2e-3; // m
constexpr double overlap0 = 20e-6;                       // m, a contact at sigma_3 ~ 80 kPa

/// A 90 degree wedge of 4 x 5 cells (edges at every 22.5 degrees and 20 mm), bulged by
/// u_r = a (1 + 0.3 cos 4 phi) sin(pi z / H): bilinear between the nodes, so the surface has
/// kinks at the edges where a sphere rolls over them.  The spheres follow the smooth bulge; the
/// FE surface departs from it by up to a pi^2 h^2 / (8 H^2) = 10 um between the nodes, half the
/// overlap of 20 um, so every sphere stays in contact.
fem::MembraneParameters wedge_parameters() {
  fem::MembraneParameters p;
  p.mesh.radius = R;
  p.mesh.height = H;
  p.mesh.n_wedges = 4;
  p.mesh.cells_around = 4;
  p.mesh.cells_along_height = 5;
  return p;
}

double bulge(double phi, double z) { return a * (1.0 + 0.3 * std::cos(4.0 * phi)) * std::sin(M_PI * z / H); }

void deform(fem::Membrane &m) {
  dealii::Vector<double> &u = m.displacement();
  const auto &X = m.support_points();
  for (dealii::types::global_dof_index k = 0; k < m.n_dofs(); k += 3) {
    const double phi = std::atan2(X[k][1], X[k][0]), ur = bulge(phi, X[k][2]);
    u[k] = ur * std::cos(phi);
    u[k + 1] = ur * std::sin(phi);
    u[k + 2] = 0.0;
  }
  m.constraints().distribute(u);
}

/// The bulged wedge membrane, its surface queries, its contacts (membrane material 1, skin
/// 1 mm) and the 90 degree wedge: the scene of every test here.
fem::Membrane &deformed(fem::Membrane &m) {
  deform(m);
  return m;
}
struct BulgedWedge {
  fem::Membrane m{wedge_parameters()};
  fem::SurfaceQueries q{deformed(m)};
  coupling::MembraneContacts mc{m, q, 1, 1e-3};
  const dem::PeriodicWedge wedge{4};
};

/// One sphere at the physical angle psi (may be < 0: across the seam) and height z, a distance
/// R + u_r(psi, z) - r + overlap0 from the axis; stored as the wedge stores it: the owner turned
/// into [0, theta], with the image that lies on the other side of the nearer periodic plane.
struct Scene {
  dem::ParticleStore particles;
  std::vector<std::uint32_t> owner;
  std::vector<int> turn;
  double owner_angle = 0.0; // phi of the owner row
};

Scene sphere_at(const dem::PeriodicWedge &wedge, double psi, double z) {
  const double theta = wedge.angle(), rho = R + bulge(psi, z) - r + overlap0;
  const double phi = psi < 0.0 ? psi + theta : psi;
  Scene s;
  s.owner_angle = phi;
  s.particles.add(common::Vec3(rho * std::cos(phi), rho * std::sin(phi), z), r, 7800.0, 0, 0);
  const int k = phi < 0.5 * theta ? 1 : wedge.sectors() - 1; // the image across the nearer plane
  s.particles.append_image(0, wedge.rotation(k));
  s.owner = {0};
  s.turn = {k};
  return s;
}

struct Sample {
  std::size_t contacts;
  double overlap;
  common::Vec3 normal; // in the physical frame (the sphere at psi)
};

/// As the DEM does after a rebuild (the sphere moved by more than the skin): new candidates.
void rebuilt(coupling::MembraneContacts &mc, const dem::PeriodicWedge &wedge, const Scene &s) {
  const std::vector<std::uint32_t> same{0};
  const std::vector<int> no_turns;
  mc.on_rebuild(dem::RebuildMap{same, no_turns, s.particles, wedge});
}

/// As a force evaluation of the DEM asks (external_boundary.h), on one thread.
void evaluate(coupling::MembraneContacts &mc, const dem::ParticleView &view, std::vector<const dem::ExternalContact *> &contacts) {
  mc.begin_evaluation(view);
  mc.search(view);
  mc.find_contacts(view, contacts);
}

Sample touch(coupling::MembraneContacts &mc, const dem::PeriodicWedge &wedge, double psi, double z) {
  Scene s = sphere_at(wedge, psi, z);
  rebuilt(mc, wedge, s);
  const dem::ParticleView view{s.particles, s.owner.data(), s.turn.data(), wedge, 1e-7, 1e-7};
  std::vector<const dem::ExternalContact *> contacts;
  evaluate(mc, view, contacts);
  Sample out{contacts.size(), 0.0, common::Vec3::Zero()};
  if (contacts.empty())
    return out;
  const dem::ExternalContact &c = *contacts.front();
  const common::Vec3 &x = s.particles.x[c.row];
  // Turn the normal from the row's frame to the frame where the sphere is at psi.
  const double turn = psi - std::atan2(x[1], x[0]);
  out.overlap = c.contact.overlap;
  out.normal = Eigen::AngleAxisd(turn, common::Vec3::UnitZ()) * c.contact.normal;
  // Reactions handed back as the DEM would, so that the boundary's bookkeeping runs too.
  mc.receive_reactions(contacts, {dem::ExternalReaction{-1.0 * c.contact.normal, 1e5, 0.0}});
  return out;
}

/// Walks the sphere along (psi(t), z(t)), t in [0, 1], in `n` steps: one contact everywhere,
/// and the force F = k overlap^(3/2) n (Hertz, the normal in the sphere's frame) changes by
/// less than 1% of |F| from step to step.  Where the walk crosses a valley of the surface (a
/// crease seen from inside) the nearest point passes from one face to the other at equal
/// distance: |F| stays continuous and n turns at once by the crease's angle (~5e-3 rad here).
double walk(const char *what, double psi0, double psi1, double z0, double z1, int n) {
  BulgedWedge scene;
  auto &[m, q, mc, wedge] = scene;
  Sample last{0, 0.0, common::Vec3::Zero()};
  double worst = 0.0, worst_t = 0.0, worst_turn = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) / n;
    const Sample s = touch(mc, wedge, psi0 + t * (psi1 - psi0), z0 + t * (z1 - z0));
    EXPECT_EQ(s.contacts, 1u) << what << " at t = " << t;
    EXPECT_GT(s.overlap, 0.5 * overlap0) << what << " at t = " << t;
    if (k > 0 && s.contacts == 1 && last.contacts == 1) {
      const common::Vec3 F = std::pow(s.overlap, 1.5) * s.normal, F_last = std::pow(last.overlap, 1.5) * last.normal;
      const double step = (F - F_last).norm() / F_last.norm();
      if (step > worst)
        worst = step, worst_t = t;
      worst_turn = std::max(worst_turn, (s.normal - last.normal).norm());
    }
    last = s;
  }
  std::printf("%s: largest force step %.2e of |F| (at t = %.4f), largest turn of the normal %.2e rad, %d steps\n",
              what, worst, worst_t, worst_turn, n);
  EXPECT_LT(worst, 0.01) << what;
  return worst;
}

} // namespace

// Edges at phi = 22.5, 45, 67.5 degrees: a sphere rolling around at z = 0.3 H crosses three.
// The path moves 10 um per step: the smooth change of the force per step is below 0.3% (the
// overlap's steepest slope, at the nodes, is 4 x 10 um / 20 mm; with 1,600 steps the smooth
// steps reached 1.1% at a vertex), while a second contact at an edge would double the force
// (+100%) and a missed nearer point across a kink jump it by the kink's share (~1-5%).
TEST(MembraneContacts, OneContactContinuousAcrossEdges) {
  walk("around, across 3 edges", 0.02, 0.5 * M_PI - 0.02, 0.3 * H, 0.3 * H, 8000);
}

// The diagonal through the vertices (22.5 deg, 20 mm), (45 deg, 40 mm), (67.5 deg, 60 mm).
TEST(MembraneContacts, OneContactContinuousAcrossVertices) {
  const double dphi = M_PI / 8.0, dz = 0.2 * H;
  walk("diagonal, across 3 vertices", dphi - 0.4 * dphi, 3 * dphi + 0.4 * dphi, dz - 0.4 * dz, 3 * dz + 0.4 * dz,
       8000);
}

// Across the periodic plane phi = 0: the part of the membrane at psi < 0 is the mesh near
// phi = theta, seen through the image row; the owner sees the mesh at phi >= 0.  One contact
// (the nearer of the two), continuous.
TEST(MembraneContacts, OneContactContinuousAcrossThePeriodicSeam) {
  walk("across the seam phi = 0", -0.2, 0.2, 0.55 * H, 0.55 * H, 8000);
}

// The reaction of a contact reaches the nodes as f_I = N_I(xi) (-F) dt / T: the nodal loads
// of an interval sum to minus the mean of the reactions (partition of unity), and their
// moment about the axis is that of the reactions applied at the interpolated points x_h(xi)
// (the exact cylinder between the nodes differs from x_h by O(h^2), 0.3% of R here).
TEST(MembraneContacts, ReactionsReachTheNodesConserved) {
  BulgedWedge scene;
  auto &[m, q, mc, wedge] = scene;
  common::Vec3 sum = common::Vec3::Zero(), total = common::Vec3::Zero();
  double moment = 0.0, Mz = 0.0;
  const int steps = 7;
  for (int k = 0; k < steps; ++k) {
    // A sphere through its image (k odd: near phi = theta) or its owner; a tangential force too.
    Scene s = sphere_at(wedge, k % 2 ? -0.05 - 0.01 * k : 0.3 + 0.1 * k, 0.2 * H + 0.1 * k * H);
    rebuilt(mc, wedge, s);
    const dem::ParticleView view{s.particles, s.owner.data(), s.turn.data(), wedge, 1e-7, 1e-7};
    std::vector<const dem::ExternalContact *> contacts;
    evaluate(mc, view, contacts);
    ASSERT_EQ(contacts.size(), 1u);
    const common::Vec3 F = 2.0 * contacts[0]->contact.normal + common::Vec3(0.3, -0.2, 0.5 + 0.1 * k); // on the particle
    mc.receive_reactions(contacts, {dem::ExternalReaction{F, 1e5, 0.0}});
    // One step's loads: the mean over one step is the step's reaction; the contact's point is
    // its spring's.
    const coupling::ContactLoads loads = mc.take_loads(1e-7);
    EXPECT_NEAR(loads.elapsed, 1e-7, 1e-22);
    ASSERT_EQ(loads.springs.size(), 1u);
    double N[9];
    const unsigned int nb = q.shape_values(loads.springs[0].xi, N);
    Tensor<1, 3> xh;
    for (unsigned int b = 0; b < nb; ++b)
      for (unsigned int i = 0; i < 3; ++i) {
        const auto dof = m.dof(loads.springs[0].cell, b, i);
        xh[i] += N[b] * (m.support_points()[dof][i] + m.displacement()[dof]);
      }
    sum -= F;
    moment -= xh[0] * F[1] - xh[1] * F[0];
    for (dealii::types::global_dof_index d = 0; d < m.n_dofs(); d += 3) {
      const Point<3> x = m.support_points()[d] + Point<3>(m.displacement()[d], m.displacement()[d + 1],
                                                          m.displacement()[d + 2]);
      total += common::Vec3(loads.nodal_forces[d], loads.nodal_forces[d + 1], loads.nodal_forces[d + 2]);
      Mz += x[0] * loads.nodal_forces[d + 1] - x[1] * loads.nodal_forces[d];
    }
  }
  // Round-off: ~1e-16 of forces of ~2 N summed over 7 contacts x 4 nodes (the moment: 50 ulps).
  EXPECT_LT((total - sum).norm(), 1e-14);
  EXPECT_NEAR(Mz, moment, 1e-16 * 50 * std::abs(moment));
  // Taken: the next interval starts from zero.
  EXPECT_EQ(mc.take_loads(1e-7).nodal_forces.l2_norm(), 0.0);

  // Over an interval of three steps the loads are the impulse over the time, the mean force
  // (not the last step's): forces 1, 2 and 6 N give 3 N.
  Scene s = sphere_at(wedge, 0.4, 0.5 * H);
  rebuilt(mc, wedge, s);
  const dem::ParticleView view{s.particles, s.owner.data(), s.turn.data(), wedge, 1e-7, 1e-7};
  for (const double f : {1.0, 2.0, 6.0}) {
    std::vector<const dem::ExternalContact *> contacts;
    evaluate(mc, view, contacts);
    ASSERT_EQ(contacts.size(), 1u);
    mc.receive_reactions(contacts, {dem::ExternalReaction{f * contacts[0]->contact.normal, 1e5, 0.0}});
  }
  const coupling::ContactLoads loads = mc.take_loads(1e-7);
  EXPECT_NEAR(loads.elapsed, 3e-7, 1e-21);
  const auto magnitude = [&](const coupling::ContactLoads &l) { // |sum of the nodal loads| (N)
    double m2 = 0.0;
    for (unsigned int i = 0; i < 3; ++i) {
      double component = 0.0;
      for (dealii::types::global_dof_index d = i; d < m.n_dofs(); d += 3)
        component += l.nodal_forces[d];
      m2 += component * component;
    }
    return std::sqrt(m2);
  };
  // 1e-13: the three steps' normals differ at ~1e-7 rad (the first contact's point converged to
  // the search's xi tolerance, the next steps' Gauss-Newton steps, SurfaceQueries::follow, take
  // up the rest), which shortens the sum by ~1e-14 relative; a load of the last step or the sum
  // would be off by 3 or 6 N.
  EXPECT_NEAR(magnitude(loads), 3.0, 1e-13);

  // Held (set_hold_steps): a reaction counts for every step it acts, its own and the held ones,
  // and the steps held past an exchange count for the next interval.  1 N for 3 steps and 4 N
  // for 2 give 11/5 N over 5 steps; then 5 N for 2 steps until the exchange (5 N), held one
  // step more and 1 N for one step after it (3 N).  Counted once per evaluation, they would
  // read 2.5, 5 and 1 N.
  mc.set_hold_steps(3);
  const auto evaluate_with = [&](double f, int held) {
    std::vector<const dem::ExternalContact *> contacts;
    evaluate(mc, view, contacts);
    ASSERT_EQ(contacts.size(), 1u);
    mc.receive_reactions(contacts, {dem::ExternalReaction{f * contacts[0]->contact.normal, 1e5, 0.0}});
    for (int k = 0; k < held; ++k)
      mc.hold_step();
  };
  evaluate_with(1.0, 2);
  evaluate_with(4.0, 1);
  coupling::ContactLoads held = mc.take_loads(1e-7);
  EXPECT_NEAR(held.elapsed, 5e-7, 1e-21);
  EXPECT_NEAR(magnitude(held), 11.0 / 5.0, 1e-13);
  evaluate_with(5.0, 1);
  held = mc.take_loads(1e-7);
  EXPECT_NEAR(held.elapsed, 2e-7, 1e-21);
  EXPECT_NEAR(magnitude(held), 5.0, 1e-13);
  mc.hold_step();
  evaluate_with(1.0, 0);
  held = mc.take_loads(1e-7);
  EXPECT_NEAR(held.elapsed, 2e-7, 1e-21);
  EXPECT_NEAR(magnitude(held), 3.0, 1e-13);
}

// A sphere whose nearest point crosses the seam between two rebuilds (its owner row drifts
// past phi = 0, its image row then lies over the mesh near phi = theta) is seen through the
// other row from then on: its tangential force, kept in the frame of the row it is seen
// through, turns with the row (R^1 onto the image, R^-1 back).  Left unturned, a
// circumferential force at phi = 0 is radial at phi = theta, and the contact law projects it
// away (measured in the wedge-vs-cylinder replication: a sphere sliding over the seam).
TEST(MembraneContacts, TangentialForceTurnsWithTheRowAcrossTheSeam) {
  BulgedWedge scene;
  auto &[m, q, mc, wedge] = scene;
  const double z = 0.55 * H, delta = 2e-3; // rad: the centre 0.1 mm from the plane phi = 0
  // The owner at psi (< 0: drifted across, not yet turned in), its image turned by theta.
  const auto at = [&](double psi) {
    Scene s;
    const double rho = R + bulge(psi, z) - r + overlap0;
    s.particles.add(common::Vec3(rho * std::cos(psi), rho * std::sin(psi), z), r, 7800.0, 0, 0);
    s.particles.append_image(0, wedge.rotation(1));
    s.owner = {0};
    s.turn = {1};
    return s;
  };
  const auto touch_at = [&](const Scene &s, std::uint32_t row) {
    const dem::ParticleView view{s.particles, s.owner.data(), s.turn.data(), wedge, 1e-7, 1e-7};
    std::vector<const dem::ExternalContact *> contacts;
    evaluate(mc, view, contacts);
    EXPECT_EQ(contacts.size(), 1u);
    EXPECT_EQ(contacts.front()->row, row);
    mc.receive_reactions(contacts, {dem::ExternalReaction{-1.0 * contacts.front()->contact.normal, 1e5, 1e5}});
    return contacts.front()->history;
  };
  const Scene inside = at(delta), across = at(-delta);
  rebuilt(mc, wedge, inside); // the candidates of both rows; no rebuild after this
  common::Vec3 *history = touch_at(inside, 0);
  const common::Vec3 h(0.0, 0.2, 0.1); // N: along e_phi and e_z at phi = 0, as the DEM left it
  *history = h;
  history = touch_at(across, 1);
  EXPECT_LT((*history - wedge.rotation(1) * h).norm(), 1e-15) << history->transpose();
  history = touch_at(inside, 0);
  EXPECT_LT((*history - h).norm(), 1e-15) << history->transpose();
}

// A contact that ends forgets its tangential force: the sphere that comes back starts with
// none.  Two ways to end: the particle's rows clear of the surface at a step (still a
// candidate), and the particle no candidate at a rebuild.  The control: a contact that goes on
// keeps its force as the DEM left it.
TEST(MembraneContacts, AContactThatEndsForgetsItsTangentialForce) {
  BulgedWedge scene;
  auto &[m, q, mc, wedge] = scene;
  const double z = 0.55 * H, psi = 0.3; // rad: inside the wedge, away from the seam and the edges
  const auto at = [&](double rho) {
    Scene s;
    s.particles.add(common::Vec3(rho * std::cos(psi), rho * std::sin(psi), z), r, 7800.0, 0, 0);
    return s;
  };
  const Scene touching = at(R + bulge(psi, z) - r + overlap0), clear = at(R + bulge(psi, z) - r - 0.1e-3),
              far = at(0.5 * R); // clear by 0.1 mm (within the 1 mm skin), and far inside
  const common::Vec3 h(0.0, 0.2, 0.1); // N, as the DEM would leave it
  const auto step = [&](const Scene &s) {
    const dem::ParticleView view{s.particles, nullptr, nullptr, wedge, 1e-7, 1e-7};
    std::vector<const dem::ExternalContact *> contacts;
    evaluate(mc, view, contacts);
    std::vector<dem::ExternalReaction> reactions;
    for (const dem::ExternalContact *c : contacts)
      reactions.push_back({-1.0 * c->contact.normal, 1e5, 1e5});
    mc.receive_reactions(contacts, reactions);
    return contacts.empty() ? nullptr : contacts.front()->history;
  };
  rebuilt(mc, wedge, touching);
  common::Vec3 *history = step(touching);
  ASSERT_NE(history, nullptr);
  *history = h;
  ASSERT_EQ(step(touching), history); // the control: the contact goes on with its force
  EXPECT_EQ(*history, h);
  EXPECT_EQ(step(clear), nullptr); // off the surface, still a candidate
  ASSERT_EQ(step(touching), history);
  EXPECT_EQ(*history, common::Vec3::Zero()) << history->transpose();
  *history = h;
  rebuilt(mc, wedge, far); // no candidate at this rebuild
  EXPECT_EQ(step(far), nullptr);
  rebuilt(mc, wedge, touching);
  ASSERT_NE((history = step(touching)), nullptr);
  EXPECT_EQ(*history, common::Vec3::Zero()) << history->transpose();
}

// The contact linearised for the membrane's Newton (take_loads): its normal spring is
// k_n + gamma_n / T (the membrane moving to its new state over the next interval T changes the
// contact's mean viscous force by gamma_n Delta / T), its tangential one k_t, and it is relaxed
// where the membrane keeps the contact as it is while the particle goes on at its mean
// velocity of the interval: anchor = u_h(xi) + v_mean T.
TEST(MembraneContacts, SpringsAnswerTheDampingAndFollowTheParticle) {
  BulgedWedge scene;
  auto &[m, q, mc, wedge] = scene;
  Scene s = sphere_at(wedge, 0.4, 0.5 * H);
  rebuilt(mc, wedge, s);
  const double dt = 1e-7, T = 4e-7, kn = 1e5, kt = 2e4, gamma = 3.0; // s, s, N/m, N/m, N s/m
  const common::Vec3 velocities[3] = {{0.01, 0.02, 0.005}, {0.03, -0.01, 0.0}, {-0.01, 0.02, 0.01}}; // m/s
  common::Vec3 inward = common::Vec3::Zero();
  for (const common::Vec3 &v : velocities) {
    s.particles.v[0] = v;
    const dem::ParticleView view{s.particles, s.owner.data(), s.turn.data(), wedge, dt, dt};
    std::vector<const dem::ExternalContact *> contacts;
    evaluate(mc, view, contacts);
    ASSERT_EQ(contacts.size(), 1u);
    ASSERT_EQ(contacts[0]->row, 0u);
    inward = contacts[0]->contact.normal;
    mc.receive_reactions(contacts, {dem::ExternalReaction{2.0 * inward, kn, kt, gamma}});
  }
  const coupling::ContactLoads loads = mc.take_loads(T);
  ASSERT_EQ(loads.springs.size(), 1u);
  const fem::PointSpring &spring = loads.springs[0];
  // n: the membrane's outward normal at the spring's point (the contact's inward normal is
  // minus it to the closest point's tolerance only, ~4e-7 here); the stiffness within 1e-5:
  // its normal is the one of the tangent plane its steps are taken on (SurfaceQueries::
  // follow(TangentPlane)), made at most TangentPlane::reach = 0.1 um from the step's start, so
  // off the one at the point by up to kappa (0.1 um + the step) ~ 2e-6 (measured 2.1e-8 here, the plane made at the first
  // search's point, converged to 1e-7 in xi), and a missing gamma_n / T would be off by 75x.
  const Tensor<1, 3> n = q.evaluate(spring.cell, spring.xi).normal;
  EXPECT_LT((n + Tensor<1, 3>({inward[0], inward[1], inward[2]})).norm(), 1e-5);
  const Tensor<1, 3> along_n = spring.stiffness * n;
  EXPECT_LT((along_n - (kn + gamma / T) * n).norm(), 1e-5 * (kn + gamma / T));
  Tensor<1, 3> t = cross_product_3d(n, Tensor<1, 3>({0.0, 0.0, 1.0}));
  t /= t.norm();
  EXPECT_LT((spring.stiffness * t - kt * t).norm(), 1e-5 * (kn + gamma / T));
  // The anchor: u_h at the contact point plus the mean velocity times T.
  double N[9];
  const unsigned int nb = q.shape_values(spring.xi, N);
  Tensor<1, 3> uh;
  for (unsigned int b = 0; b < nb; ++b)
    for (unsigned int i = 0; i < 3; ++i)
      uh[i] += N[b] * m.displacement()[m.dof(spring.cell, b, i)];
  const common::Vec3 mean = (velocities[0] + velocities[1] + velocities[2]) / 3.0;
  const Tensor<1, 3> shift({mean[0] * T, mean[1] * T, mean[2] * T});
  ASSERT_GT(shift.norm(), 1e-9); // m: the shift the test looks for is there
  EXPECT_LT((spring.anchor - uh - shift).norm(), 1e-12 * uh.norm());
  // The next interval starts afresh: a sphere at rest gives an anchor at u_h.
  s.particles.v[0].setZero();
  const dem::ParticleView view{s.particles, s.owner.data(), s.turn.data(), wedge, dt, dt};
  std::vector<const dem::ExternalContact *> contacts;
  evaluate(mc, view, contacts);
  mc.receive_reactions(contacts, {dem::ExternalReaction{2.0 * inward, kn, kt, gamma}});
  const coupling::ContactLoads next = mc.take_loads(T);
  ASSERT_EQ(next.springs.size(), 1u);
  Tensor<1, 3> uh_next;
  const unsigned int nb_next = q.shape_values(next.springs[0].xi, N);
  for (unsigned int b = 0; b < nb_next; ++b)
    for (unsigned int i = 0; i < 3; ++i)
      uh_next[i] += N[b] * m.displacement()[m.dof(next.springs[0].cell, b, i)];
  EXPECT_LT((next.springs[0].anchor - uh_next).norm(), 1e-18);
}

namespace {
/// One sphere at (rho, psi, z) in a 90 degree wedge's owner frame (0 < psi < theta) with its
/// image turned by R^1: the rows of a particle that does not cross a plane (no rebuild needed).
Scene sphere_in_wedge(const dem::PeriodicWedge &wedge, double rho, double psi, double z) {
  Scene s;
  s.owner_angle = psi;
  s.particles.add(common::Vec3(rho * std::cos(psi), rho * std::sin(psi), z), r, 7800.0, 0, 0);
  s.particles.append_image(0, wedge.rotation(1));
  s.owner = {0};
  s.turn = {1};
  return s;
}

/// The contact of `s` seen by mc (no rebuild), with 1 N along its normal on the particle (the
/// membrane's reaction away from the axis) handed back; the overlap (0 without contact) and the
/// spring's reference point (where the contact lies on its cell).
struct Seen {
  std::size_t contacts = 0;
  double overlap = 0.0;
  Point<2> xi;
};
Seen seen(coupling::MembraneContacts &mc, const dem::PeriodicWedge &wedge, const Scene &s) {
  const dem::ParticleView view{s.particles, s.owner.data(), s.turn.data(), wedge, 1e-7, 1e-7};
  std::vector<const dem::ExternalContact *> contacts;
  evaluate(mc, view, contacts);
  Seen out;
  out.contacts = contacts.size();
  if (contacts.empty())
    return out;
  out.overlap = contacts.front()->contact.overlap;
  mc.receive_reactions(contacts, {dem::ExternalReaction{contacts.front()->contact.normal, 1e5, 0.0}});
  out.xi = mc.take_loads(1e-7).springs.front().xi;
  return out;
}

/// xi within 1e-6 of the cell's boundary in coordinate a (the search resolves xi to 1e-7), or
/// in either.
bool on_boundary(const Point<2> &xi, unsigned int a) { return xi[a] <= 1e-6 || xi[a] >= 1.0 - 1e-6; }
bool on_boundary(const Point<2> &xi) { return on_boundary(xi, 0) || on_boundary(xi, 1); }
} // namespace

// Between rebuilds each step's search starts from the last step's: in the contact's cell by one
// Gauss-Newton step (SurfaceQueries::follow), and near an edge in every candidate cell from
// that cell's own nearest point of the last step.  A sphere walked across the ridge at
// phi = 45 deg (the bulge is smallest there: seen from inside, the facets meet in a ridge, on
// whose edge the nearest point lies for ~15 um of the walk) in steps of 1 um without a rebuild
// has, at every step, the contact that a fresh search finds (a new MembraneContacts: converged
// descents from the sphere's chart in every candidate cell): its overlap within 1e-10 m.  A
// Gauss-Newton step's first-order point lies off the surface by kappa |dx|^2 / 2 ~ 1e-11 m for
// dx = 1 um (kappa ~ 1/R = 20 1/m; the DEM's steps move ~0.1 um); a start from another cell's
// point, or a cell across the ridge left out, is off by the kink's share of the overlap
// (~1e-7 m and more).
TEST(MembraneContacts, SearchBetweenRebuildsFindsTheFreshSearchsContact) {
  BulgedWedge scene;
  auto &[m, q, mc, wedge] = scene;
  const double z = 0.3 * H, step = 1e-6 / R, psi0 = 0.25 * M_PI - 500 * step; // rad
  const auto rho = [&](double psi) { return R + bulge(psi, z) - r + overlap0; };
  rebuilt(mc, wedge, sphere_in_wedge(wedge, rho(psi0), psi0, z));
  double worst = 0.0;
  int held = 0; // steps whose contact lies on an edge (the search holds xi on the cell's boundary)
  for (int k = 0; k <= 1000; ++k) {
    const double psi = psi0 + k * step;
    const Scene s = sphere_in_wedge(wedge, rho(psi), psi, z);
    const Seen warm = seen(mc, wedge, s);
    coupling::MembraneContacts fresh_contacts(m, q, 1, 1e-3);
    rebuilt(fresh_contacts, wedge, s);
    const Seen fresh = seen(fresh_contacts, wedge, s);
    ASSERT_EQ(warm.contacts, 1u) << "step " << k;
    ASSERT_EQ(fresh.contacts, 1u) << "step " << k;
    worst = std::max(worst, std::abs(warm.overlap - fresh.overlap));
    held += on_boundary(warm.xi) ? 1 : 0;
  }
  std::printf("warm against fresh search: overlaps within %.2e m over 1,001 steps, %d of them on an edge\n", worst,
              held);
  EXPECT_LT(worst, 1e-10);
  EXPECT_GE(held, 5); // the walk crosses the ridge: the search held on the edge is tested
}

namespace {
/// The wedge's membrane with the nodes at `dents` (on the sleeve, at angle phi) pushed `dent`
/// towards the axis, and one sphere over them at (phi, z) touching it by overlap0: its single
/// contact, the whole radial force, and the nodes' x dofs by place.
struct DentedScene {
  fem::Membrane m{wedge_parameters()};
  std::unique_ptr<fem::SurfaceQueries> q;
  std::unique_ptr<coupling::MembraneContacts> mc;
  const dem::PeriodicWedge wedge{4};
  Scene s;
  Seen contact;
  double whole = 0.0;
  DentedScene(const std::vector<Point<3>> &dents, double phi, double z, double dent) {
    dealii::Vector<double> &u = m.displacement();
    for (const Point<3> &p : dents)
      u[node(p)] = -dent * std::cos(phi), u[node(p) + 1] = -dent * std::sin(phi);
    m.constraints().distribute(u);
    q = std::make_unique<fem::SurfaceQueries>(m);
    mc = std::make_unique<coupling::MembraneContacts>(m, *q, 1, 1e-3);
    s = sphere_in_wedge(wedge, R - dent - r + overlap0, phi, z);
    rebuilt(*mc, wedge, s);
    contact = seen(*mc, wedge, s);
    whole = mc->radial_force();
  }
  /// The band radial force with the nodes weighted by `weight`, of the same contact seen again.
  double band_force(const std::vector<double> &weight) {
    mc->set_band_weights(weight);
    EXPECT_EQ(seen(*mc, wedge, s).contacts, 1u);
    return mc->band_radial_force();
  }
  /// The x dof of the node at p (n_dofs() if none).
  dealii::types::global_dof_index node(const Point<3> &p) const {
    const auto &X = m.support_points();
    for (dealii::types::global_dof_index k = 0; k < m.n_dofs(); k += 3)
      if (X[k].distance(p) < 1e-9)
        return k;
    return m.n_dofs();
  }
  /// Weight 1 on every node within a cell's size of `p` except those at `except` (a cell: H / 5
  /// by pi R / 8); returns how many.
  unsigned int weigh_around(const Point<3> &p, const std::vector<Point<3>> &except, std::vector<double> &weight) const {
    const auto &X = m.support_points();
    unsigned int n = 0;
    for (dealii::types::global_dof_index k = 0; k < m.n_dofs(); k += 3) {
      bool excluded = false;
      for (const Point<3> &e : except)
        excluded = excluded || X[k].distance(e) < 1e-9;
      if (!excluded && X[k].distance(p) < 1.5 * std::max(H / 5, R * M_PI / 8))
        weight[k] = 1.0, ++n;
    }
    return n;
  }
};

Point<3> on_sleeve(double phi, double z) { return Point<3>(R * std::cos(phi), R * std::sin(phi), z); }
} // namespace

// The radial force of a part of the membrane (the measured band's) shares each contact among
// its cell's nodes by the shape functions at its point and counts the nodes by their weights:
// a contact on a vertex or an edge lies on every cell that shares it, which of them the search
// gave it is a tie that round-off decides, and the reading must not depend on it.  A node
// pushed 1 mm towards the axis makes a tent whose apex is the vertex (45 deg, 0.4 H); a sphere
// over it touches the apex, shared by four cells: the vertex node carries the whole force
// (N = 1 to the search's resolution of xi, 1e-7, so within 1e-6 of it), the nodes around it
// nothing.
TEST(MembraneContacts, ContactOnAVertexCountsByItsNodesWeight) {
  const double phi = 0.25 * M_PI, z = 0.4 * H;
  const Point<3> apex = on_sleeve(phi, z);
  DentedScene scene({apex}, phi, z, 1e-3);
  ASSERT_EQ(scene.contact.contacts, 1u);
  EXPECT_NEAR(scene.contact.overlap, overlap0, 1e-12);
  ASSERT_TRUE(on_boundary(scene.contact.xi, 0) && on_boundary(scene.contact.xi, 1))
      << "the contact lies on a corner of its cell: " << scene.contact.xi;
  const double whole = scene.whole;
  ASSERT_GT(whole, 0.9); // N: the reaction -n on the membrane, nearly along e_r
  std::vector<double> weight(scene.m.n_dofs(), 0.0);
  ASSERT_GE(scene.weigh_around(apex, {apex}, weight), 8u); // every other node of the four cells
  EXPECT_NEAR(scene.band_force(weight), 0.0, 1e-6 * whole) << "the nodes around the apex";
  const auto apex_dof = scene.node(apex);
  ASSERT_LT(apex_dof, scene.m.n_dofs());
  for (const double w : {0.25, 0.5, 1.0}) {
    weight[apex_dof] = w;
    EXPECT_NEAR(scene.band_force(weight), w * whole, 1e-6 * whole) << "the apex weighted " << w;
  }
}

// The same on an edge: the two nodes of the axial edge at 45 deg from 0.4 H to 0.6 H pushed in
// alike make a straight ridge, and a sphere over its midpoint touches it there, shared by the
// two cells beside it: each of the edge's nodes carries half the force (N = 1/2 each), the
// other nodes nothing.  (Counted by cells, the reading of a band whose edge this is would have
// been all or none of the force, by round-off.)
TEST(MembraneContacts, ContactOnAnEdgeCountsHalfByEachOfItsNodes) {
  const double phi = 0.25 * M_PI;
  const Point<3> low = on_sleeve(phi, 0.4 * H), high = on_sleeve(phi, 0.6 * H);
  DentedScene scene({low, high}, phi, 0.5 * H, 1e-3);
  ASSERT_EQ(scene.contact.contacts, 1u);
  EXPECT_NEAR(scene.contact.overlap, overlap0, 1e-12);
  const Point<2> &xi = scene.contact.xi;
  ASSERT_TRUE(on_boundary(xi) && !(on_boundary(xi, 0) && on_boundary(xi, 1)))
      << "the contact lies on an edge of its cell, not a corner: " << xi;
  const double whole = scene.whole;
  ASSERT_GT(whole, 0.9);
  std::vector<double> weight(scene.m.n_dofs(), 0.0);
  ASSERT_GE(scene.weigh_around(on_sleeve(phi, 0.5 * H), {low, high}, weight), 4u);
  EXPECT_NEAR(scene.band_force(weight), 0.0, 1e-6 * whole) << "the nodes around the edge";
  weight[scene.node(low)] = 1.0;
  EXPECT_NEAR(scene.band_force(weight), 0.5 * whole, 1e-6 * whole) << "its lower node";
  weight[scene.node(high)] = 1.0;
  EXPECT_NEAR(scene.band_force(weight), whole, 1e-6 * whole) << "both its nodes";
}
