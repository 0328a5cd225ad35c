// Cost of the membrane: residual and tangent assembly, UMFPACK factorisation + solve (deal.II's,
// and SparseLU's with its analysis kept, as the Newton uses it), a full
// Newton solve, and the explicit stepper's cost per step and stable step, for ~1k, 10k and
// 50k DOFs (Q1 and Q2).  Scene: the quarter wedge of the O'Sullivan & Cui specimen,
// R = 50.5 mm, H = 200 mm, latex E = 1.4 MPa, t0 = 0.3 mm, sealed to the platens, inflated
// by 1 kPa (the Newton solve; the tube's limit pressure is mu t0 / R = 2.8 kPa) -- near-square cells.
// Then the coupling's per-call geometry cost (SurfaceQueries): ns per evaluate and per
// closest point in a cell, warm-started from the previous DEM step's xi after a 1 um move
// (converged, and by one Gauss-Newton step, SurfaceQueries::follow, the coupling's warm path,
// with its distance's error), from reference_guess, and robust (3x3 sampling); 10^6 calls each, on a
// deformed 8 x 16-cell membrane of degree 1 and 2, with the deal.II-based evaluation
// (manifold push_forward + FE_Q shape functions, the former evaluate) for comparison.
// The materials: ns per evaluate (S and CC) of the neo-Hookean and the tension-field
// neo-Hookean in a taut, a wrinkled and a slack state (10^7 calls each), and the residual and
// tangent assembly of the ~10k-DOF Q1 membrane in a wrinkling state (2 mm bulge, shortened by
// 10%) with each of the two.
// Usage: membrane_benchmark [--quick]   (--quick: 1k DOFs only)
// Prints the query costs (one line per degree, then as JSON), the material costs (lines, then
// JSON), then one line per assembly case, then the assembly figures as JSON (last line of
// stdout).  The assembly cases use the default material (the tension field; taut there).
#include "fem/solvers/explicit_dynamic_solver.h"
#include "fem/membrane/membrane.h"
#include "fem/solvers/quasi_static_solver.h"
#include "fem/solvers/sparse_lu.h"
#include "fem/geometry/surface_queries.h"
#include "fem/material/tension_field_neo_hookean.h"

#include <deal.II/fe/fe.h>
#include <deal.II/lac/sparse_direct.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

using namespace fem;

namespace {
template <typename F> double seconds_per_call(F &&f, int repeats) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < repeats; ++i)
    f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / repeats;
}
/// The quarter wedge of the specimen (R = 50.5 mm, H = 200 mm, sealed) with n_phi x n_z cells.
MembraneParameters specimen_sleeve(unsigned int degree, unsigned int n_phi, unsigned int n_z) {
  MembraneParameters p;
  p.mesh.radius = 0.0505;
  p.mesh.height = 0.2;
  p.mesh.n_wedges = 4;
  p.mesh.degree = degree;
  p.mesh.cells_around = n_phi;
  p.mesh.cells_along_height = n_z;
  return p;
}

