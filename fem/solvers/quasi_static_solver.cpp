#include "fem/solvers/quasi_static_solver.h"

#include "fem/membrane/fem_error.h"


#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace fem {

using namespace dealii;

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
} // namespace

QuasiStaticSolver::QuasiStaticSolver(Membrane &membrane, const NewtonParameters &parameters)
    : membrane_(membrane), parameters_(parameters) {
  parameters_.validate();
  tangent_.reinit(membrane_.sparsity_pattern());
}

NewtonReport QuasiStaticSolver::solve(const MembraneLoads &target) {
  NewtonReport report;
  const MembraneLoads start = membrane_.loads();
  Vector<double> u = membrane_.displacement();
  for (unsigned int step = 1; step <= parameters_.load_steps; ++step) {
    const double s = static_cast<double>(step) / parameters_.load_steps;
    membrane_.set_loads(MembraneLoads::interpolate(start, target, s));
    report.residual_norms.clear();
    try {
      report.iterations += solve_load_step(u, report, step);
    } catch (...) {
      // Leave the membrane consistent: the last converged state with its loads.
      membrane_.set_loads(MembraneLoads::interpolate(start, target, static_cast<double>(step - 1) / parameters_.load_steps));
      throw;
    }
    membrane_.displacement() = u;
    report.load_steps = step;
  }
  return report;
}

unsigned int QuasiStaticSolver::solve_load_step(Vector<double> &u, NewtonReport &report, unsigned int step) {
  // The new platen displacements enter through the inhomogeneous constraints; increments
  // then satisfy the homogeneous ones, so u stays admissible.
  membrane_.constraints().distribute(u);
  auto t = std::chrono::steady_clock::now();
  membrane_.assemble_system(u, tangent_, residual_);
  report.assembly_seconds += seconds_since(t);
  const double r0 = residual_.l2_norm();
  report.residual_norms.push_back(r0);
  const double tolerance = std::max(parameters_.relative_tolerance * r0, parameters_.absolute_tolerance);
  if (r0 <= parameters_.absolute_tolerance)
    return 0;

  double r_norm = r0;
  for (unsigned int it = 1; it <= parameters_.max_iterations; ++it) {
    t = std::chrono::steady_clock::now();
    lu_.factorize(tangent_);
    increment_ = residual_;
    lu_.solve(increment_);
    increment_ *= -1.0;
    membrane_.homogeneous_constraints().distribute(increment_);
    report.linear_solve_seconds += seconds_since(t);

    // Backtracking: accept alpha once |r(u + alpha du)| <= (1 - 1e-4 alpha) |r(u)|; a state
    // the material rejects (det C <= 0) counts as a failed trial.
    double alpha = 1.0, trial_norm = std::numeric_limits<double>::infinity();
    for (unsigned int halving = 0;; ++halving) {
      trial_ = u;
      trial_.add(alpha, increment_);
      t = std::chrono::steady_clock::now();
      try {
        membrane_.assemble_residual(trial_, trial_residual_);
        trial_norm = trial_residual_.l2_norm();
      } catch (const MaterialBreakdown &) {
        trial_norm = std::numeric_limits<double>::infinity();
      }
      report.assembly_seconds += seconds_since(t);
      if (std::isfinite(trial_norm) && trial_norm <= (1.0 - 1e-4 * alpha) * r_norm)
        break;
      if (halving == parameters_.max_line_search_halvings) {
        std::ostringstream s;
        s << "membrane Newton: line search failed at load step " << step << "/" << parameters_.load_steps
          << ", iteration " << it << ": |r| = " << r_norm << " N could not be reduced in "
          << parameters_.max_line_search_halvings
          << " halvings (Membrane/Newton/Maximum line search halvings; more Load steps may help)";
        throw ConvergenceError(s.str());
      }
      alpha *= 0.5;
    }
    u = trial_;
    r_norm = trial_norm;
    report.residual_norms.push_back(r_norm);
    if (r_norm <= tolerance)
      return it;
    t = std::chrono::steady_clock::now();
    membrane_.assemble_system(u, tangent_, residual_);
    report.assembly_seconds += seconds_since(t);
  }
  std::ostringstream s;
  s << "membrane Newton did not converge in " << parameters_.max_iterations << " iterations (Membrane/Newton/Maximum "
    << "iterations) at load step " << step << "/" << parameters_.load_steps << ": |r| = " << r_norm
    << " N > tolerance " << tolerance << " N";
  throw ConvergenceError(s.str());
}

} // namespace fem
