// Validation of the membrane against the analytic inflated tube, the symmetry of the periodic
// wedge, and agreement of the quasi-static and explicit dynamic steppers.
#include "fem/solvers/explicit_dynamic_solver.h"
#include "fem/membrane/membrane.h"
#include "fem/output/membrane_fields.h"
#include "fem/output/membrane_output.h"
#include "fem/solvers/quasi_static_solver.h"
#include "fem/geometry/surface_queries.h"
#include "membrane_scenes.h"

#include <gtest/gtest.h>

#include <deal.II/base/quadrature_lib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace fem;
using dealii::Point;
using dealii::Vector;

namespace {
/// Inflates the tube to the analytic hoop stretch lambda (internal pressure, p < 0 external).
double inflate(Membrane &m, double lambda, unsigned int load_steps) {
  NewtonParameters newton = m.parameters().newton;
  newton.load_steps = load_steps;
  QuasiStaticSolver solver(m, newton);
  MembraneLoads loads;
  loads.pressure = -scenes::inflation_pressure(m.parameters(), lambda);
  solver.solve(loads);
  return scenes::mean_nodal_stretch(m);
}
} // namespace

// Long tube, ends sliding radially, fixed axially: p = (mu t0 / R0)(1 - lambda^-4).  The
// required accuracy is 0.5% up to lambda = 1.5 (Q2, 8 cells per quarter).  Refining Q1 reduces
// the error at the rate of the interpolation of the circle, h^2.
TEST(TubeInflation, HoopStretchMatchesAnalyticSolution) {
  for (double lambda : {1.1, 1.3, 1.5}) {
    Membrane m(scenes::tube(4, 8, 1, 2, EdgeCondition::sliding_radially));
    const double lh = inflate(m, lambda, lambda > 1.2 ? 4 : 1);
    const double error = std::abs(lh - lambda) / lambda;
    std::printf("Q2, 8 cells per 90 deg: lambda exact %.4f, FE %.6f, relative error %.2e\n", lambda, lh, error);
    EXPECT_LT(error, 5e-3);
  }
  std::vector<double> errors;
  for (unsigned int cells : {2u, 4u, 8u, 16u}) {
    Membrane m(scenes::tube(4, cells, 1, 1, EdgeCondition::sliding_radially));
    errors.push_back(std::abs(inflate(m, 1.5, 4) - 1.5) / 1.5);
    std::printf("Q1, %2u cells per 90 deg, lambda = 1.5: relative error %.3e", cells, errors.back());
    if (errors.size() > 1)
      std::printf(", rate %.2f", std::log2(errors[errors.size() - 2] / errors.back()));
    std::printf("\n");
  }
  for (std::size_t k = 1; k < errors.size(); ++k)
    EXPECT_NEAR(std::log2(errors[k - 1] / errors[k]), 2.0, 0.25);
}

// The wedges theta = 90 and 30 degrees with periodic edges reproduce the closed tube (n = 1)
// with the same cell size: the discrete problems are rotation-equivariant, so the solutions
// agree up to the Newton tolerance (1e-12 relative residual): 1e-8 relative in displacement.
// Sealed ends make the solution vary along z and along the edges, a sharper test than a
// uniform inflation; the sliding-ends tube of the analytic test is checked too.
TEST(PeriodicWedge, EqualsTheClosedTube) {
  for (EdgeCondition edges : {EdgeCondition::sliding_radially, EdgeCondition::sealed}) {
    MembraneParameters full_p = scenes::tube(1, 24, 4, 2, edges);
    full_p.newton.relative_tolerance = 1e-12;
    full_p.mesh.height = 0.08;
    Membrane full(full_p);
    inflate(full, 1.3, 4);
    for (unsigned int n : {4u, 12u}) {
      MembraneParameters p = full_p;
      p.mesh.n_wedges = n;
      p.mesh.cells_around = 24 / n;
      Membrane wedge(p);
      inflate(wedge, 1.3, 4);
      double diff = 0.0, scale = 0.0;
      unsigned int matched = 0;
      const auto &Xw = wedge.support_points();
      const auto &Xf = full.support_points();
      for (unsigned int i = 0; i < wedge.n_dofs(); i += 3)
        for (unsigned int j = 0; j < full.n_dofs(); j += 3)
          if (Xw[i].distance(Xf[j]) < 1e-12) {
            for (unsigned int k = 0; k < 3; ++k) {
              diff = std::max(diff, std::abs(wedge.displacement()[i + k] - full.displacement()[j + k]));
              scale = std::max(scale, std::abs(full.displacement()[j + k]));
            }
            ++matched;
          }
      std::printf("%s ends, wedge 360/%u vs closed tube: %u nodes, max |du| / max |u| = %.2e\n",
                  edges == EdgeCondition::sealed ? "sealed" : "sliding", n, matched, diff / scale);
      EXPECT_EQ(matched, wedge.n_dofs() / 3);
      EXPECT_LT(diff, 1e-8 * scale);
      // And the enclosed volume is the closed tube's divided by n.
      EXPECT_NEAR(SurfaceQueries(wedge).enclosed_volume() * n, SurfaceQueries(full).enclosed_volume(),
                  1e-9 * SurfaceQueries(full).enclosed_volume());
    }
  }
}

