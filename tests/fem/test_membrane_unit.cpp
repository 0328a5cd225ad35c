// Unit tests of the membrane module against exact results: material tangents, parameter
// errors, constraints, geometry (volume, positions, closest point), force distribution, the
// consistent tangent and Newton's quadratic convergence.
#include "fem/fem_error.h"
#include "fem/membrane.h"
#include "fem/membrane_material.h"
#include "fem/neo_hookean_membrane.h"
#include "fem/quasi_static_solver.h"
#include "fem/st_venant_kirchhoff_membrane.h"
#include "fem/surface_queries.h"
#include "membrane_scenes.h"

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/lac/sparse_matrix.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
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
// state with follower pressure, on a periodic wedge, for both materials.  The difference
// quotient has truncation error ~h^2 |r'''| ~ 1e-10 relative; 1e-6 is the bound.
TEST(MembraneTangent, MatchesFiniteDifferences) {
  for (MaterialModel model : {MaterialModel::neo_hookean, MaterialModel::st_venant_kirchhoff}) {
    MembraneParameters p = scenes::tube(4, 3, 3, 2, EdgeCondition::sliding_radially);
    p.material.model = model;
    Membrane m(p);
    scenes::deform(m, 0.15);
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
    std::printf("tangent vs finite differences (%s): max |K v - FD| / max |K v| = %.2e\n",
                model == MaterialModel::neo_hookean ? "neo-Hookean" : "St Venant-Kirchhoff", err / ref);
    EXPECT_LT(err, 1e-6 * ref);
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