/// ns per call of the queries on a deformed membrane of the given degree, as a JSON object.
std::string query_costs(unsigned int degree) {
  constexpr int calls = 1000000, particles = 600;
  const MembraneParameters p = specimen_sleeve(degree, 8, 16);
  Membrane m(p);
  // Bulge (2 mm at mid-height), twist and axial stretch: a smooth, generic deformed state.
  const auto &X = m.support_points();
  for (unsigned int i = 0; i < m.n_dofs(); i += 3) {
    const double s = std::sin(3.14159265358979323846 * X[i][2] / p.mesh.height), z = X[i][2] / p.mesh.height;
    m.displacement()[i] = 0.04 * s * X[i][0] - 0.01 * z * X[i][1];
    m.displacement()[i + 1] = 0.04 * s * X[i][1] + 0.01 * z * X[i][0];
    m.displacement()[i + 2] = 0.01 * X[i][2];
  }
  SurfaceQueries q(m);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> U(0, 1);
  struct Particle {
    unsigned int cell;
    Point<3> x;
    Point<2> xi;
  };
  std::vector<Particle> ps(particles);
  for (Particle &a : ps) { // sphere centres 0.5 to 1.5 mm inside the membrane
    a.cell = static_cast<unsigned int>(U(rng) * m.n_cells());
    const SurfacePoint s = q.evaluate(a.cell, Point<2>(U(rng), U(rng)));
    a.x = s.position - (0.5e-3 + 1e-3 * U(rng)) * s.normal;
    a.xi = q.closest_point_in_cell(a.cell, a.x).xi;
  }
  std::vector<Tensor<1, 3>> moves(particles);
  for (Tensor<1, 3> &v : moves) {
    v = Tensor<1, 3>({U(rng) - 0.5, U(rng) - 0.5, U(rng) - 0.5});
    v *= 1e-6 / v.norm();
  }
  double sink = 0.0;
  auto ns_per_call = [&](auto &&call) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < calls; ++k)
      sink += call(ps[k % particles], k);
    return 1e9 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / calls;
  };
  const double evaluate_ns = ns_per_call([&](const Particle &a, int) { return q.evaluate(a.cell, a.xi).position[0]; });
  const auto &fe = m.fe().base_element(0);
  const double dealii_ns = ns_per_call([&](const Particle &a, int) {
    const ReferencePoint r = m.geometry().evaluate(a.cell, a.xi);
    Point<3> x = r.X;
    Tensor<1, 3> t0 = r.dX[0], t1 = r.dX[1];
    for (unsigned int b = 0; b < m.nodes_per_cell(); ++b) {
      Tensor<1, 3> ub;
      for (unsigned int i = 0; i < 3; ++i)
        ub[i] = m.displacement()[m.dof(a.cell, b, i)];
      x += fe.shape_value(b, a.xi) * ub;
      t0 += fe.shape_grad(b, a.xi)[0] * ub;
      t1 += fe.shape_grad(b, a.xi)[1] * ub;
    }
    return x[0] + cross_product_3d(t0, t1)[0];
  });
  // Each particle moves 1 um (alternately back and forth) per step and is projected from its
  // previous xi: the coupling's steady state.
  const double warm_ns = ns_per_call([&](Particle &a, int k) {
    a.x += ((k / particles) % 2 ? -1.0 : 1.0) * moves[k % particles];
    const ClosestPoint c = q.closest_point_in_cell(a.cell, a.x, a.xi);
    a.xi = c.xi;
    return c.distance;
  });
  // The same with one Gauss-Newton step a call (SurfaceQueries::follow, the coupling's warm
  // path), and its distance's largest difference from the converged one over 10^4 of its calls.
  const double follow_ns = ns_per_call([&](Particle &a, int k) {
    a.x += ((k / particles) % 2 ? -1.0 : 1.0) * moves[k % particles];
    const ClosestPoint c = q.follow(a.cell, a.x, a.xi);
    a.xi = c.xi;
    return c.distance;
  });
  double follow_error = 0.0;
  for (int k = 0; k < 10000; ++k) {
    Particle &a = ps[k % particles];
    a.x += ((k / particles) % 2 ? -1.0 : 1.0) * moves[k % particles];
    const ClosestPoint c = q.follow(a.cell, a.x, a.xi);
    a.xi = c.xi;
    follow_error = std::max(follow_error, std::abs(c.distance - q.closest_point_in_cell(a.cell, a.x, a.xi).distance));
  }
  const double guess_ns = ns_per_call([&](const Particle &a, int) {
    return q.closest_point_in_cell(a.cell, a.x, q.reference_guess(a.cell, a.x)).distance;
  });
  const double robust_ns = ns_per_call([&](const Particle &a, int) { return q.closest_point_in_cell(a.cell, a.x).distance; });
  std::printf("queries Q%u, %u cells: evaluate %.1f ns (deal.II-based %.1f ns); closest point in cell: warm %.1f ns, "
              "one Gauss-Newton step (follow) %.1f ns, its distance within %.1e m of the converged one; from "
              "reference_guess %.1f ns, robust %.1f ns   [%g]\n",
              degree, m.n_cells(), evaluate_ns, dealii_ns, warm_ns, follow_ns, follow_error, guess_ns, robust_ns,
              sink * 1e-300);
  char entry[320];
  std::snprintf(entry, sizeof entry,
                "{\"degree\":%u,\"cells\":%u,\"evaluate_ns\":%.1f,\"dealii_evaluate_ns\":%.1f,"
                "\"closest_warm_ns\":%.1f,\"follow_ns\":%.1f,\"follow_distance_error_m\":%.2e,"
                "\"closest_guess_ns\":%.1f,\"closest_robust_ns\":%.1f}",
                degree, m.n_cells(), evaluate_ns, dealii_ns, warm_ns, follow_ns, follow_error, guess_ns, robust_ns);
  return entry;
}


