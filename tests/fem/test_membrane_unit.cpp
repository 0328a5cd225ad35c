// Unit tests of the membrane module against exact results: material tangents, the tension
// field (wrinkling) material, parameter errors, constraints, geometry (volume, positions,
// closest point), force distribution, the consistent tangent, Newton's quadratic convergence
// and a shortened sleeve that wrinkles.
#include "fem/membrane/fem_error.h"
#include "fem/membrane/membrane.h"
#include "fem/material/membrane_material.h"
#include "fem/material/neo_hookean_membrane.h"
#include "fem/solvers/quasi_static_solver.h"
#include "fem/material/st_venant_kirchhoff_membrane.h"
#include "fem/geometry/surface_queries.h"
#include "fem/material/tension_field_neo_hookean.h"
#include "membrane_scenes.h"

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/lac/sparse_matrix.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>

using namespace fem;
using dealii::Point;
using dealii::Tensor;
using dealii::Vector;

namespace {
void expect_input_error(const std::function<void()> &f, const std::vector<std::string> &fragments) {
  try {
    f();
    ADD_FAILURE() << "no error raised; expected one mentioning '" << fragments.front() << "'";
  } catch (const InputError &e) {
    const std::string what = e.what();
    for (const std::string &frag : fragments)
      EXPECT_NE(what.find(frag), std::string::npos) << "message '" << what << "' lacks '" << frag << "'";
  }
}

SymmetricTensor<2, 2> sym(double a, double b, double c) {
  SymmetricTensor<2, 2> t;
  t[0][0] = a;
  t[1][1] = b;
  t[0][1] = c;
  return t;
}

/// Q T Q^T, Q the rotation by `angle` (rad).
SymmetricTensor<2, 2> rotated(const SymmetricTensor<2, 2> &T, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  const double Q[2][2] = {{c, -s}, {s, c}};
  SymmetricTensor<2, 2> R;
  for (unsigned int a = 0; a < 2; ++a)
    for (unsigned int b = a; b < 2; ++b)
      for (unsigned int i = 0; i < 2; ++i)
        for (unsigned int j = 0; j < 2; ++j)
          R[a][b] += Q[a][i] * T[i][j] * Q[b][j];
  return R;
}

/// The most compressive principal value of a 2x2 symmetric tensor.
double minor_principal(const SymmetricTensor<2, 2> &T) { return eigenvalues(T)[1]; }
} // namespace

// ---------------------------------------------------------------------------- material
// CC = 2 dS/dC and S = 2 dW/dC by central differences (step 1e-6: truncation ~1e-12,
// round-off ~1e-10 relative, so 1e-6 is a safe bound that still catches any wrong term).
TEST(MembraneMaterial, TangentAndStressMatchFiniteDifferences) {
  const NeoHookeanMembrane nh(1.4e6 / 3.0);
  const StVenantKirchhoffMembrane svk(1.4e6, 0.3);
  const SymmetricTensor<2, 2> C = sym(1.7, 0.8, 0.25);
  for (const MembraneMaterial *m : {static_cast<const MembraneMaterial *>(&nh), static_cast<const MembraneMaterial *>(&svk)}) {
    const MaterialResponse r = m->evaluate(C);
    const double h = 1e-6;
    for (const SymmetricTensor<2, 2> &dC : {sym(1, 0, 0), sym(0, 1, 0), sym(0, 0, 1), sym(0.3, -0.7, 0.5)}) {
      const SymmetricTensor<2, 2> fd = (m->evaluate(C + h * dC).stress - m->evaluate(C - h * dC).stress) / (2 * h);
      const SymmetricTensor<2, 2> exact = 0.5 * (r.tangent * dC);
      EXPECT_LT((fd - exact).norm(), 1e-6 * exact.norm());
      const double dW = (m->energy_density(C + h * dC) - m->energy_density(C - h * dC)) / (2 * h);
      EXPECT_NEAR(dW, 0.5 * (r.stress * dC), 1e-6 * std::abs(0.5 * (r.stress * dC)) + 1e-6);
    }
    // Stress free in the reference state.
    EXPECT_LT(m->evaluate(dealii::unit_symmetric_tensor<2>()).stress.norm(), 1e-9);
  }
  EXPECT_THROW(nh.evaluate(sym(1, -1, 0)), MaterialBreakdown);
}

// Small-strain limit: the incompressible neo-Hookean membrane has the plane-stress modulus
// E/(1 - nu^2) = 4/3 E with nu = 1/2 in uniaxial plane strain (C_22 = 1): S_11 = 4 mu E_11.
TEST(MembraneMaterial, NeoHookeanSmallStrainModulus) {
  const double mu = 1.4e6 / 3.0, e = 1e-6;
  const NeoHookeanMembrane nh(mu);
  const double S11 = nh.evaluate(sym(1 + 2 * e, 1, 0)).stress[0][0];
  EXPECT_NEAR(S11 / e, 4.0 * mu, 1e-5 * 4.0 * mu);
}

// ----------------------------------------------------------------------- tension field
namespace {
const double mu_latex = 1.4e6 / 3.0;
// One state of each kind, far (> 1e-2 in c) from the boundaries, so that the finite
// differences below never cross one:  wrinkled c1 = 1.765, c1 c2^2 = 0.954;  taut with c2 < 1
// (c1 c2^2 = 1.18);  slack c1 = 0.93.
const SymmetricTensor<2, 2> C_wrinkled = sym(1.7, 0.8, 0.25), C_taut = sym(1.5, 0.9, 0.1),
                            C_slack = sym(0.9, 0.7, 0.1);
} // namespace

