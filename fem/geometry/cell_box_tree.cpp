#include "fem/geometry/cell_box_tree.h"

#include <algorithm>
#include <limits>
#include <queue>

namespace fem {

namespace {
constexpr std::uint32_t leaf_size = 4;

Box merge(const Box &a, const Box &b) {
  Box m;
  for (int i = 0; i < 3; ++i) {
    m.lo[i] = std::min(a.lo[i], b.lo[i]);
    m.hi[i] = std::max(a.hi[i], b.hi[i]);
  }
  return m;
}
} // namespace

void CellBoxTree::build(const std::vector<Box> &boxes) {
  nodes_.clear();
  order_.resize(boxes.size());
  for (unsigned int i = 0; i < boxes.size(); ++i)
    order_[i] = i;
  if (!boxes.empty())
    build_node(0, static_cast<std::uint32_t>(boxes.size()), boxes);
}

std::int32_t CellBoxTree::build_node(std::uint32_t begin, std::uint32_t end, const std::vector<Box> &boxes) {
  const auto index = static_cast<std::int32_t>(nodes_.size());
  nodes_.emplace_back();
  Box box = boxes[order_[begin]];
  for (std::uint32_t k = begin + 1; k < end; ++k)
    box = merge(box, boxes[order_[k]]);
  nodes_[index].box = box;
  if (end - begin <= leaf_size) {
    nodes_[index].begin = begin;
    nodes_[index].end = end;
    return index;
  }
  int axis = 0;
  for (int i = 1; i < 3; ++i)
    if (box.hi[i] - box.lo[i] > box.hi[axis] - box.lo[axis])
      axis = i;
  const std::uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](unsigned int a, unsigned int b) {
                     return boxes[a].lo[axis] + boxes[a].hi[axis] < boxes[b].lo[axis] + boxes[b].hi[axis];
                   });
  const std::int32_t left = build_node(begin, mid, boxes);
  const std::int32_t right = build_node(mid, end, boxes);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

void CellBoxTree::refit(const std::vector<Box> &boxes) {
  for (auto n = nodes_.rbegin(); n != nodes_.rend(); ++n) {
    if (n->left < 0) {
      n->box = boxes[order_[n->begin]];
      for (std::uint32_t k = n->begin + 1; k < n->end; ++k)
        n->box = merge(n->box, boxes[order_[k]]);
    } else
      n->box = merge(nodes_[n->left].box, nodes_[n->right].box);
  }
}

std::vector<unsigned int> CellBoxTree::cells_near(const std::array<double, 3> &p, double radius) const {
  std::vector<unsigned int> found;
  if (nodes_.empty())
    return found;
  const double r2 = radius * radius;
  std::vector<std::int32_t> stack{0};
  while (!stack.empty()) {
    const Node &n = nodes_[stack.back()];
    stack.pop_back();
    if (n.box.squared_distance(p) > r2)
      continue;
    if (n.left < 0)
      found.insert(found.end(), order_.begin() + n.begin, order_.begin() + n.end);
    else {
      stack.push_back(n.left);
      stack.push_back(n.right);
    }
  }
  return found;
}

unsigned int CellBoxTree::nearest(const std::array<double, 3> &p, const std::function<double(unsigned int)> &distance2,
                                  double &best_distance2) const {
  best_distance2 = std::numeric_limits<double>::infinity();
  unsigned int best = 0;
  using Entry = std::pair<double, std::int32_t>; // (box distance^2, node)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  if (!nodes_.empty())
    queue.push({nodes_[0].box.squared_distance(p), 0});
  while (!queue.empty()) {
    const auto [box_d2, index] = queue.top();
    queue.pop();
    if (box_d2 > best_distance2)
      break; // every remaining box is farther than the best cell
    const Node &n = nodes_[index];
    if (n.left < 0) {
      for (std::uint32_t k = n.begin; k < n.end; ++k) {
        const double d2 = distance2(order_[k]);
        if (d2 < best_distance2) {
          best_distance2 = d2;
          best = order_[k];
        }
      }
    } else {
      queue.push({nodes_[n.left].box.squared_distance(p), n.left});
      queue.push({nodes_[n.right].box.squared_distance(p), n.right});
    }
  }
  return best;
}

} // namespace fem
