#include "fem/solvers/sparse_lu.h"

#include "fem/membrane/fem_error.h"

#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>

#include <suitesparse/umfpack.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace fem {

namespace {
/// The flops of an LU inside the envelope of the renumbered pattern (no interchanges): with
/// f_i the first column of row i and g_j the first row of column j, eliminating column k
/// updates the rows i > k with f_i <= k times the columns j > k with g_j <= k, 2 flops each.
/// The band LU skips the zeros outside the envelope (its update loops skip a zero entry of the
/// pivot row, and each column runs to the last row that can hold its entries), so this is its
/// cost; interchanges (rare on the membrane's diagonally strong tangents) add to it.
double flops_in_envelope(const dealii::SparsityPattern &p, const std::vector<unsigned int> &new_index) {
  const std::size_t n = p.n_rows();
  std::vector<std::size_t> first_col(n), first_row(n);
  for (std::size_t i = 0; i < n; ++i)
    first_col[i] = first_row[i] = i;
  for (std::size_t i = 0; i < n; ++i)
    for (auto e = p.begin(i); e != p.end(i); ++e) {
      const std::size_t r = new_index[i], c = new_index[e->column()];
      first_col[r] = std::min(first_col[r], c);
      first_row[c] = std::min(first_row[c], r);
    }
  // rows(k) = #{i > k : first_col[i] <= k}: +1 from k = first_col[i] to i - 1.
  std::vector<long> rows(n + 1, 0), cols(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    ++rows[first_col[i]], --rows[i];
    ++cols[first_row[i]], --cols[i];
  }
  double flops = 0.0;
  long r = 0, c = 0;
  for (std::size_t k = 0; k < n; ++k) {
    r += rows[k], c += cols[k];
    flops += 2.0 * static_cast<double>(r) * static_cast<double>(c);
  }
  return flops;
}
} // namespace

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
  const dealii::SparsityPattern &p = A.get_sparsity_pattern();
  free_factors();
  if (symbolic_ != nullptr)
    umfpack_dl_free_symbolic(&symbolic_);
  analyse_band(p);
  // The band runs at ~3 Gflop/s in its inner loops (membrane_benchmark: its time is its
  // envelope's flops / 3e9 from 1k to 50k dofs).  Below 1e8 flops (~30 ms) it beat UMFPACK in
  // every case measured (the 1k-dof sleeves of degree 1 and 2: 3.3x and 2.5x; the physical
  // specimen's 567 dofs: its membrane time over 0.4% strain 8.05 -> 2.85 s);
  // above, UMFPACK's fill-reducing ordering can win (10k dofs of degree 2: UMFPACK 0.21 s, the
  // band 0.34 s), though not always (10k of degree 1: the band 1.5x faster).
  used_ = requested_ != Method::automatic ? requested_ : (envelope_flops_ <= 1e8 ? Method::band : Method::umfpack);
  if (used_ == Method::umfpack) {
    analyse_umfpack(p);
    const long m = static_cast<long>(p.n_rows());
    const long status = umfpack_dl_symbolic(m, m, begin_.data(), index_.data(), nullptr, &symbolic_, nullptr, nullptr);
    if (status != UMFPACK_OK)
      throw ConvergenceError("membrane tangent: UMFPACK's symbolic analysis failed (status " + std::to_string(status) +
                             ")");
  } else {
    // The band's entry of each stored entry, in deal.II's storage order.
    const unsigned int ld = 2 * kl_ + ku_ + 1;
    place_.resize(p.n_nonzero_elements());
    std::size_t k = 0;
    for (std::size_t i = 0; i < p.n_rows(); ++i)
      for (auto e = p.begin(i); e != p.end(i); ++e, ++k) {
        const std::size_t r = new_[i], c = new_[e->column()];
        place_[k] = c * ld + kl_ + ku_ + r - c;
      }
    band_.assign(p.n_rows() * ld, 0.0);
    pivot_.resize(p.n_rows());
    work_.resize(p.n_rows());
  }
  pattern_ = &p;
}

void SparseLU::analyse_band(const dealii::SparsityPattern &p) {
  // Cuthill-McKee on the pattern made symmetric (it is, for a finite element tangent); its
  // lower and upper bandwidths in the new numbering.
  const std::size_t n = p.n_rows();
  dealii::DynamicSparsityPattern graph(n, n);
  for (std::size_t i = 0; i < n; ++i)
    for (auto e = p.begin(i); e != p.end(i); ++e) {
      graph.add(i, e->column());
      graph.add(e->column(), i);
    }
  std::vector<dealii::DynamicSparsityPattern::size_type> order(n);
  dealii::SparsityTools::reorder_Cuthill_McKee(graph, order);
  new_.assign(order.begin(), order.end());
  kl_ = ku_ = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (auto e = p.begin(i); e != p.end(i); ++e) {
      const long d = static_cast<long>(new_[i]) - static_cast<long>(new_[e->column()]);
      kl_ = std::max<unsigned int>(kl_, d > 0 ? static_cast<unsigned int>(d) : 0u);
      ku_ = std::max<unsigned int>(ku_, d < 0 ? static_cast<unsigned int>(-d) : 0u);
    }
  envelope_flops_ = flops_in_envelope(p, new_);
  // Column j's entries below the diagonal lie in the rows whose first entry is in a column <= j
  // (fill comes only from such rows), and the interchanges swap two of those rows: the last
  // such row bounds the column through the whole factorisation.
  std::vector<std::size_t> first_col(n);
  std::iota(first_col.begin(), first_col.end(), 0);
  for (std::size_t i = 0; i < n; ++i)
    for (auto e = p.begin(i); e != p.end(i); ++e)
      first_col[new_[i]] = std::min<std::size_t>(first_col[new_[i]], new_[e->column()]);
  lower_end_.assign(n, 0);
  for (std::size_t r = 0; r < n; ++r)
    lower_end_[first_col[r]] = std::max<std::size_t>(lower_end_[first_col[r]], r);
  for (std::size_t j = 0; j < n; ++j)
    lower_end_[j] = std::max<std::size_t>({lower_end_[j], j, j > 0 ? lower_end_[j - 1] : 0});
}