// The taut state is the neo-Hookean, bit for bit (the same code path), here in a state with a
// contracted minor stretch (l2 = 0.94 > l1^-1/2 = 0.90: still taut) and at the reference state.
TEST(TensionField, TautStateIsTheNeoHookean) {
  const NeoHookeanMembrane nh(mu_latex);
  const TensionFieldNeoHookeanMembrane tf(mu_latex);
  for (const SymmetricTensor<2, 2> &C : {C_taut, sym(1.3, 1.1, 0.2), dealii::unit_symmetric_tensor<2>()}) {
    ASSERT_EQ(tf.state(C), WrinklingState::taut);
    const MaterialResponse a = nh.evaluate(C), b = tf.evaluate(C);
    EXPECT_EQ((a.stress - b.stress).norm(), 0.0);
    EXPECT_EQ((a.tangent - b.tangent).norm(), 0.0);
    EXPECT_EQ(nh.energy_density(C), tf.energy_density(C));
    EXPECT_EQ(nh.thickness_stretch(C), tf.thickness_stretch(C));
  }
  // Round-off around the reference state (|C - I| ~ 1e-16) stays taut, whatever its sign.
  for (const SymmetricTensor<2, 2> &dC : {sym(-3e-16, -3e-16, 0), sym(2e-16, -4e-16, 1e-16), sym(-1e-15, 0, 0)})
    EXPECT_EQ(tf.state(dealii::unit_symmetric_tensor<2>() + dC), WrinklingState::taut);
}

// Uniaxial tension l1 = 1.2 with l2 = 0.8 < l1^-1/2 = 0.913: the relaxed stress is the
// uniaxial S11 = mu (1 - l1^-3), S22 = 0 (exactly without regularisation); regularised, the
// minor stress is eps times the neo-Hookean's.  The same after rotating the frame.
TEST(TensionField, WrinkledStateIsUniaxialTension) {
  const double l1 = 1.2, l2 = 0.8, eps = TensionFieldNeoHookeanMembrane::default_regularisation;
  const SymmetricTensor<2, 2> C = sym(l1 * l1, l2 * l2, 0.0);
  const NeoHookeanMembrane nh(mu_latex);
  const TensionFieldNeoHookeanMembrane relaxed(mu_latex, 0.0), tf(mu_latex);
  ASSERT_EQ(tf.state(C), WrinklingState::wrinkled);
  const double S11 = mu_latex * (1.0 - std::pow(l1, -3.0));
  const SymmetricTensor<2, 2> S0 = relaxed.evaluate(C).stress, S = tf.evaluate(C).stress, Snh = nh.evaluate(C).stress;
  EXPECT_NEAR(S0[0][0], S11, 1e-14 * S11);
  EXPECT_LE(std::abs(S0[1][1]), 1e-14 * S11); // round-off of P1 = I/2 + (C - m I)/2d
  EXPECT_LE(std::abs(S0[0][1]), 1e-14 * S11);
  EXPECT_NEAR(S[0][0], (1 - eps) * S11 + eps * Snh[0][0], 1e-14 * S11);
  EXPECT_NEAR(S[1][1], eps * Snh[1][1], 1e-14 * S11);
  std::printf("wrinkled l1 = %.1f, l2 = %.1f: S11 = %.6e Pa (uniaxial %.6e), S22 = %.3e Pa regularised "
              "(plain neo-Hookean %.3e Pa)\n", l1, l2, S[0][0], S11, S[1][1], Snh[1][1]);
  // Energy and thickness of the uniaxial strip: W_u = mu/2 (l1^2 + 2/l1 - 3), l3 = l1^-1/2.
  EXPECT_NEAR(relaxed.energy_density(C), 0.5 * mu_latex * (l1 * l1 + 2 / l1 - 3), 1e-14 * mu_latex);
  EXPECT_NEAR(tf.thickness_stretch(C), 1 / std::sqrt(l1), 1e-15);
  // In a rotated frame: sigma n1 (x) n1, n1 at the rotation angle.
  const double angle = 0.7;
  const SymmetricTensor<2, 2> Sr = relaxed.evaluate(rotated(C, angle)).stress;
  EXPECT_LT((Sr - rotated(sym(S11, 0, 0), angle)).norm(), 1e-14 * S11);
}

// Slack (l1 <= 1): no stress and no stiffness without regularisation, eps times the
// neo-Hookean's with it; the thickness is the reference one.
TEST(TensionField, SlackStateIsStressFree) {
  const NeoHookeanMembrane nh(mu_latex);
  const TensionFieldNeoHookeanMembrane relaxed(mu_latex, 0.0), tf(mu_latex);
  const double eps = TensionFieldNeoHookeanMembrane::default_regularisation;
  ASSERT_EQ(tf.state(C_slack), WrinklingState::slack);
  const MaterialResponse r0 = relaxed.evaluate(C_slack), r = tf.evaluate(C_slack), n = nh.evaluate(C_slack);
  EXPECT_EQ(r0.stress.norm(), 0.0);
  EXPECT_EQ(r0.tangent.norm(), 0.0);
  EXPECT_EQ(relaxed.energy_density(C_slack), 0.0);
  EXPECT_LT((r.stress - eps * n.stress).norm(), 1e-15 * n.stress.norm());
  EXPECT_LT((r.tangent - eps * n.tangent).norm(), 1e-15 * n.tangent.norm());
  EXPECT_EQ(tf.thickness_stretch(C_slack), 1.0);
  std::printf("slack C = (0.9, 0.7, 0.1): |S| = %.3e Pa regularised, plain neo-Hookean %.3e Pa\n", r.stress.norm(),
              n.stress.norm());
}

