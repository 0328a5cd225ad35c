#pragma once
// Quasi-static equilibrium r(u) = 0 of the membrane: full Newton-Raphson with the consistent
// tangent, a backtracking (Armijo) line search on |r|, and load stepping from the loads
// currently set on the Membrane to the target loads.  Linear systems: SparseLU (a general LU,
// the follower-pressure tangent is not symmetric: a band LU or UMFPACK, its analysis kept).
// Hitting the iteration limit or a failed line search throws ConvergenceError; nothing is ever
// reported as converged that is not.
#include "fem/membrane/membrane.h"
#include "fem/solvers/sparse_lu.h"

#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <vector>

namespace fem {

struct NewtonReport {
  unsigned int load_steps = 0;
  unsigned int iterations = 0;          ///< total over all load steps
  std::vector<double> residual_norms;   ///< |r| (N) per iteration of the last load step, from r_0
  double assembly_seconds = 0.0;        ///< wall time in residual + tangent assembly
  double linear_solve_seconds = 0.0;    ///< wall time in the LU's factorisation + solve
};

class QuasiStaticSolver {
public:
  QuasiStaticSolver(Membrane &membrane, const NewtonParameters &parameters);

  /// Equilibrium under `target`, reached in parameters.load_steps equal increments from the
  /// membrane's current loads and displacement.  On success the membrane holds the new loads
  /// and displacement; on ConvergenceError both are left at the last converged load step.
  NewtonReport solve(const MembraneLoads &target);
  /// The absolute residual tolerance (N) of the next solves (NewtonParameters::absolute_tolerance
  /// until set): a caller that re-solves under new loads often needs no tighter balance than
  /// its loads' own accuracy.
  void set_absolute_tolerance(double tolerance) { parameters_.absolute_tolerance = tolerance; }

private:
  /// Newton iterations for the loads currently set; returns iterations, appends to report.
  unsigned int solve_load_step(dealii::Vector<double> &u, NewtonReport &report, unsigned int step);

  Membrane &membrane_;
  NewtonParameters parameters_;
  dealii::SparseMatrix<double> tangent_;
  SparseLU lu_; // keeps its symbolic analysis: the tangent's pattern never changes
  dealii::Vector<double> residual_, increment_, trial_, trial_residual_;
};

} // namespace fem