void SparseLU::analyse_umfpack(const dealii::SparsityPattern &p) {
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
}

void SparseLU::factorize(const dealii::SparseMatrix<double> &A) {
  if (pattern_ != &A.get_sparsity_pattern())
    analyse(A);
  if (used_ == Method::band) {
    factorize_band(A);
    return;
  }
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

void SparseLU::factorize_band(const dealii::SparseMatrix<double> &A) {
  // LAPACK's dgbtf2 scheme, 0-based: column j's entries below the diagonal are contiguous from
  // (j, j) at col = band_ + j ld + kv, kv = kl + ku; row interchanges within the next kl rows
  // extend U's upper bandwidth to kv.
  const std::size_t n = A.m();
  const unsigned int kl = kl_, kv = kl_ + ku_, ld = 2 * kl_ + ku_ + 1;
  std::fill(band_.begin(), band_.end(), 0.0);
  std::size_t k = 0;
  for (auto e = A.begin(); e != A.end(); ++e, ++k)
    band_[place_[k]] = e->value();
  double *const b = band_.data();
  std::size_t ju = 0; // the last column U's rows reach so far
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t km = std::min<std::size_t>(kl, lower_end_[j] - j);
    double *const col = b + j * ld + kv;
    // The pivot: the first of the largest |col[i]|.  The largest by four independent running
    // maxima, then the first entry that equals it: the one-pass search (p = i where |col[i]| >
    // |col[p]|) is one chain of dependent compare-and-selects, a third of the factorisation's
    // time (perf, the physical specimen's 567 dofs).
    double largest[4] = {std::abs(col[0]), 0.0, 0.0, 0.0};
    std::size_t i = 1;
    for (; i + 3 <= km; i += 4)
      for (unsigned int l = 0; l < 4; ++l)
        largest[l] = std::max(largest[l], std::abs(col[i + l]));
    for (; i <= km; ++i)
      largest[0] = std::max(largest[0], std::abs(col[i]));
    const double pivot = std::max(std::max(largest[0], largest[1]), std::max(largest[2], largest[3]));
    std::size_t p = 0;
    while (p < km && std::abs(col[p]) != pivot)
      ++p;
    if (std::isnan(pivot))
      p = 0; // col[0] is NaN (a NaN elsewhere is skipped, as the one-pass search skipped it)
    pivot_[j] = static_cast<unsigned int>(j + p);
    if (!(col[p] != 0.0) || !std::isfinite(col[p]))
      throw ConvergenceError("membrane tangent singular (band LU: no pivot in column " + std::to_string(j) + ")");
    ju = std::max(ju, std::min(j + ku_ + p, n - 1));
    if (p != 0)
      for (std::size_t c = j; c <= ju; ++c)
        std::swap(b[c * ld + kv + j - c], b[c * ld + kv + j + p - c]);
    const double inverse = 1.0 / col[0];
    for (std::size_t i = 1; i <= km; ++i)
      col[i] *= inverse;
    for (std::size_t c = j + 1; c <= ju; ++c) {
      double *const target = b + c * ld + kv + j - c; // (j, c), then (j + i, c) at target[i]
      const double u = target[0];
      if (u != 0.0)
        for (std::size_t i = 1; i <= km; ++i)
          target[i] -= col[i] * u;
    }
  }
}

void SparseLU::solve(dealii::Vector<double> &x) const {
  if (used_ == Method::band) {
    solve_band(x);
    return;
  }
  rhs_.assign(x.begin(), x.end());
  const long status = umfpack_dl_solve(UMFPACK_At, begin_.data(), index_.data(), values_.data(), x.begin(),
                                       rhs_.data(), numeric_, nullptr, nullptr);
  if (status != UMFPACK_OK)
    throw ConvergenceError("membrane tangent: UMFPACK's solve failed (status " + std::to_string(status) + ")");
}

void SparseLU::solve_band(dealii::Vector<double> &x) const {
  // P A Q^T = L U in the new numbering: y = L^-1 P b (the interchanges in turn), then U z = y.
  const std::size_t n = x.size();
  const unsigned int kl = kl_, kv = kl_ + ku_, ld = 2 * kl_ + ku_ + 1;
  const double *const b = band_.data();
  double *const y = work_.data();
  for (std::size_t i = 0; i < n; ++i)
    y[new_[i]] = x[i];
  for (std::size_t j = 0; j + 1 < n; ++j) {
    std::swap(y[j], y[pivot_[j]]);
    const std::size_t km = std::min<std::size_t>(kl, lower_end_[j] - j);
    const double *const col = b + j * ld + kv;
    for (std::size_t i = 1; i <= km; ++i)
      y[j + i] -= col[i] * y[j];
  }
  for (std::size_t j = n; j-- > 0;) {
    const double *const col = b + j * ld + kv; // (j, j); (j - i, j) at col[-i]
    y[j] /= col[0];
    const std::size_t top = std::min<std::size_t>(kv, j);
    for (std::size_t i = 1; i <= top; ++i)
      y[j - i] -= col[-static_cast<long>(i)] * y[j];
  }
  for (std::size_t i = 0; i < n; ++i)
    x[i] = y[new_[i]];
}

} // namespace fem