// CC = 2 dS/dC and S = 2 dW/dC by central differences in every state, with and without
// regularisation; the wrinkled state exercises the eigenprojection derivative.  h = 1e-6:
// truncation h^2/6 |d3S| ~ 1e-12 |S|, round-off 1e-16 |S| / h ~ 1e-10 |S| <= 1e-10 mu; the
// bound 1e-7 relative plus 1e-9 mu (for components whose exact value is 0, e.g. across the
// wrinkles without regularisation) leaves a margin of 10..1e3 and would still catch a missing
// eigenprojection term (its size is ~0.3 of the tangent here).
TEST(TensionField, TangentAndStressMatchFiniteDifferences) {
  const double h = 1e-6;
  double worst = 0.0;
  for (const double eps : {0.0, TensionFieldNeoHookeanMembrane::default_regularisation}) {
    const TensionFieldNeoHookeanMembrane tf(mu_latex, eps);
    for (const SymmetricTensor<2, 2> &C0 : {C_wrinkled, C_taut, C_slack, sym(1.44, 0.7, 0.0)})
      for (const double angle : {0.0, 0.4, 1.9}) {
        const SymmetricTensor<2, 2> C = rotated(C0, angle);
        const MaterialResponse r = tf.evaluate(C);
        for (const SymmetricTensor<2, 2> &dC : {sym(1, 0, 0), sym(0, 1, 0), sym(0, 0, 1), sym(0.3, -0.7, 0.5)}) {
          ASSERT_EQ(tf.state(C + h * dC), tf.state(C - h * dC));
          const SymmetricTensor<2, 2> fd = (tf.evaluate(C + h * dC).stress - tf.evaluate(C - h * dC).stress) / (2 * h);
          const SymmetricTensor<2, 2> exact = 0.5 * (r.tangent * dC);
          EXPECT_LE((fd - exact).norm(), 1e-7 * exact.norm() + 1e-9 * mu_latex);
          worst = std::max(worst, (fd - exact).norm() / r.tangent.norm());
          const double dW = (tf.energy_density(C + h * dC) - tf.energy_density(C - h * dC)) / (2 * h);
          EXPECT_NEAR(dW, 0.5 * (r.stress * dC), 1e-7 * r.stress.norm() + 1e-9 * mu_latex);
        }
      }
  }
  std::printf("tension field: max |CC dC/2 - FD| / |CC| = %.2e over taut, wrinkled and slack states\n", worst);
}

// W_rel is C1: across the taut/wrinkled boundary c2 = c1^-1/2 (at c1 = 1.3) and the
// wrinkled/slack boundary c1 = 1 (at c2 = 0.8), between states a, b delta = 1e-6 either side,
// the stress differs by O(mu delta), and the energy difference is the trapezoidal integral of
// dW = S : dC / 2 up to O(mu delta^2) (the tangent may jump, the stress may not).  The bounds
// 10 mu delta and 10 mu delta^2 are what C1 allows; a jump in W or S would exceed them by
// orders of magnitude.
TEST(TensionField, EnergyAndStressContinuousAcrossStates) {
  const TensionFieldNeoHookeanMembrane tf(mu_latex);
  const double delta = 1e-6, c1 = 1.3, c2 = 1 / std::sqrt(c1);
  for (const double angle : {0.0, 0.9}) {
    const SymmetricTensor<2, 2> pairs[2][2] = {
        {rotated(sym(c1, c2 + delta, 0), angle), rotated(sym(c1, c2 - delta, 0), angle)},
        {rotated(sym(1 + delta, 0.8, 0), angle), rotated(sym(1 - delta, 0.8, 0), angle)}};
    const WrinklingState expected[2][2] = {{WrinklingState::taut, WrinklingState::wrinkled},
                                           {WrinklingState::wrinkled, WrinklingState::slack}};
    for (unsigned int k = 0; k < 2; ++k) {
      const SymmetricTensor<2, 2> &a = pairs[k][0], &b = pairs[k][1];
      ASSERT_EQ(tf.state(a), expected[k][0]);
      ASSERT_EQ(tf.state(b), expected[k][1]);
      const SymmetricTensor<2, 2> Sa = tf.evaluate(a).stress, Sb = tf.evaluate(b).stress;
      const double dW = std::abs(tf.energy_density(a) - tf.energy_density(b) - 0.25 * ((Sa + Sb) * (a - b)));
      const double dS = (Sa - Sb).norm();
      const double dl3 = std::abs(tf.thickness_stretch(a) - tf.thickness_stretch(b));
      std::printf("%s boundary: energy gap %.2e J/m^3 (mu delta^2 = %.2e), |dS| = %.2e Pa (mu delta = %.2e), "
                  "|dl3| = %.1e\n",
                  k == 0 ? "taut/wrinkled" : "wrinkled/slack", dW, mu_latex * delta * delta, dS, mu_latex * delta, dl3);
      EXPECT_LT(dW, 10 * mu_latex * delta * delta);
      EXPECT_LT(dS, 10 * mu_latex * delta);
      EXPECT_LT(dl3, 10 * delta);
    }
  }
}

// Isotropy: S(Q C Q^T) = Q S(C) Q^T and CC(Q C Q^T) : (Q dC Q^T) = Q (CC(C) : dC) Q^T, to
// round-off (1e-13 relative: the eigen-decomposition in the rotated frame is recomputed).
TEST(TensionField, FrameInvariance) {
  const TensionFieldNeoHookeanMembrane tf(mu_latex);
  const SymmetricTensor<2, 2> dC = sym(0.3, -0.7, 0.5);
  for (const SymmetricTensor<2, 2> &C : {C_wrinkled, C_taut, C_slack})
    for (const double angle : {0.3, 1.2, 2.8}) {
      const MaterialResponse r = tf.evaluate(C), q = tf.evaluate(rotated(C, angle));
      EXPECT_EQ(tf.state(C), tf.state(rotated(C, angle)));
      EXPECT_LT((q.stress - rotated(r.stress, angle)).norm(), 1e-13 * r.stress.norm());
      const SymmetricTensor<2, 2> a = q.tangent * rotated(dC, angle), b = rotated(r.tangent * dC, angle);
      EXPECT_LT((a - b).norm(), 1e-13 * b.norm());
      EXPECT_NEAR(tf.energy_density(rotated(C, angle)), tf.energy_density(C), 1e-13 * std::abs(tf.energy_density(C)));
    }
}

