// Thornton's FCC array (dem/thornton_fcc_scene.h: the same 212 spheres of the rigid-cylinder
// test, R0 = 12.41 r, 8 layers) confined by the membrane instead of the rigid cylinder: every
// outer sphere of both layer types can now be loaded.  Peak sigma_1 / sigma_3 against
// 2 (1 + mu) / (1 - mu).
//
// Scene.  No cylinder wall: the DemSystem holds the array between its frictionless platens
// (bottom at z = 0, top a servo at sigma_3), and coupling::MembraneBoundary puts the latex
// membrane (neo-Hookean, E = 1.4 MPa, t = 0.3 mm, sealed to the platens) around it, with the
// automatic coupling interval (13 DEM steps here).  Its radius R = rho_max + r touches the
// outermost shell (type B, rho^2 = 130 r^2, four sites per quarter); the outermost A sites
// (rho^2 = 128 r^2) lie 0.09 r inside it and the rest of the outline deeper: the vacuum draws
// the membrane onto them.  The array is consolidated under the vacuum sigma_3 (the platen a
// servo at sigma_3) for 50,000 steps and sheared by the top platen at 0.1/s to 0.3% (inertial
// number 1.4e-4: quasi-static).
//
// Stresses.  sigma_1 = F_platen / A with A = V / H the membrane's mean cross-section (the
// stages' platen area: V the volume it encloses with the platens), sigma_3 =
// MembraneBoundary::radial_stress() = sum F.e_r / A_mid over the contacts in the cell rows that
// do not touch a platen (CouplingParameters::measured_height_fraction = 5/7 of the 7 rows), over
// those rows' area projected on e_r, each contact counted by its nodes' shares of the band's
// area (a contact of a platen row that loads the band's edge nodes counts in part).  For a
// cylindrical membrane of radius R, sigma_1 / sigma_3 = 2 h_mid F_platen / (R F_mid): the rigid
// test's 2 H F_platen / (R F_radial),
// independent of the area assigned to the lattice, with H replaced by the height h_mid of the
// rows whose contacts are counted.  The membrane has 7 cell rows: the platen rows' inner
// boundaries z = H / 7 and 6 H / 7 lie within 0.01 r of the planes midway between layers 1-2 and
// 7-8 (H / 7 = sqrt 2 r s + 2 (r - delta_w) / 7 against r - delta_w + sqrt 2 r s / 2), so the
// 5 middle rows hold whole layers 2-7, three A-B periods, and h_mid = 6 pitches.  (The rigid
// cylinder's H spans 8 pitches plus the two sphere-platen gaps: 11.9 r against 11.3 r, so its ratio reads 5.2% above this per-layer one.)
//
// Membrane friction 0.3 (the app's default), not 0: the membrane has no bending stiffness and
// the stress-free latex at 100 kPa wraps the outline's pockets (its sag over a 5 mm span,
// (3 p L^4 / (64 E t))^(1/3), is ~2 mm); frictionless, its nodes slid off the outer spheres into
// the lattice's square holes (0.83 r wide) until a sphere lay behind the membrane (the DEM
// stopped the run: overlap 200-390% of r).  Sticking, they stay where they touch.
//
// The theory gives 2.444 / 3.000 / 3.714 for mu = 0.1 / 0.2 / 0.3; this mesh (6 x 7 cells,
// 15 deg x 4.25 mm) reads 2.26 / 2.74 / 3.33 (-7.8 / -8.8 / -10.3%), the rigid cylinder on
// this per-layer basis 2.40 / 2.82 / 3.37 (-2.0 / -6.1 / -9.2%).  The theory's 2% is not
// asked: the membrane's ratio moves by up to 11% with its mesh (8 x 7 cells: +5.9 / -0.6 /
// -8.9%), more than the error itself.  The membrane does not come to rest in the consolidation
// (it keeps creeping into the outline's pockets, the volume changing at 0.1-0.6/s against the
// shear's 0.1/s), and the share of the vacuum the middle rows' contacts carry depends on where
// the nodes fall on the outline: sigma_3 on them stays within 4.5-6.3% of the vacuum in shear
// with 6 cells around, 5.2-7% with 8.  The ratio's samples scatter by ~1%, and a slower shear
// (0.02/s) reads 2% lower at mu = 0.1.  sigma_3 is F.e_r over the area projected on e_r
// (theta R h_mid), which makes the ratio exactly 2 h_mid F_platen / (R F_mid); F.n over the
// draped membrane's own area would read 3-5% nearer the theory, by the area, not the physics.
// The array survives the consolidation intact: Z 9.95 -> 9.6-9.7 (the rigid cylinder's 9.32).
// Tolerances: the ratio within 12% (10.3% read, 2% for the scatter and the rate: the test
// guards against a membrane that does not hold the array, not the theory), sigma_3 within 10%
// in shear (8.8% read, 7% with 8 cells).  A friction takes 107,000 DEM steps and 8,200
// membrane solves: 16-43 s on two cores shared with other work, the membrane and coupling 40%.
#include "dem/thornton_fcc_scene.h"

