#pragma once
// Verlet neighbour list with a skin: the half list of pairs (i < j) closer than
// r_i + r_j + skin, built from a CellGrid, kept until some particle has moved more than half
// the skin since the build.  Each pair carries the tangential force history of its contact
// (force on i, global frame); a rebuild carries histories over to the new list.
#include "cell_grid.h"
#include "vec3.h"

#include <cstdint>
#include <vector>

namespace dem {

class NeighbourList {
public:
  /// Builds the list for particles already sorted by `grid` (grid.sort + reorder).
  /// `new_index[old]` maps the particle indices of the previous build to the current ones, so
  /// that contact histories survive the re-ordering; pass an empty vector on the first build.
  void build(const CellGrid &grid, const std::vector<Vec3> &x, const std::vector<double> &r, double skin,
             const std::vector<std::uint32_t> &new_index);

  std::size_t n_pairs() const { return neighbours.size(); }

  std::vector<std::uint32_t> offsets;    ///< pairs of i are [offsets[i], offsets[i+1])
  std::vector<std::uint32_t> neighbours; ///< j > i of each pair
  std::vector<Vec3> history;             ///< tangential force on i (N), zero if not in contact

private:
  std::vector<std::uint32_t> old_offsets_, old_neighbours_;
  std::vector<Vec3> old_history_;
};

} // namespace dem