// ------------------------------------------------------------------------- parameters
TEST(MembraneParameters, BadInputNamesParameterAndRange) {
  MembraneParameters p = scenes::tube(4, 4, 2, 1, EdgeCondition::sealed);
  p.mesh.radius = -1;
  expect_input_error([&] { Membrane m(p); }, {"Membrane/Mesh/Radius", "-1", "> 0"});
  p = scenes::tube(1, 2, 2, 1, EdgeCondition::sealed);
  expect_input_error([&] { Membrane m(p); }, {"Membrane/Mesh/Cells around", ">= 4"});
  p = scenes::tube(4, 4, 2, 3, EdgeCondition::sealed);
  expect_input_error([&] { Membrane m(p); }, {"Membrane/Mesh/Polynomial degree", "1 or 2"});
  p = scenes::tube(4, 4, 2, 1, EdgeCondition::sealed);
  p.material.thickness = 0;
  expect_input_error([&] { Membrane m(p); }, {"Membrane/Material/Thickness", "> 0"});
  p = scenes::tube(4, 4, 2, 1, EdgeCondition::sealed);
  p.newton.relative_tolerance = 2;
  expect_input_error([&] { p.validate(); }, {"Membrane/Newton/Relative tolerance", "(0, 1)"});
  p.newton.relative_tolerance = 1e-10;
  p.explicit_dynamics.safety_factor = 1.5;
  expect_input_error([&] { p.validate(); }, {"Membrane/Explicit dynamics/Time step safety factor", "(0, 1]"});

  Membrane m(scenes::tube(4, 4, 2, 1, EdgeCondition::sealed));
  MembraneLoads loads;
  loads.point_forces.push_back({99, Point<2>(0.5, 0.5), Tensor<1, 3>()});
  expect_input_error([&] { m.set_loads(loads); }, {"point force cell index", "99", "< 8"});
}

TEST(MembraneParameters, ParameterHandlerRoundTrip) {
  dealii::ParameterHandler prm;
  MembraneParameters::declare_parameters(prm);
  prm.parse_input_from_string("subsection Membrane\n subsection Mesh\n  set Number of wedges = 6\n"
                              "  set Polynomial degree = 2\n end\n subsection Material\n"
                              "  set Model = St Venant-Kirchhoff\n end\n subsection Edges\n"
                              "  set Top = sliding radially\n end\nend\n");
  MembraneParameters p;
  p.parse_parameters(prm);
  EXPECT_EQ(p.mesh.n_wedges, 6u);
  EXPECT_EQ(p.mesh.degree, 2u);
  EXPECT_EQ(p.material.model, MaterialModel::st_venant_kirchhoff);
  EXPECT_EQ(p.edges.top, EdgeCondition::sliding_radially);
  EXPECT_EQ(p.edges.bottom, EdgeCondition::sealed);
  // The default membrane wrinkles: the tension-field neo-Hookean, through make_material.
  dealii::ParameterHandler defaults;
  MembraneParameters::declare_parameters(defaults);
  MembraneParameters d;
  d.parse_parameters(defaults);
  EXPECT_EQ(d.material.model, MaterialModel::tension_field_neo_hookean);
  EXPECT_NE(dynamic_cast<const TensionFieldNeoHookeanMembrane *>(make_material(d.material).get()), nullptr);
  prm.parse_input_from_string("subsection Membrane\n subsection Material\n set Model = neo-Hookean\n end\nend\n");
  p.parse_parameters(prm);
  EXPECT_EQ(p.material.model, MaterialModel::neo_hookean);
  // Out-of-range values are refused by the pattern, naming the entry.
  EXPECT_ANY_THROW(prm.parse_input_from_string("subsection Membrane\n subsection Mesh\n set Polynomial degree = 5\n end\nend\n"));
}

// ------------------------------------------------------------------------- constraints
// u(phi = theta) = R_z(theta) u(phi = 0) at every pair of edge nodes, to round-off, for a
// random field on the free dofs (sliding edges, so that corners carry the mixed constraint).
TEST(PeriodicConstraints, RotatedImageOfEveryEdgeNode) {
  for (unsigned int degree : {1u, 2u}) {
    Membrane m(scenes::tube(6, 3, 2, degree, EdgeCondition::sliding_radially));
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> U(-1, 1);
    Vector<double> u(m.n_dofs());
    for (auto &x : u)
      x = U(rng);
    m.homogeneous_constraints().distribute(u);
    const double theta = m.parameters().mesh.wedge_angle(), c = std::cos(theta), s = std::sin(theta);
    const auto &X = m.support_points();
    unsigned int pairs = 0;
    for (unsigned int cs = 0; cs < m.n_cells(); ++cs)
      for (unsigned int bs = 0; bs < m.nodes_per_cell(); ++bs) {
        const Point<3> &xs = X[m.dof(cs, bs, 0)];
        if (std::abs(std::atan2(xs[1], xs[0]) - theta) > 1e-9)
          continue;
        for (unsigned int cm = 0; cm < m.n_cells(); ++cm)
          for (unsigned int bm = 0; bm < m.nodes_per_cell(); ++bm) {
            const Point<3> &xm = X[m.dof(cm, bm, 0)];
            if (std::abs(xm[1]) > 1e-12 || std::abs(xm[2] - xs[2]) > 1e-12 || xm[0] < 0)
              continue;
            const double ux = u[m.dof(cm, bm, 0)], uy = u[m.dof(cm, bm, 1)];
            EXPECT_NEAR(u[m.dof(cs, bs, 0)], c * ux - s * uy, 1e-14);
            EXPECT_NEAR(u[m.dof(cs, bs, 1)], s * ux + c * uy, 1e-14);
            EXPECT_NEAR(u[m.dof(cs, bs, 2)], u[m.dof(cm, bm, 2)], 1e-14);
            ++pairs;
          }
      }
    // Nodes on the edge: (degree * n_z + 1), each seen from 1 or 2 cells and 1 or 2 masters.
    EXPECT_GE(pairs, degree * 2 + 1);
  }
}

