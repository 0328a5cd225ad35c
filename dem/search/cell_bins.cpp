#include "dem/search/cell_bins.h"

namespace dem {

void CellBins::setup(const Vec3 &lo, const Vec3 &hi, double min_cell_edge, std::size_t max_cells) {
  grid_.setup({lo, hi}, min_cell_edge, max_cells);
  cells_.assign(grid_.n_cells(), {});
}

void CellBins::clear() {
  for (auto &cell : cells_)
    cell.clear();
}

void CellBins::insert(std::uint32_t item, const Vec3 &p) { cells_[grid_.cell_of(p)].push_back({p, item}); }

} // namespace dem