#include "coupling/membrane_boundary.h"
#include "triaxial/loading/monotonic.h"
#include "triaxial/stages.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <tuple>

namespace {

using thornton::r;
using thornton::sigma3;
constexpr double R_over_r = 12.41;             // the rigid test's array
constexpr unsigned int cells_around = 6;       // 15 degrees, 8.1 mm
constexpr unsigned int cells_along_height = 7; // platen rows ending midway between layers (above)
constexpr double rate = 0.1, strain_end = 3e-3; // 1/s, and the axial strain
constexpr unsigned int window = 200;            // steps averaged per sample (0.1 ms)

/// Samples sigma_1 / sigma_3 in the shear over windows of `window` steps; keeps the peak.
class PeakObserver : public triaxial::StageObserver {
public:
  PeakObserver(const dem::DemSystem &sys, std::size_t top, const coupling::MembraneBoundary &membrane)
      : sys_(sys), top_(top), membrane_(membrane) {}
  /// The shear starts now: the axial strain from the height now.
  void start_shear() { h0_ = membrane_.height(); }
  void after_step(triaxial::Stage stage) override {
    if (stage != triaxial::Stage::shear)
      return;
    s1_ += sys_.wall(top_).normal_stress(); // over the platen area V / H the stages set
    s3_ += membrane_.radial_stress();
    if (++n_ < window)
      return;
    // The drift up to the peak (thornton::Peak): what the peak's sigma_3 stood on.  (The
    // running maximum over the whole shear was kept here; past the peak, as the array flows,
    // the membrane's sigma_3 rises to +8 .. +16% with mu = 0.1, see the README.)
    drift_ = std::max(drift_, std::abs(s3_ / n_ / sigma3 - 1.0));
    if (s1_ / s3_ > peak_.ratio)
      peak_ = {s1_ / s3_, 1.0 - membrane_.height() / h0_, drift_};
    s1_ = s3_ = 0.0;
    n_ = 0;
  }
  const thornton::Peak &peak() const { return peak_; }

private:
  const dem::DemSystem &sys_;
  std::size_t top_;
  const coupling::MembraneBoundary &membrane_;
  unsigned int n_ = 0;
  double s1_ = 0.0, s3_ = 0.0, h0_ = 0.0;
  double drift_ = 0.0; // the largest |sigma_3 / target - 1| of the windows so far
  thornton::Peak peak_;
};

/// The array between its platens and the membrane around it, at rest in the lattice.
struct Specimen {
  thornton::FccScene scene;
  int membrane_material = 0;
  std::unique_ptr<dem::DemSystem> sys;
  std::size_t bottom = 0, top = 0;
  std::unique_ptr<coupling::MembraneBoundary> boundary;

