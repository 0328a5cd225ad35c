#include "sparse_lu.h"

#include "fem_error.h"

#include <suitesparse/umfpack.h>

#include <algorithm>
#include <numeric>
#include <string>

namespace fem {

SparseLU::~SparseLU() {
  free_factors();
  if (symbolic_ != nullptr)
    umfpack_dl_free_symbolic(&symbolic_);
}

void SparseLU::free_factors() {
  if (numeric_ != nullptr)
    umfpack_dl_free_numeric(&numeric_);
}

void SparseLU::analyse(const dealii::SparseMatrix<double> &A) {
  free_factors();
  if (symbolic_ != nullptr)
    umfpack_dl_free_symbolic(&symbolic_);
  const dealii::SparsityPattern &p = A.get_sparsity_pattern();
  const std::size_t n = p.n_rows();
  begin_.assign(n + 1, 0);
  index_.resize(p.n_nonzero_elements());
  std::vector<std::size_t> order(p.n_nonzero_elements()); // sorted entry q is stored entry order[q]
  // Stored entries of row i: rowstart[i] .. rowstart[i + 1], in deal.II's order (diagonal first).
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t first = k;
    for (auto e = p.begin(i); e != p.end(i); ++e, ++k)
      order[k] = k, index_[k] = static_cast<long>(e->column());
    std::sort(order.begin() + first, order.begin() + k,
              [&](std::size_t a, std::size_t b) { return index_[a] < index_[b]; });
    begin_[i + 1] = static_cast<long>(k);
  }
  std::vector<long> sorted(index_.size());
  place_.resize(index_.size());
  for (std::size_t q = 0; q < order.size(); ++q)
    sorted[q] = index_[order[q]], place_[order[q]] = q;
  index_.swap(sorted);
  values_.resize(index_.size());
  const long m = static_cast<long>(n);
  const long status = umfpack_dl_symbolic(m, m, begin_.data(), index_.data(), nullptr, &symbolic_, nullptr, nullptr);
  if (status != UMFPACK_OK)
    throw ConvergenceError("membrane tangent: UMFPACK's symbolic analysis failed (status " + std::to_string(status) + ")");
  pattern_ = &p;
}

void SparseLU::factorize(const dealii::SparseMatrix<double> &A) {
  if (pattern_ != &A.get_sparsity_pattern() || symbolic_ == nullptr)
    analyse(A);
  // The stored values, each to its place among the sorted indices.
  std::size_t k = 0;
  for (auto e = A.begin(); e != A.end(); ++e, ++k)
    values_[place_[k]] = e->value();
  free_factors();
  const long status = umfpack_dl_numeric(begin_.data(), index_.data(), values_.data(), symbolic_, &numeric_, nullptr,
                                         nullptr);
  if (status != UMFPACK_OK)
    throw ConvergenceError("membrane tangent singular (UMFPACK status " + std::to_string(status) + ")");
}

void SparseLU::solve(dealii::Vector<double> &x) const {
  rhs_.assign(x.begin(), x.end());
  const long status = umfpack_dl_solve(UMFPACK_At, begin_.data(), index_.data(), values_.data(), x.begin(),
                                       rhs_.data(), numeric_, nullptr, nullptr);
  if (status != UMFPACK_OK)
    throw ConvergenceError("membrane tangent: UMFPACK's solve failed (status " + std::to_string(status) + ")");
}

} // namespace fem