// ---------------------------------------------------------------------------- geometry
// Undeformed: V = theta/2 R^2 H exactly (the integrand is constant on the exact cylinder),
// so 1e-10 relative only allows round-off.  Axial stretch u_z = eps z is represented exactly
// by the FE space: V (1 + eps) to the same tolerance.  A radial expansion lambda is not
// (e_r is not polynomial in phi): the error falls as the mesh is refined.
TEST(EnclosedVolume, UndeformedAndPrescribedDeformations) {
  for (unsigned int n : {1u, 4u, 12u})
    for (unsigned int degree : {1u, 2u}) {
      Membrane m(scenes::tube(n, n == 1 ? 6 : 3, 3, degree, EdgeCondition::free));
      const double R = m.parameters().mesh.radius, H = m.parameters().mesh.height;
      const double V0 = 0.5 * m.parameters().mesh.wedge_angle() * R * R * H;
      SurfaceQueries q(m);
      EXPECT_NEAR(q.enclosed_volume(), V0, 1e-10 * V0) << "n = " << n << ", degree " << degree;
      const double eps = 0.05;
      const auto &X = m.support_points();
      for (unsigned int i = 0; i < m.n_dofs(); i += 3)
        m.displacement()[i + 2] = eps * X[i][2];
      q.update();
      EXPECT_NEAR(q.enclosed_volume(), V0 * (1 + eps), 1e-10 * V0);
    }
  double previous_error = 0.0;
  for (unsigned int cells : {4u, 8u, 16u}) {
    Membrane m(scenes::tube(4, cells, 2, 1, EdgeCondition::free));
    const double lambda = 1.2;
    const auto &X = m.support_points();
    for (unsigned int i = 0; i < m.n_dofs(); i += 3) {
      m.displacement()[i] = (lambda - 1) * X[i][0];
      m.displacement()[i + 1] = (lambda - 1) * X[i][1];
    }
    SurfaceQueries q(m);
    const double R = m.parameters().mesh.radius, H = m.parameters().mesh.height;
    const double exact = 0.5 * m.parameters().mesh.wedge_angle() * lambda * lambda * R * R * H;
    const double error = std::abs(q.enclosed_volume() - exact) / exact;
    std::printf("radial expansion, Q1, %2u cells per 90 deg: volume error %.3e\n", cells, error);
    EXPECT_LT(error, 2e-2);
    if (previous_error > 0.0) { // O(h^2): the interpolation error of u_r between the nodes
      EXPECT_GT(previous_error / error, 3.5);
    }
    previous_error = error;
  }
}

// The query evaluator (manifold chart + FE shape functions) places points and tangents where
// the assembly's MappingManifold does: to round-off, at every quadrature point.
TEST(SurfaceQueries, PositionsMatchTheAssemblyGeometry) {
  Membrane m(scenes::tube(4, 3, 2, 2, EdgeCondition::free));
  scenes::deform(m, 0.1);
  SurfaceQueries q(m);
  const dealii::QGauss<2> quadrature(3);
  double area = 0.0;
  for (unsigned int c = 0; c < m.n_cells(); ++c)
    for (unsigned int k = 0; k < quadrature.size(); ++k) {
      const QuadraturePointData &d = m.quadrature_data(c, k);
      area += d.JxW;
      const SurfacePoint s = q.evaluate(c, quadrature.point(k));
      // Positions: reference point plus the interpolated displacement.
      Tensor<1, 3> u;
      for (unsigned int b = 0; b < m.nodes_per_cell(); ++b)
        for (unsigned int i = 0; i < 3; ++i)
          u[i] += m.fe().base_element(0).shape_value(b, quadrature.point(k)) * m.displacement()[m.dof(c, b, i)];
      EXPECT_LT(s.position.distance(d.X + u), 1e-14);
      // Tangents against central differences of the positions (h = 1e-6: error ~1e-12 m).
      for (unsigned int a = 0; a < 2; ++a) {
        Point<2> xp = quadrature.point(k), xm = xp;
        xp[a] += 1e-6;
        xm[a] -= 1e-6;
        const Tensor<1, 3> fd = (q.position(c, xp) - q.position(c, xm)) / 2e-6;
        EXPECT_LT((fd - s.tangent[a]).norm(), 1e-7 * s.tangent[a].norm());
      }
    }
  // The assembly's reference area is the exact theta R H.
  const double R = m.parameters().mesh.radius, H = m.parameters().mesh.height;
  EXPECT_NEAR(area, m.parameters().mesh.wedge_angle() * R * H, 1e-13 * R * H);
}

// The hierarchy returns the same closest point as a brute-force loop over all cells, and no
// point of a dense sampling of the surface is closer (the local solver finds the minimum).
TEST(SurfaceQueries, ClosestPointMatchesBruteForce) {
  Membrane m(scenes::tube(4, 6, 6, 2, EdgeCondition::free));
  scenes::deform(m, 0.1);
  SurfaceQueries q(m);
  q.update();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0, 1);
  const double R = 0.05, H = 0.04;
  for (int k = 0; k < 100; ++k) {
    const double r = R * (0.8 + 0.5 * U(rng)), phi = 0.5 * scenes::pi * U(rng), z = H * (1.2 * U(rng) - 0.1);
    const Point<3> p(r * std::cos(phi), r * std::sin(phi), z);
    const ClosestPoint fast = q.closest_point(p);
    double brute = std::numeric_limits<double>::infinity();
    for (unsigned int c = 0; c < m.n_cells(); ++c)
      brute = std::min(brute, q.closest_point_in_cell(c, p).distance);
    EXPECT_NEAR(fast.distance, brute, 1e-12);
    EXPECT_NEAR(fast.distance, p.distance(fast.point), 1e-15);
    // Dense sampling: within the sampling resolution, nothing closer.
    double sampled = std::numeric_limits<double>::infinity();
    for (unsigned int c = 0; c < m.n_cells(); ++c)
      for (int i = 0; i <= 10; ++i)
        for (int j = 0; j <= 10; ++j)
          sampled = std::min(sampled, p.distance(q.position(c, Point<2>(0.1 * i, 0.1 * j))));
    EXPECT_LE(fast.distance, sampled + 1e-12);
  }
  // Broad phase: the cell of the closest point is among the cells near the query point.
  const Point<3> p(0.06, 0.02, 0.02);
  const ClosestPoint cp = q.closest_point(p);
  const auto near = q.cells_near(p, cp.distance * 1.01);
  EXPECT_NE(std::find(near.begin(), near.end(), cp.cell), near.end());
  EXPECT_GT(cp.signed_distance, 0.0); // outside the bulged membrane
}