/// ns per evaluate of both neo-Hookean materials in the three states, and the assembly of a
/// wrinkling membrane with each, as a JSON object.
std::string material_costs() {
  constexpr int calls = 10000000;
  const double mu = 1.4e6 / 3.0;
  const NeoHookeanMembrane nh(mu);
  const TensionFieldNeoHookeanMembrane tf(mu);
  struct State {
    const char *name;
    double C00, C11, C01;
  };
  const State states[] = {{"taut", 1.3, 1.1, 0.2}, {"wrinkled", 1.7, 0.8, 0.25}, {"slack", 0.9, 0.7, 0.1}};
  std::string json = "{";
  for (const State &st : states) {
    SymmetricTensor<2, 2> C;
    C[0][0] = st.C00;
    C[1][1] = st.C11;
    C[0][1] = st.C01;
    double ns[2], sink = 0.0;
    const MembraneMaterial *materials[2] = {&nh, &tf};
    for (int k = 0; k < 2; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      for (int i = 0; i < calls; ++i) {
        C[0][1] = st.C01 + 1e-12 * (i & 7); // defeats hoisting the call out of the loop
        sink += materials[k]->evaluate(C).tangent[0][0][0][0];
      }
      ns[k] = 1e9 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / calls;
    }
    std::printf("material, %-8s state: evaluate neo-Hookean %.1f ns, tension field %.1f ns   [%g]\n", st.name, ns[0],
                ns[1], sink * 1e-300);
    char entry[160];
    std::snprintf(entry, sizeof entry, "%s\"%s_neo_hookean_ns\":%.1f,\"%s_tension_field_ns\":%.1f",
                  json.size() > 1 ? "," : "", st.name, ns[0], st.name, ns[1]);
    json += entry;
  }
  // The ~10k-DOF Q1 membrane: 2 mm bulge at mid-height and 10% axial shortening.
  for (MaterialModel model : {MaterialModel::neo_hookean, MaterialModel::tension_field_neo_hookean}) {
    MembraneParameters p = specimen_sleeve(1, 37, 91);
    p.material.model = model;
    Membrane m(p);
    const auto &X = m.support_points();
    for (unsigned int i = 0; i < m.n_dofs(); i += 3) {
      const double s = 0.04 * std::sin(3.14159265358979323846 * X[i][2] / p.mesh.height);
      m.displacement()[i] = s * X[i][0];
      m.displacement()[i + 1] = s * X[i][1];
      m.displacement()[i + 2] = -0.1 * X[i][2];
    }
    dealii::Vector<double> r;
    dealii::SparseMatrix<double> K(m.sparsity_pattern());
    const double residual_s = seconds_per_call([&] { m.assemble_residual(m.displacement(), r); }, 20);
    const double tangent_s = seconds_per_call([&] { m.assemble_system(m.displacement(), K, r); }, 10);
    const TensionFieldNeoHookeanMembrane classify(mu);
    unsigned int wrinkled = 0, points = 0;
    for (unsigned int c = 0; c < m.n_cells(); ++c)
      for (unsigned int q = 0; q < m.quadrature_points_per_cell(); ++q, ++points)
        wrinkled += classify.state(m.quadrature_data(c, q).C) == WrinklingState::wrinkled;
    const bool plain = model == MaterialModel::neo_hookean;
    std::printf("wrinkling state, %u dofs Q1, %s: residual %.3e s, tangent %.3e s (%u of %u points wrinkled)\n",
                m.n_dofs(), plain ? "neo-Hookean" : "tension field", residual_s, tangent_s, wrinkled, points);
    char entry[200];
    std::snprintf(entry, sizeof entry, ",\"wrinkling_%s_residual_s\":%.4e,\"wrinkling_%s_tangent_s\":%.4e",
                  plain ? "neo_hookean" : "tension_field", residual_s, plain ? "neo_hookean" : "tension_field",
                  tangent_s);
    json += entry;
  }
  return json + "}";
}
} // namespace

