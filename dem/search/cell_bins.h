#pragma once
// Points binned into the cells of a fixed CellGrid, for algorithms that add points one at a
// time (random sequential addition) as well as rebuild all at once.  Each cell keeps its points
// contiguous, with a copy of their positions, so that a neighbour query streams through memory
// instead of chasing indices.  A point within one cell edge of p lies in p's cell or one of its
// 26 neighbours; points outside the grid's box fall into its boundary cells, so they are still
// found.
#include "dem/search/cell_grid.h"
#include "dem/common_names.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace dem {

class CellBins {
public:
  /// Covers the box [lo, hi] (m) with empty cells of edge >= min_cell_edge (m); at most about
  /// max_cells cells (CellGrid enlarges them if needed).
  void setup(const Vec3 &lo, const Vec3 &hi, double min_cell_edge, std::size_t max_cells);

  /// Empties every cell (keeping the memory).
  void clear();
  /// Adds item at position p (m).
  void insert(std::uint32_t item, const Vec3 &p);
  /// Calls visit(item, position) for every point in the cell of p and its neighbours, with the
  /// position the point was inserted at.
  template <class Visit> void for_each_near(const Vec3 &p, Visit &&visit) const;

private:
  struct Point {
    Vec3 x;
    std::uint32_t item;
  };
  CellGrid grid_;
  std::vector<std::vector<Point>> cells_;
};

template <class Visit> void CellBins::for_each_near(const Vec3 &p, Visit &&visit) const {
  const int nx = grid_.nx(), ny = grid_.ny(), nz = grid_.nz();
  const std::uint32_t c = grid_.cell_of(p);
  const int cx = static_cast<int>(c % nx), cy = static_cast<int>((c / nx) % ny),
            cz = static_cast<int>(c / (static_cast<std::uint32_t>(nx) * ny));
  for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, nz - 1); ++z)
    for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, ny - 1); ++y)
      for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, nx - 1); ++x)
        for (const Point &q : cells_[(z * ny + y) * nx + x])
          visit(q.item, q.x);
}

} // namespace dem