// ------------------------------------------------------------------------ point forces
// f_I = N_I(xi) F: sum f_I = F (partition of unity) and sum x_I x f_I = x_h(xi) x F, x_h the
// interpolated position; to round-off.  Through the periodic condensation (slave forces
// rotated onto masters) the axial force and the moment about the axis are preserved.
TEST(PointForces, ConserveForceAndMoment) {
  Membrane m(scenes::tube(4, 3, 3, 2, EdgeCondition::free));
  scenes::deform(m, 0.05);
  const auto &X = m.support_points();
  const Vector<double> &u = m.displacement();
  const PointForce pf{5, Point<2>(0.3, 0.8), Tensor<1, 3>({1.5, -2.0, 0.7})};
  Vector<double> f(m.n_dofs());
  m.add_point_force(pf, f);
  Tensor<1, 3> total, moment, x_h;
  for (unsigned int b = 0; b < m.nodes_per_cell(); ++b) {
    Tensor<1, 3> fb, xb;
    for (unsigned int i = 0; i < 3; ++i) {
      fb[i] = f[m.dof(pf.cell, b, i)];
      xb[i] = X[m.dof(pf.cell, b, i)][i] + u[m.dof(pf.cell, b, i)];
    }
    total += fb;
    moment += cross_product_3d(xb, fb);
    x_h += m.fe().base_element(0).shape_value(b, pf.xi) * xb;
  }
  EXPECT_LT((total - pf.force).norm(), 1e-15 * pf.force.norm());
  EXPECT_LT((moment - cross_product_3d(x_h, pf.force)).norm(), 1e-15 * 0.1 * pf.force.norm());

  // Condensed residual of the point force alone (stress-free state, no pressure): a force on
  // the phi = theta edge lands, rotated, on the phi = 0 edge.
  Membrane w(scenes::tube(4, 3, 3, 1, EdgeCondition::free));
  MembraneLoads loads;
  loads.point_forces.push_back({2, Point<2>(1.0, 0.4), Tensor<1, 3>({0.3, 1.1, -0.4})});
  w.set_loads(loads);
  Vector<double> r;
  w.assemble_residual(w.displacement(), r);
  double Fz = 0.0, Mz = 0.0;
  for (unsigned int i = 0; i < w.n_dofs(); i += 3) {
    Fz += r[i + 2];
    Mz += w.support_points()[i][0] * r[i + 1] - w.support_points()[i][1] * r[i];
  }
  SurfaceQueries q(w);
  const Point<3> x = q.position(2, Point<2>(1.0, 0.4));
  EXPECT_NEAR(Fz, 0.4, 1e-15);
  EXPECT_NEAR(Mz, -(x[0] * 1.1 - x[1] * 0.3), 1e-16);
}

// ------------------------------------------------------------ tangent and Newton rate
// K v against the central difference (r(u + h v) - r(u - h v)) / 2h at a strongly deformed
// state with follower pressure, on a periodic wedge, for every material.  The difference
// quotient has truncation error ~h^2 |r'''| ~ 1e-10 relative; 1e-6 is far above it and far
// below the O(1) error of a wrong tangent term.  The
// state (bulge, twist, and the platens holding u_z = 0 against the field's 3% stretch) is taut
// at some quadrature points and wrinkled at others (counted below for the tension field).
TEST(MembraneTangent, MatchesFiniteDifferences) {
  using Case = std::pair<MaterialModel, const char *>;
  for (const auto &[model, name] : {Case{MaterialModel::tension_field_neo_hookean, "tension-field neo-Hookean"},
                                    Case{MaterialModel::neo_hookean, "neo-Hookean"},
                                    Case{MaterialModel::st_venant_kirchhoff, "St Venant-Kirchhoff"}}) {
    MembraneParameters p = scenes::tube(4, 3, 3, 2, EdgeCondition::sliding_radially);
    p.material.model = model;
    Membrane m(p);
    scenes::deform(m, 0.15);
    if (model == MaterialModel::tension_field_neo_hookean) {
      const auto &tf = dynamic_cast<const TensionFieldNeoHookeanMembrane &>(m.material());
      Vector<double> r;
      m.assemble_residual(m.displacement(), r);
      unsigned int count[3] = {0, 0, 0};
      for (unsigned int c = 0; c < m.n_cells(); ++c)
        for (unsigned int q = 0; q < m.quadrature_points_per_cell(); ++q)
          ++count[static_cast<int>(tf.state(m.quadrature_data(c, q).C))];
      std::printf("tension field: %u taut, %u wrinkled, %u slack quadrature points\n", count[0], count[1], count[2]);
      EXPECT_GT(count[static_cast<int>(WrinklingState::wrinkled)], 0u);
    }
    MembraneLoads loads;
    loads.pressure = -20e3; // 20 kPa internal, deliberately large: the pressure terms count
    m.set_loads(loads);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> U(-1, 1);
    Vector<double> v(m.n_dofs());
    for (auto &x : v)
      x = U(rng) * 1e-3;
    m.homogeneous_constraints().distribute(v);
    dealii::SparseMatrix<double> K(m.sparsity_pattern());
    Vector<double> r, rp, rm, Kv(m.n_dofs());
    const Vector<double> u = m.displacement();
    m.assemble_system(u, K, r);
    K.vmult(Kv, v);
    const double h = 1e-4;
    Vector<double> up = u, um = u;
    up.add(h, v);
    um.add(-h, v);
    m.assemble_residual(up, rp);
    m.assemble_residual(um, rm);
    double err = 0.0, ref = 0.0;
    for (unsigned int i = 0; i < m.n_dofs(); ++i) {
      if (m.homogeneous_constraints().is_constrained(i))
        continue;
      const double fd = (rp[i] - rm[i]) / (2 * h);
      err = std::max(err, std::abs(fd - Kv[i]));
      ref = std::max(ref, std::abs(Kv[i]));
    }
    std::printf("tangent vs finite differences (%s): max |K v - FD| / max |K v| = %.2e\n", name, err / ref);
    EXPECT_LT(err, 1e-6 * ref);
  }
}