int main(int argc, char **argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  if (argc > 1 && !quick) {
    std::fprintf(stderr, "usage: membrane_benchmark [--quick]\n");
    return 2;
  }
  const std::string q1 = query_costs(1), q2 = query_costs(2);
  std::printf("[%s,%s]\n", q1.c_str(), q2.c_str());
  std::printf("%s\n", material_costs().c_str());
  // A DEM step for the steel spheres of the validation tests: 0.2 T_R, T_R ~ 2.7 us.
  const double dem_step = 0.2 * 2.7e-6;
  std::string json = "[";
  std::printf("%6s %3s %9s %7s %12s %12s %12s %12s %12s %5s %8s %10s %12s %12s %10s\n", "dofs", "deg", "cells", "newton",
              "residual_s", "tangent_s", "lu_solve_s", "band_kept_s", "umf_kept_s", "kl", "chosen", "newton_s",
              "explicit_s", "stable_dt_s", "dem_steps");
  for (unsigned int degree : {1u, 2u})
    for (double target : {1e3, 1e4, 5e4}) {
      if (quick && target > 1e3)
        continue;
      // dofs ~ 3 (degree n_phi)(degree n_z), with n_z ~ 2.5 n_phi (square cells).
      const double n_phi = std::sqrt(target / 3.0 / 2.5) / degree;
      const MembraneParameters p =
          specimen_sleeve(degree, std::max(1u, static_cast<unsigned int>(std::lround(n_phi))),
                          std::max(1u, static_cast<unsigned int>(std::lround(2.5 * n_phi))));
      Membrane m(p);
      dealii::Vector<double> r;
      dealii::SparseMatrix<double> K(m.sparsity_pattern());
      MembraneLoads loads;
      loads.pressure = -1e3;

      const auto t0 = std::chrono::steady_clock::now();
      QuasiStaticSolver newton(m, p.newton);
      const NewtonReport report = newton.solve(loads);
      const double newton_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

      const int repeats = target > 2e4 ? 3 : 10;
      const double residual_s = seconds_per_call([&] { m.assemble_residual(m.displacement(), r); }, repeats);
      const double tangent_s = seconds_per_call([&] { m.assemble_system(m.displacement(), K, r); }, repeats);
      const double lu_s = seconds_per_call(
          [&] {
            dealii::SparseDirectUMFPACK lu;
            lu.factorize(K);
            dealii::Vector<double> x = r;
            lu.solve(x);
          },
          std::max(1, repeats / 3));
      // SparseLU as the Newton uses it (its analysis of the first call kept): each back-end.
      double kept_s[2];
      unsigned int bandwidth = 0;
      const SparseLU::Method methods[2] = {SparseLU::Method::band, SparseLU::Method::umfpack};
      for (unsigned int b = 0; b < 2; ++b) {
        SparseLU kept(methods[b]);
        kept.factorize(K);
        bandwidth = kept.lower_bandwidth();
        kept_s[b] = seconds_per_call(
            [&] {
              kept.factorize(K);
              dealii::Vector<double> x = r;
              kept.solve(x);
            },
            std::max(1, repeats / 3));
      }
      SparseLU chosen;
      chosen.factorize(K);
      const char *method = chosen.method() == SparseLU::Method::band ? "band" : "umfpack";

      ExplicitDynamicSolver dynamic(m, p.explicit_dynamics);
      const double explicit_s = seconds_per_call([&] { dynamic.advance(1); }, repeats * 5);
      const double dt = dynamic.time_step();
      std::printf("%6u %3u %9u %7u %12.3e %12.3e %12.3e %12.3e %12.3e %5u %8s %10.3f %12.3e %12.3e %10.0f\n",
                  m.n_dofs(), degree, m.n_cells(), report.iterations, residual_s, tangent_s, lu_s, kept_s[0], kept_s[1],
                  bandwidth, method, newton_s, explicit_s, dt, dt / dem_step);
      char entry[640];
      std::snprintf(entry, sizeof entry,
                    "%s{\"dofs\":%u,\"degree\":%u,\"cells\":%u,\"newton_iterations\":%u,\"residual_s\":%.4e,"
                    "\"tangent_s\":%.4e,\"lu_solve_s\":%.4e,\"band_kept_solve_s\":%.4e,\"umfpack_kept_solve_s\":%.4e,\"bandwidth\":%u,\"chosen\":\"%s\",\"newton_s\":%.4e,\"explicit_step_s\":%.4e,"
                    "\"stable_dt_s\":%.4e,\"dem_steps_per_explicit_step\":%.1f}",
                    json.size() > 1 ? "," : "", m.n_dofs(), degree, m.n_cells(), report.iterations, residual_s,
                    tangent_s, lu_s, kept_s[0], kept_s[1], bandwidth, method, newton_s, explicit_s, dt, dt / dem_step);
      json += entry;
    }
  std::printf("%s]\n", json.c_str());
  return 0;
}
