#pragma once
// Verlet neighbour list with a skin: the half list of pairs (i < j) closer than
// r_i + r_j + skin, built from a CellGrid, kept until some particle has moved more than half
// the skin since the build.  Each pair carries the tangential force history of its contact
// (force on i, global frame); a rebuild carries histories over to the new list.
#include "dem/search/cell_grid.h"
#include "dem/common_names.h"

#include <cstdint>
#include <vector>

namespace dem {

/// The image rows of a periodic wedge, for NeighbourList::build.
struct ImageRows {
  const CellGrid *grid;        ///< the images sorted by cell: image g is row first + g
  std::uint32_t first;         ///< row of image 0 (= number of owned particles)
  const std::uint32_t *owner;  ///< owned row of image g
  const int *turn;             ///< k of image g, in [1, n)
  int sectors;                 ///< n
};

class NeighbourList {
public:
  /// Builds the list for particles already sorted by `grid` (grid.sort + reorder).
  /// `new_index[old]` maps the particle indices of the previous build to the current ones, so
  /// that contact histories survive the re-ordering; pass an empty vector on the first build.
  /// `images` adds the owned-image pairs (nullptr: none).
  void build(const CellGrid &grid, const std::vector<Vec3> &x, const std::vector<double> &r, double skin,
             const std::vector<std::uint32_t> &new_index, const ImageRows *images = nullptr);

  std::size_t n_pairs() const { return neighbours.size(); }

  std::vector<std::uint32_t> offsets;    ///< pairs of i are [offsets[i], offsets[i+1])
  std::vector<std::uint32_t> neighbours; ///< j > i of each pair
  std::vector<Vec3> history;             ///< tangential force on i (N), zero if not in contact
  /// Self-mirror pairs (i, image n/2 of i) of a wedge with even n, with their histories.
  std::vector<std::uint32_t> mirror_first, mirror_second;
  std::vector<Vec3> mirror_history;

private:
  void add_image_pairs(const ImageRows &images, std::uint32_t i, int cx, int cy, int cz, const std::vector<Vec3> &x,
                       const std::vector<double> &r, double skin);

  std::vector<std::uint32_t> old_offsets_, old_neighbours_;
  std::vector<Vec3> old_history_;
};

} // namespace dem