// Dynamic relaxation with the explicit stepper reaches the Newton equilibrium: sealed tube
// inflated to ~1.2, damping near critical for the fundamental mode.  The run stops when the
// out-of-balance force is 1e-6 of the initial one, which bounds the displacement error far
// below the required 0.1%.
TEST(ExplicitDynamics, ReachesTheQuasiStaticEquilibrium) {
  MembraneParameters p = scenes::tube(4, 4, 8, 1, EdgeCondition::sealed);
  MembraneLoads loads;
  loads.pressure = -scenes::inflation_pressure(p, 1.2);

  Membrane newton_m(p);
  QuasiStaticSolver(newton_m, p.newton).solve(loads);

  p.explicit_dynamics.mass_damping = 600.0; // 1/s
  Membrane m(p);
  m.set_loads(loads);
  ExplicitDynamicSolver explicit_solver(m, p.explicit_dynamics);
  std::printf("explicit: stable step %.3e s (critical %.3e s)\n", explicit_solver.time_step(),
              explicit_solver.critical_time_step());
  explicit_solver.advance(1);
  const double r0 = explicit_solver.residual_norm();
  unsigned int steps = 1;
  while (explicit_solver.residual_norm() > 1e-6 * r0 && steps < 200000) {
    explicit_solver.advance(100);
    steps += 100;
  }
  Vector<double> diff = m.displacement();
  diff -= newton_m.displacement();
  const double rel = diff.linfty_norm() / newton_m.displacement().linfty_norm();
  std::printf("explicit: %u steps to |r| = %.2e |r0|, t = %.3e s; max |u_explicit - u_newton| / max |u| = %.2e\n",
              steps, explicit_solver.residual_norm() / r0, explicit_solver.time(), rel);
  EXPECT_LT(explicit_solver.residual_norm(), 1e-6 * r0);
  EXPECT_LT(rel, 1e-3);
}

// A uniform pressure p of the specimen on the membrane, given as contact forces: point forces
// p n dA (outward, as the particles press) at the 4 x 4 Gauss points of every cell (an
// independent quadrature: the fields use degree + 1 points), spread to the nodes with the
// shape functions.  Every node then reads p, the seam's and the
// edges' nodes too (each carries its own side's share of the load).  The tolerance 1e-4: the
// two quadratures of N_I n dA on the 30 degree curved cells differ by 5.3e-5 (degree 1) and
// 1.3e-5 (degree 2); the node's normal averaged instead (|n_I| / a_I) reads 2% low there, a
// node's cells missed half or twice.
TEST(MembraneOutput, ContactPressureOfUniformContactForcesIsThePressure) {
  for (const unsigned int degree : {1u, 2u}) {
    Membrane m(scenes::tube(4, 3, 3, degree, EdgeCondition::sealed));
    const double p = 80e3;
    Vector<double> forces(m.n_dofs());
    const dealii::QGauss<2> fine(4);
    for (unsigned int c = 0; c < m.n_cells(); ++c)
      for (unsigned int q = 0; q < fine.size(); ++q) {
        const ReferencePoint g = m.geometry().evaluate(c, fine.point(q));
        const dealii::Tensor<1, 3> n_dA = cross_product_3d(g.dX[0], g.dX[1]) * fine.weight(q);
        m.add_point_force(PointForce{c, fine.point(q), p * n_dA}, forces);
      }
    const MembraneFields f = membrane_fields(m, forces);
    double worst = 0.0;
    for (const double value : f.contact_pressure)
      worst = std::max(worst, std::abs(value / p - 1.0));
    std::printf("degree %u: %zu nodes, %zu quads, largest |p_I / p - 1| = %.2e\n", degree, f.position.size(),
                f.quads.size(), worst);
    EXPECT_LT(worst, 1e-4);
    EXPECT_EQ(f.quads.size(), m.n_cells() * degree * degree);
    // The areas tile the reference sleeve: theta R H.
    double area = 0.0;
    for (const double a : f.area)
      area += a;
    EXPECT_NEAR(area, 0.5 * M_PI * 0.05 * 0.04, 1e-9);
  }
}

// The .vtu output is written and carries the documented fields (their values: the pvpython
// test of the `triaxial` outputs, tests/app/check_results_paraview.py).
TEST(MembraneOutput, WritesVtuWithFields) {
  Membrane m(scenes::tube(4, 3, 3, 2, EdgeCondition::sealed));
  inflate(m, 1.1, 1);
  const std::string file = "membrane_output_test.vtu";
  write_membrane_vtu(m, membrane_fields(m, Vector<double>()), file);
  std::FILE *f = std::fopen(file.c_str(), "r");
  ASSERT_NE(f, nullptr);
  std::string text;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;)
    text.append(buffer, n);
  std::fclose(f);
  for (const char *field : {"displacement", "stretch_1", "stretch_2", "thickness", "stress_1", "contact_pressure"})
    EXPECT_NE(text.find(field), std::string::npos) << field;
}