// The tangent's cell loop on 2 threads (Membrane::set_threads) gives the matrix and residual of
// 1 thread bit for bit (each cell's matrix is computed alone; they are distributed in cell
// order), here on a deformed neo-Hookean Q2 wedge under pressure with springs and point forces
// in several cells.  The springs are seen (the tangent differs without them), so a threaded loop that
// dropped a cell's point loads would fail.  A material breakdown in the threaded loop reaches
// the caller as on one thread (an exception leaving an OpenMP region would terminate).
TEST(MembraneTangent, ThreadedAssemblyIsTheSerialOne) {
  MembraneParameters p = scenes::tube(4, 3, 3, 2, EdgeCondition::sliding_radially);
  p.material.model = MaterialModel::neo_hookean; // (the tension field takes a collapsed cell as slack)
  Membrane m(p);
  scenes::deform(m, 0.1);
  MembraneLoads loads;
  loads.pressure = 80e3;
  for (unsigned int c = 0; c < m.n_cells(); c += 2) {
    PointSpring s{c, Point<2>(0.25, 0.7), Tensor<2, 3>(), Tensor<1, 3>({1e-4, 0.0, -2e-4})};
    for (unsigned int i = 0; i < 3; ++i)
      s.stiffness[i][i] = 1e4 * (1 + i + c);
    loads.springs.push_back(s);
    loads.point_forces.push_back({c, Point<2>(0.6, 0.1), Tensor<1, 3>({0.2, -0.1, 0.3 * c})});
  }
  const auto assembled = [&](unsigned int threads, const MembraneLoads &l, dealii::SparseMatrix<double> &K,
                             Vector<double> &r) {
    m.set_threads(threads);
    m.set_loads(l);
    K.reinit(m.sparsity_pattern());
    m.assemble_system(m.displacement(), K, r);
  };
  dealii::SparseMatrix<double> K1, K2, K0;
  Vector<double> r1, r2, r0;
  assembled(1, loads, K1, r1);
  assembled(2, loads, K2, r2);
  MembraneLoads pressure_only;
  pressure_only.pressure = loads.pressure;
  assembled(2, pressure_only, K0, r0);
  std::size_t entries = 0, spring_entries = 0;
  for (auto a = K1.begin(), b = K2.begin(), c = K0.begin(); a != K1.end(); ++a, ++b, ++c, ++entries) {
    EXPECT_EQ(a->value(), b->value()) << "row " << a->row() << " column " << a->column();
    spring_entries += a->value() != c->value();
  }
  EXPECT_GT(entries, 1000u);
  EXPECT_GT(spring_entries, 100u);
  for (unsigned int i = 0; i < m.n_dofs(); ++i)
    EXPECT_EQ(r1[i], r2[i]) << "dof " << i;
  // A state no longer finite in cell 5 (det C = NaN there).
  m.displacement()[m.dof(5, 4, 1)] = std::numeric_limits<double>::quiet_NaN();
  for (const unsigned int threads : {1u, 2u}) {
    m.set_threads(threads);
    EXPECT_THROW(m.assemble_system(m.displacement(), K1, r1), MaterialBreakdown) << threads << " threads";
  }
}

// Newton converges quadratically: with e_k = |r_k|, log(e_{k+1}/e_k) / log(e_k/e_{k-1}) -> 2.
// The rate is taken over the iterations above the round-off floor (1e-13 |r_0|).
TEST(MembraneNewton, ConvergesQuadraticallyWithFollowerPressure) {
  MembraneParameters p = scenes::tube(4, 4, 6, 2, EdgeCondition::sealed);
  p.newton.relative_tolerance = 1e-13;
  Membrane m(p);
  QuasiStaticSolver solver(m, p.newton);
  MembraneLoads loads;
  loads.pressure = -scenes::inflation_pressure(p, 1.15);
  loads.top_displacement = 0.002;
  const NewtonReport report = solver.solve(loads);
  const auto &e = report.residual_norms;
  std::printf("Newton residuals (N):");
  for (double x : e)
    std::printf(" %.3e", x);
  std::printf("\n");
  double best_rate = 0.0;
  for (std::size_t k = 1; k + 1 < e.size(); ++k)
    if (e[k + 1] > 1e-13 * e[0] && e[k] < 0.1 * e[0]) {
      const double rate = std::log(e[k + 1] / e[k]) / std::log(e[k] / e[k - 1]);
      std::printf("  rate at iteration %zu: %.2f\n", k + 1, rate);
      best_rate = std::max(best_rate, rate);
    }
  EXPECT_GT(best_rate, 1.8);
  EXPECT_LE(e.back(), 1e-13 * e.front() + p.newton.absolute_tolerance);
}

// Hitting the iteration limit is an error naming the parameter, never "converged".
TEST(MembraneNewton, IterationLimitIsAnError) {
  MembraneParameters p = scenes::tube(4, 3, 3, 1, EdgeCondition::sealed);
  p.newton.max_iterations = 2;
  Membrane m(p);
  QuasiStaticSolver solver(m, p.newton);
  MembraneLoads loads;
  loads.pressure = -scenes::inflation_pressure(p, 1.4);
  try {
    solver.solve(loads);
    ADD_FAILURE() << "expected ConvergenceError";
  } catch (const ConvergenceError &e) {
    EXPECT_NE(std::string(e.what()).find("Membrane/Newton/Maximum iterations"), std::string::npos) << e.what();
  }
  EXPECT_EQ(m.loads().pressure, 0.0); // left at the last converged state
}

// ------------------------------------------------------------------ wrinkling sleeve
namespace {
struct SleeveResult {
  bool converged = false;
  std::string error;
  unsigned int iterations = 0, wrinkled = 0, slack = 0, points = 0;
  double min_stress = 0.0;   ///< most compressive principal S over the quadrature points (Pa)
  double excess = 0.0;       ///< max over the points of (eps |S2_nh| - |S2|)^- : compression beyond eps
};

/// The quarter sleeve (R = 50 mm, H = 40 mm, sealed), inflated by the net pressure p
/// (p < 0: the specimen's outward support exceeds the vacuum), its top platen moved by w,
/// in `steps` load steps; the principal stresses at every quadrature point afterwards.
SleeveResult shorten_sleeve(MaterialModel model, double p, double w, unsigned int steps) {
  MembraneParameters prm = scenes::tube(4, 4, 8, 2, EdgeCondition::sealed);
  prm.material.model = model;
  prm.newton.load_steps = steps;
  Membrane m(prm);
  QuasiStaticSolver solver(m, prm.newton);
  MembraneLoads loads;
  loads.pressure = p;
  loads.top_displacement = w;
  SleeveResult r;
  try {
    r.iterations = solver.solve(loads).iterations;
    r.converged = true;
  } catch (const ConvergenceError &e) {
    r.error = e.what();
    return r;
  }
  const double mu = prm.material.shear_modulus(), eps = TensionFieldNeoHookeanMembrane::default_regularisation;
  const NeoHookeanMembrane nh(mu);
  const TensionFieldNeoHookeanMembrane tf(mu);
  for (unsigned int c = 0; c < m.n_cells(); ++c)
    for (unsigned int q = 0; q < m.quadrature_points_per_cell(); ++q) {
      const QuadraturePointData &d = m.quadrature_data(c, q);
      const double s2 = minor_principal(d.S), s2_nh = minor_principal(nh.evaluate(d.C).stress);
      r.min_stress = std::min(r.min_stress, s2);
      r.excess = std::max(r.excess, eps * std::min(0.0, s2_nh) - s2);
      r.wrinkled += tf.state(d.C) == WrinklingState::wrinkled;
      r.slack += tf.state(d.C) == WrinklingState::slack;
      ++r.points;
    }
  return r;
}
} // namespace

