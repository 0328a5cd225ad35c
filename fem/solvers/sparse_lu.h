#pragma once
// The sparse LU of the membrane's Newton tangent, factorised at every iteration of every coupling
// exchange (thousands per run) on a sparsity pattern that never changes: the analysis (ordering,
// storage layout) is made once per pattern and each factorisation is numeric only.  The tangent
// is not symmetric (the follower pressure), so LU with partial pivoting.
//
// Two back-ends, chosen by the analysis:
// - band: the rows and columns renumbered by Cuthill-McKee (a tube of cells then has a bandwidth
//   of ~2 rings of nodes: 56 for the physical specimen's 8 x 21 cells, 9 nodes x 3 dofs a ring),
//   then a dense band LU with row interchanges (LAPACK's dgbtf2 scheme: U gains kl diagonals of
//   fill).  Its update loops are contiguous, skip zero multipliers (so it works inside the
//   envelope of the pattern, not the whole band) and keep no bookkeeping: UMFPACK's multifrontal
//   kernel spends more on assembling fronts, row searches and reference-BLAS calls on fronts a
//   few dozen wide than on the flops.
// - umfpack: UMFPACK (its symbolic analysis kept) for large tangents, where its fill-reducing
//   ordering can beat the envelope.
// deal.II's SparseDirectUMFPACK redoes the ordering and the symbolic analysis at each call
// (measured: ~0.4 ms per factorisation of the tiny test specimen's 168 dofs).
//
// UMFPACK receives deal.II's SparseMatrix rows (CSR, the diagonal first in each row of a square
// matrix) as the columns of A^T, each sorted once through a fixed permutation, and solves
// A x = b as (A^T)^T x = b (UMFPACK_At).
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <vector>

namespace fem {

class SparseLU {
public:
  enum class Method { automatic, band, umfpack };

  /// `method`: automatic takes the band up to 1e8 flops of its envelope, UMFPACK above; band or
  /// umfpack force one.
  explicit SparseLU(Method method = Method::automatic) : requested_(method) {}
  SparseLU(const SparseLU &) = delete;
  SparseLU &operator=(const SparseLU &) = delete;
  ~SparseLU();

  /// Factorises A (square); the analysis is reused while A's sparsity pattern is the one of the
  /// last call.  Throws ConvergenceError if A is singular.
  void factorize(const dealii::SparseMatrix<double> &A);
  /// x = A^-1 x with the last factorisation.
  void solve(dealii::Vector<double> &x) const;

  /// The back-end of the last factorisation (band or umfpack).
  Method method() const { return used_; }
  /// The band's lower and upper bandwidths after the renumbering (analysed patterns only).
  unsigned int lower_bandwidth() const { return kl_; }
  unsigned int upper_bandwidth() const { return ku_; }
  /// The band LU's flops inside the renumbered pattern's envelope (the automatic choice's measure).
  double envelope_flops() const { return envelope_flops_; }

private:
  void analyse(const dealii::SparseMatrix<double> &A);
  void analyse_band(const dealii::SparsityPattern &p);
  void analyse_umfpack(const dealii::SparsityPattern &p);
  void factorize_band(const dealii::SparseMatrix<double> &A);
  void solve_band(dealii::Vector<double> &x) const;
  void free_factors();

  Method requested_, used_ = Method::automatic;
  const dealii::SparsityPattern *pattern_ = nullptr; // the pattern analysed

  // band: new_[i] the position of row/column i; place_ (shared with UMFPACK) the band entry of
  // A's stored entry k; band_ column-major with leading dimension 2 kl + ku + 1, entry (i, j) at
  // j ld + kl + ku + i - j (the top kl rows for the interchanges' fill).
  std::vector<unsigned int> new_;
  unsigned int kl_ = 0, ku_ = 0;
  double envelope_flops_ = 0.0;
  std::vector<double> band_;
  std::vector<unsigned int> pivot_;
  std::vector<std::size_t> lower_end_; // the last row column j's entries below the diagonal can be in
  mutable std::vector<double> work_;

  // umfpack
  std::vector<long> begin_, index_;  // A's rows as columns of A^T, sorted
  std::vector<std::size_t> place_;   // A's stored entry k (row by row) goes to place_[k]
  std::vector<double> values_;
  void *symbolic_ = nullptr, *numeric_ = nullptr;
  mutable std::vector<double> rhs_;
};

} // namespace fem
