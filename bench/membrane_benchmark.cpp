// Cost of the membrane: residual and tangent assembly, UMFPACK factorisation + solve, a full
// Newton solve, and the explicit stepper's cost per step and stable step, for ~1k, 10k and
// 50k DOFs (Q1 and Q2).  Scene: the quarter wedge of the O'Sullivan & Cui specimen,
// R = 50.5 mm, H = 200 mm, latex E = 1.4 MPa, t0 = 0.3 mm, sealed to the platens, inflated
// by 1 kPa (the Newton solve; the tube's limit pressure is mu t0 / R = 2.8 kPa) -- near-square cells.
// Usage: membrane_benchmark [--quick]   (--quick: 1k DOFs only)
// Prints one line per case, then the figures as JSON (last line of stdout).
#include "fem/explicit_dynamic_solver.h"
#include "fem/membrane.h"
#include "fem/quasi_static_solver.h"

#include <deal.II/lac/sparse_direct.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

using namespace fem;

namespace {
template <typename F> double seconds_per_call(F &&f, int repeats) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < repeats; ++i)
    f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / repeats;
}
} // namespace

int main(int argc, char **argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  if (argc > 1 && !quick) {
    std::fprintf(stderr, "usage: membrane_benchmark [--quick]\n");
    return 2;
  }
  // A DEM step for the steel spheres of the validation tests: 0.2 T_R, T_R ~ 2.7 us.
  const double dem_step = 0.2 * 2.7e-6;
  std::string json = "[";
  std::printf("%6s %3s %9s %7s %12s %12s %12s %10s %12s %12s %10s\n", "dofs", "deg", "cells", "newton", "residual_s",
              "tangent_s", "lu_solve_s", "newton_s", "explicit_s", "stable_dt_s", "dem_steps");
  for (unsigned int degree : {1u, 2u})
    for (double target : {1e3, 1e4, 5e4}) {
      if (quick && target > 1e3)
        continue;
      MembraneParameters p;
      p.mesh.radius = 0.0505;
      p.mesh.height = 0.2;
      p.mesh.n_wedges = 4;
      p.mesh.degree = degree;
      // dofs ~ 3 (degree n_phi)(degree n_z), with n_z ~ 2.5 n_phi (square cells).
      const double n_phi = std::sqrt(target / 3.0 / 2.5) / degree;
      p.mesh.cells_around = std::max(1u, static_cast<unsigned int>(std::lround(n_phi)));
      p.mesh.cells_along_height = std::max(1u, static_cast<unsigned int>(std::lround(2.5 * n_phi)));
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

      ExplicitDynamicSolver dynamic(m, p.explicit_dynamics);
      const double explicit_s = seconds_per_call([&] { dynamic.advance(1); }, repeats * 5);
      const double dt = dynamic.time_step();
      std::printf("%6u %3u %9u %7u %12.3e %12.3e %12.3e %10.3f %12.3e %12.3e %10.0f\n", m.n_dofs(), degree,
                  m.n_cells(), report.iterations, residual_s, tangent_s, lu_s, newton_s, explicit_s, dt, dt / dem_step);
      char entry[512];
      std::snprintf(entry, sizeof entry,
                    "%s{\"dofs\":%u,\"degree\":%u,\"cells\":%u,\"newton_iterations\":%u,\"residual_s\":%.4e,"
                    "\"tangent_s\":%.4e,\"lu_solve_s\":%.4e,\"newton_s\":%.4e,\"explicit_step_s\":%.4e,"
                    "\"stable_dt_s\":%.4e,\"dem_steps_per_explicit_step\":%.1f}",
                    json.size() > 1 ? "," : "", m.n_dofs(), degree, m.n_cells(), report.iterations, residual_s,
                    tangent_s, lu_s, newton_s, explicit_s, dt, dt / dem_step);
      json += entry;
    }
  std::printf("%s]\n", json.c_str());
  return 0;
}