  explicit Specimen(double mu) : scene(mu) {
    // The app's membrane contact: the latex's density and Poisson ratio, a penalty modulus.
    membrane_material = scene.mats.add(dem::Material{"membrane", 930.0, 2e9, 0.49});
    dem::PairProperties contact;
    contact.friction = 0.3; // see above
    contact.restitution = 0.5;
    scene.mats.set_pair(scene.ball, membrane_material, contact);
    dem::DemSettings settings;
    settings.wedge_sectors = 4;
    settings.local_damping = 0.3; // consolidation only
    sys = std::make_unique<dem::DemSystem>(scene.mats, settings);
    const double theta = sys->wedge().angle();
    const double R = scene.add_array(*sys, R_over_r * r) + r; // touching the outermost shell
    std::tie(bottom, top) = scene.add_platens(*sys, 0.5 * theta * R * R);
    sys->initialize();
    fem::MembraneParameters m;
    m.mesh.radius = R;
    m.mesh.cells_around = cells_around;
    m.mesh.cells_along_height = cells_along_height;
    coupling::CouplingParameters coupling;
    coupling.support_every_node = true; // 16 contacts on 56 nodes as it arrives
    // sigma_3 on the 5 rows between the platen rows: they hold whole layers (see the top).
    coupling.measured_height_fraction = 5.0 / 7.0;
    boundary = std::make_unique<coupling::MembraneBoundary>(*sys, bottom, top, m, membrane_material, coupling);
  }
  double solid_volume() const {
    return static_cast<double>(sys->particles().size()) * 4.0 / 3.0 * M_PI * r * r * r;
  }
};

struct Consolidated {
  double radial = 0.0;           // sigma_3 on the membrane, the last window's mean (Pa)
  double z_array = 0.0, z = 0.0; // coordination number before and after
};

thornton::Peak shear_under_membrane(double mu, Consolidated &consolidated) {
  const auto start = std::chrono::steady_clock::now();
  Specimen specimen(mu);
  dem::DemSystem &sys = *specimen.sys;
  const coupling::MembraneBoundary &boundary = *specimen.boundary;
  consolidated.z_array = sys.coordination_number();
  PeakObserver observer(sys, specimen.top, boundary);
  triaxial::StageSettings stage;
  stage.servo = thornton::servo();
  stage.both_platens = false; // the bottom at z = 0, where the layers' planes are reckoned (above)
  triaxial::Stages stages(sys, specimen.bottom, specimen.top, *specimen.boundary, specimen.solid_volume(), stage, observer);
  triaxial::Window last;
  // At rest is not reached (the membrane creeps into the pockets, above): 25 windows of 2,000.
  stages.consolidate(sigma3, true, rate, 50000, last);
  consolidated.radial = last.radial;
  consolidated.z = sys.coordination_number();
  std::printf("consolidated under the membrane: sigma_3 %.1f kPa on %zu contacts, platen %.1f kPa, creep %.2f/s, "
              "Z %.2f -> %.2f, interval %u steps\n",
              1e-3 * last.radial, boundary.contacts().n_contacts(), 1e-3 * last.axial, last.creep_rate,
              consolidated.z_array, consolidated.z, boundary.interval());

  sys.set_local_damping(0.0);
  observer.start_shear();
  triaxial::shear(stages, rate, 0.0, strain_end);
  const thornton::Peak peak = observer.peak();
  thornton::print_peak("membrane", mu, sys.particles().size(), peak);
  std::printf("  %lu exchanges; %.0f s (membrane %.0f s, coupling %.0f s)\n", boundary.exchanges(),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
              boundary.membrane_seconds(), boundary.coupling_seconds());
  return peak;
}

// radial_stress() counts each node by the share of its area int N_I dA in the measured band
// (here the 5 middle rows of 7, z from H / 7 to 6 H / 7): on this mesh of equal rows (degree
// 1) a node inside the band has all of it there, a node on its edges half, the others none,
// the seam's image nodes as their masters.  Found from the node's place, independently of the
// weights' construction (cells, quadrature, dof numbering), to round-off.
TEST(ThorntonMembraneMount, MeasuredBandCountsEachNodeByItsAreaInIt) {
  Specimen specimen(0.1);
  const fem::Membrane &m = specimen.boundary->membrane();
  const std::vector<double> &w = specimen.boundary->measured_node_weights();
  const auto &X = m.support_points();
  const double H = m.parameters().mesh.height, tol = 1e-9 * H;
  ASSERT_EQ(m.parameters().mesh.cells_along_height, 7u);
  ASSERT_EQ(w.size(), m.n_dofs());
  unsigned int inside = 0, edge = 0, outside = 0;
  for (dealii::types::global_dof_index k = 0; k < m.n_dofs(); k += 3) {
    const double z = X[k][2];
    const bool on_edge = std::abs(z - H / 7) < tol || std::abs(z - 6 * H / 7) < tol;
    const double expected = on_edge ? 0.5 : (z > H / 7 && z < 6 * H / 7 ? 1.0 : 0.0);
    EXPECT_NEAR(w[k], expected, 1e-12) << "node at z = " << z;
    (on_edge ? edge : expected > 0.0 ? inside : outside) += 1;
  }
  EXPECT_GT(inside, 0u);
  EXPECT_GT(edge, 0u);
  EXPECT_GT(outside, 0u);
}

// The membrane mounted just touching the array (16 contacts of vanishing overlap on its 56
// nodes) arrives on it under the vacuum.  It holds MembraneBoundary to two rules of its first
// exchanges: the instability check does not compare the membrane's motion with the overlap of
// contacts just begun (8e-10 m); the speed limit scales the whole increment back, not only its
// radial parts (11.6 um of motion in 13 steps, 1.2 um of it radial).  And the support springs
// go on every node (CouplingParameters::support_every_node): the contacts are too sparse.
TEST(ThorntonMembraneMount, MountedTouchingArrives) {
  Specimen specimen(0.1);
  specimen.boundary->hold(sigma3);
  for (int k = 0; k < 12000; ++k) {
    specimen.boundary->update();
    specimen.sys->step();
  }
  // On the array, drawn in at most at the speed limit (0.15 m/s: 0.95 mm in 12,000 steps): at
  // least 16 contacts carrying 60% of the vacuum in the middle rows (the rest of the outline
  // follows over the next 40,000 steps, see above).
  EXPECT_GE(specimen.boundary->contacts().n_contacts(), 16u);
  EXPECT_GT(specimen.boundary->radial_stress(), 0.6 * sigma3);
}

class ThorntonMembrane : public ::testing::TestWithParam<double> {};

TEST_P(ThorntonMembrane, PeakStressRatioMatchesTheory) {
  const double mu = GetParam();
  Consolidated c;
  const thornton::Peak peak = shear_under_membrane(mu, c);
  EXPECT_NEAR(c.radial, sigma3, 0.05 * sigma3);
  EXPECT_GT(c.z, 0.9 * c.z_array); // the array intact (the rigid test's criterion)
  EXPECT_LT(peak.sigma3_drift, 0.10);
  EXPECT_GT(peak.strain, 1e-4); // a real peak, not the first sample
  EXPECT_NEAR(peak.ratio / thornton::theory(mu), 1.0, 0.12);
}

INSTANTIATE_TEST_SUITE_P(Wedge, ThorntonMembrane, ::testing::Values(0.1, 0.2, 0.3));

} // namespace
