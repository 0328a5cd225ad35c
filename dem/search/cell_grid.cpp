#include "dem/search/cell_grid.h"

#include <algorithm>
#include <cmath>

namespace dem {

void CellGrid::setup(const std::vector<Vec3> &x, double min_edge, std::size_t max_cells) {
  Vec3 lo = Vec3::Constant(0.0), hi = Vec3::Constant(0.0);
  if (!x.empty()) {
    lo = hi = x[0];
    for (const Vec3 &p : x) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  double edge = min_edge;
  const Vec3 extent = hi - lo;
  auto count = [&](double e, int d) { return std::max(1, static_cast<int>(std::floor(extent[d] / e)) + 1); };
  while (static_cast<double>(count(edge, 0)) * count(edge, 1) * count(edge, 2) > static_cast<double>(max_cells))
    edge *= 1.26; // doubles the cell volume every step
  for (int d = 0; d < 3; ++d)
    n_[d] = count(edge, d);
  origin_ = lo;
  inv_edge_ = 1.0 / edge;
}

std::uint32_t CellGrid::cell_of(const Vec3 &p) const {
  int c[3];
  for (int d = 0; d < 3; ++d)
    c[d] = std::clamp(static_cast<int>((p[d] - origin_[d]) * inv_edge_), 0, n_[d] - 1);
  return static_cast<std::uint32_t>((c[2] * n_[1] + c[1]) * n_[0] + c[0]);
}

std::vector<std::uint32_t> CellGrid::sort(const std::vector<Vec3> &x) {
  const std::size_t n = x.size(), nc = n_cells();
  std::vector<std::uint32_t> cells(n);
  cell_start_.assign(nc + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cells[i] = cell_of(x[i]);
    ++cell_start_[cells[i] + 1];
  }
  for (std::size_t c = 0; c < nc; ++c)
    cell_start_[c + 1] += cell_start_[c];
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  std::vector<std::uint32_t> perm(n);
  sorted_cells_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t k = fill[cells[i]]++;
    perm[k] = static_cast<std::uint32_t>(i);
    sorted_cells_[k] = cells[i];
  }
  return perm;
}

} // namespace dem
