#pragma once
// A bounding-volume hierarchy of axis-aligned boxes, one box per membrane cell.  The tree's
// topology is built once from the boxes' centres (median splits along the longest axis); when
// the membrane moves only the boxes change, and refit() updates the hierarchy bottom-up in
// O(n_cells) without rebuilding it.  Plain arrays, no deal.II: the coupling can use it cheaply.
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace fem {

struct Box {
  std::array<double, 3> lo{}, hi{};
  /// Squared distance from p to the box (0 inside).
  double squared_distance(const std::array<double, 3> &p) const {
    double d2 = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double d = p[i] < lo[i] ? lo[i] - p[i] : (p[i] > hi[i] ? p[i] - hi[i] : 0.0);
      d2 += d * d;
    }
    return d2;
  }
};

class CellBoxTree {
public:
  /// Builds the hierarchy over boxes[i] for cell i.
  void build(const std::vector<Box> &boxes);
  /// New boxes (same cells, same order): refits the hierarchy.
  void refit(const std::vector<Box> &boxes);

  /// Cells whose box is within `radius` of p.
  std::vector<unsigned int> cells_near(const std::array<double, 3> &p, double radius) const;
  /// Best-first branch and bound: `distance2(cell)` returns the exact squared distance from the
  /// query point to a cell; boxes farther than the best found so far are pruned.  Returns the
  /// cell with the smallest distance2 (and its value through best_distance2).
  unsigned int nearest(const std::array<double, 3> &p, const std::function<double(unsigned int)> &distance2,
                       double &best_distance2) const;

private:
  struct Node {
    Box box;
    std::int32_t left = -1, right = -1; ///< children; -1 for a leaf
    std::uint32_t begin = 0, end = 0;   ///< leaf: range in order_
  };
  std::int32_t build_node(std::uint32_t begin, std::uint32_t end, const std::vector<Box> &boxes);

  std::vector<Node> nodes_;          ///< parents before children (refit runs backwards)
  std::vector<unsigned int> order_;  ///< cells, grouped by leaf
};

} // namespace fem