// The sleeve shortened by 10% of H in 10 load steps, under the vacuum with nothing inside
// (external 500 Pa: it sags inward, hoop compressed) and slightly inflated (hoop stretch 1.02
// for a fixed length: the bulging specimen's support), where l_z < l_phi^-1/2 near the
// platens.  The plain neo-Hookean's Newton fails (it carries compression and, without bending
// stiffness, has no stable compressed state); the tension field converges, wrinkles, and no
// quadrature point carries more compression than the regularisation's eps |S2_neo-Hookean|
// (+ 1e-12 mu: the taut tolerance).
TEST(TensionField, ShortenedSleeveWrinklesInsteadOfCompressing) {
  const MembraneParameters prm = scenes::tube(4, 4, 8, 2, EdgeCondition::sealed);
  const double mu = prm.material.shear_modulus(), H = prm.mesh.height;
  for (const double p : {500.0, -scenes::inflation_pressure(prm, 1.02)}) {
    const SleeveResult tf = shorten_sleeve(MaterialModel::tension_field_neo_hookean, p, -0.1 * H, 10);
    const SleeveResult nh = shorten_sleeve(MaterialModel::neo_hookean, p, -0.1 * H, 10);
    for (const auto &[name, r] : {std::pair<const char *, const SleeveResult &>{"tension field", tf},
                                  std::pair<const char *, const SleeveResult &>{"neo-Hookean", nh}})
      std::printf("sleeve p = %.0f Pa, shortened 10%%, %s: %s, %u Newton iterations; %u wrinkled, %u slack of %u "
                  "points; min principal S = %.3e mu; compression beyond eps |S2_nh|: %.2e mu %s\n",
                  p, name, r.converged ? "converged" : "FAILED", r.iterations, r.wrinkled, r.slack, r.points,
                  r.min_stress / mu, r.excess / mu, r.error.c_str());
    ASSERT_TRUE(tf.converged) << tf.error;
    EXPECT_GT(tf.wrinkled, 0u);
    EXPECT_LE(tf.excess, 1e-12 * mu);
    // The scene does compress the plain neo-Hookean (or defeats its Newton iteration).
    EXPECT_TRUE(!nh.converged || nh.min_stress < -1e-2 * mu);
  }
}

// ------------------------------------------------------------------ the membrane's axial load
// ASTM D4767's membrane correction, Delta sigma_1 = 4 E_m t_m eps_a / D, models the membrane as
// a shell that shortens with the specimen and carries compression.  A St Venant-Kirchhoff sleeve
// with nu = 0 shortened by eps with its edges sealed is exactly that shell (uniaxial, no hoop
// strain, it stays a cylinder): each edge takes F = E t eps (theta R) (1 - 1.5 eps), the
// Green strain's (-eps + eps^2/2) times the stretch 1 - eps: 0.15% below Hooke at eps = 1e-3,
// hence 0.5%.  Over the wedge's cross-section theta R^2 / 2 that is 4 E t eps / D.  The
// tension-field sleeve (the default latex) wrinkles instead: its regularisation keeps 1e-3 of
// the taut stiffness, so it carries well under 1% of the correction, which therefore does not
// apply to it as it stands.
TEST(MembraneAxialForce, CompressionShellCarriesTheAstmCorrection) {
  const double eps = 1e-3;
  for (const MaterialModel model : {MaterialModel::st_venant_kirchhoff, MaterialModel::tension_field_neo_hookean}) {
    MembraneParameters p = scenes::tube(4, 4, 6, 1, EdgeCondition::sealed);
    p.material.model = model;
    p.material.poissons_ratio = 0.0;
    Membrane m(p);
    QuasiStaticSolver solver(m, p.newton);
    MembraneLoads loads;
    loads.top_displacement = -eps * p.mesh.height;
    solver.solve(loads);
    const double R = p.mesh.radius, theta = 2.0 * scenes::pi / p.mesh.n_wedges;
    const double E = p.material.youngs_modulus, t = p.material.thickness;
    const double top = m.edge_axial_force(m.displacement(), true), bottom = m.edge_axial_force(m.displacement(), false);
    const double astm = 4.0 * E * t * eps / (2.0 * R), stress = top / (0.5 * theta * R * R);
    std::printf("%s sleeve shortened by %.0e: edge forces %.6e / %.6e N, membrane axial stress %.2f Pa, ASTM "
                "4 E t eps / D = %.2f Pa\n",
                model == MaterialModel::st_venant_kirchhoff ? "St Venant-Kirchhoff (nu = 0)" : "tension-field",
                eps, top, bottom, stress, astm);
    if (model == MaterialModel::st_venant_kirchhoff) {
      EXPECT_NEAR(top / (E * t * eps * theta * R), 1.0, 5e-3);
      EXPECT_NEAR(stress / astm, 1.0, 5e-3);
      EXPECT_NEAR(bottom, top, 1e-9 * top); // the shell in balance: what one platen gives, the other takes
    } else {
      EXPECT_LT(std::abs(stress), 1e-2 * astm);
    }
  }
}
