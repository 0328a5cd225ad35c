#pragma once
// A sparse LU (UMFPACK) that keeps its symbolic analysis while the sparsity pattern stays.
// The membrane's Newton factorises a tangent of one fixed pattern at every iteration of every
// coupling exchange (thousands per run); deal.II's SparseDirectUMFPACK redoes the fill-reducing
// ordering and the symbolic analysis each time (measured: ~0.4 ms per factorisation of the
// tiny test specimen's 168 dofs, the larger part of its membrane time).  Here the analysis is
// made once per pattern and each factorisation is numeric only.
//
// deal.II's SparseMatrix rows (CSR, the diagonal first in each row of a square matrix) are
// handed to UMFPACK as the columns of A^T, each sorted once through a fixed permutation, and
// A x = b is solved as (A^T)^T x = b (UMFPACK_At).
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <vector>

namespace fem {

class SparseLU {
public:
  SparseLU() = default;
  SparseLU(const SparseLU &) = delete;
  SparseLU &operator=(const SparseLU &) = delete;
  ~SparseLU();

  /// Factorises A (square); the symbolic analysis is reused while A's sparsity pattern is the
  /// one of the last call.  Throws ConvergenceError if A is singular.
  void factorize(const dealii::SparseMatrix<double> &A);
  /// x = A^-1 x with the last factorisation.
  void solve(dealii::Vector<double> &x) const;

private:
  void analyse(const dealii::SparseMatrix<double> &A);
  void free_factors();

  const dealii::SparsityPattern *pattern_ = nullptr; // the pattern analysed
  std::vector<long> begin_, index_;  // A's rows as columns of A^T, sorted
  std::vector<std::size_t> place_;   // A's stored entry k (row by row) goes to place_[k] of the sorted arrays
  std::vector<double> values_;
  void *symbolic_ = nullptr, *numeric_ = nullptr;
  mutable std::vector<double> rhs_;
};

} // namespace fem
