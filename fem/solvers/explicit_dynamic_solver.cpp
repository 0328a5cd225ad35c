#include "fem/solvers/explicit_dynamic_solver.h"

#include "fem/membrane/fem_error.h"

#include <deal.II/lac/sparse_matrix.h>

#include <cmath>
#include <string>

namespace fem {

using namespace dealii;

ExplicitDynamicSolver::ExplicitDynamicSolver(Membrane &membrane, const ExplicitParameters &parameters)
    : membrane_(membrane), parameters_(parameters), velocity_(membrane.n_dofs()), residual_(membrane.n_dofs()) {
  parameters_.validate();
  dt_ = parameters_.safety_factor * critical_time_step();
}

double ExplicitDynamicSolver::critical_time_step() {
  SparseMatrix<double> K(membrane_.sparsity_pattern());
  membrane_.assemble_system(membrane_.displacement(), K, residual_);
  const Vector<double> &M = membrane_.lumped_mass();
  double omega2 = 0.0;
  for (unsigned int i = 0; i < K.m(); ++i) {
    if (M[i] <= 0.0) // constrained dof: not integrated
      continue;
    double row = 0.0;
    for (auto e = K.begin(i); e != K.end(i); ++e)
      row += std::abs(e->value());
    omega2 = std::max(omega2, row / M[i]);
  }
  const double omega = std::sqrt(omega2);
  const double xi = parameters_.mass_damping / (2.0 * omega);
  return 2.0 / omega * (std::sqrt(1.0 + xi * xi) - xi);
}

void ExplicitDynamicSolver::set_time_step(double dt) {
  const double critical = critical_time_step();
  require(dt > 0.0 && dt <= critical, "explicit membrane time step", dt,
          "in (0, " + std::to_string(critical) + "] s (the critical step at the current state)");
  dt_ = dt;
}

void ExplicitDynamicSolver::advance(unsigned int n_steps) {
  Vector<double> &u = membrane_.displacement();
  const Vector<double> &M = membrane_.lumped_mass();
  const double a = 0.5 * parameters_.mass_damping * dt_;
  for (unsigned int n = 0; n < n_steps; ++n) {
    membrane_.assemble_residual(u, residual_);
    residual_norm_ = residual_.l2_norm();
    for (unsigned int i = 0; i < u.size(); ++i)
      if (M[i] > 0.0) {
        velocity_[i] = ((1.0 - a) * velocity_[i] - dt_ * residual_[i] / M[i]) / (1.0 + a);
        u[i] += dt_ * velocity_[i];
      }
    membrane_.homogeneous_constraints().distribute(velocity_);
    membrane_.constraints().distribute(u);
    time_ += dt_;
  }
}

double ExplicitDynamicSolver::kinetic_energy() const {
  const Vector<double> &M = membrane_.lumped_mass();
  double e = 0.0;
  for (unsigned int i = 0; i < velocity_.size(); ++i)
    e += 0.5 * M[i] * velocity_[i] * velocity_[i];
  return e;
}

} // namespace fem
