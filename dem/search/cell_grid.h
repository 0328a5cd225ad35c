#pragma once
// Uniform grid of cubic cells over the particles' bounding box, used to sort particles into
// cell order (for memory locality) and to find candidate neighbours in adjacent cells.
// The cell edge is at least the largest interaction distance 2 r_max + skin, so every pair
// within reach lies in the same or an adjacent cell, whatever the size distribution.
#include "dem/common_names.h"

#include <cstdint>
#include <vector>

namespace dem {

class CellGrid {
public:
  /// Covers the bounding box of `x` with cells of edge >= min_cell_edge.  The cell count is
  /// limited to about max_cells (cells are enlarged if needed), so a far-flung particle costs
  /// speed, never memory or correctness.
  void setup(const std::vector<Vec3> &x, double min_cell_edge, std::size_t max_cells);

  /// Counting sort of the particles by cell: returns perm with new index k = old index perm[k]
  /// and fills cell_start() for the sorted order.  Ties keep their old order (stable), so the
  /// result is deterministic.
  std::vector<std::uint32_t> sort(const std::vector<Vec3> &x);

  std::uint32_t cell_of(const Vec3 &p) const;
  /// Particles of cell c (after sort) are [cell_start()[c], cell_start()[c+1]).
  const std::vector<std::uint32_t> &cell_start() const { return cell_start_; }
  /// Cell index of each particle in the sorted order.
  const std::vector<std::uint32_t> &sorted_cells() const { return sorted_cells_; }
  int nx() const { return n_[0]; }
  int ny() const { return n_[1]; }
  int nz() const { return n_[2]; }
  std::size_t n_cells() const { return static_cast<std::size_t>(n_[0]) * n_[1] * n_[2]; }

private:
  Vec3 origin_ = Vec3::Zero();
  double inv_edge_ = 1.0;
  int n_[3] = {1, 1, 1};
  std::vector<std::uint32_t> cell_start_;
  std::vector<std::uint32_t> sorted_cells_;
};

} // namespace dem
