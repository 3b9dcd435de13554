#include "plc/box_tree.h"

#include <algorithm>
#include <limits>

namespace tetmesh::plc {

Box Box::around(std::initializer_list<const double*> points) {
  Box box;
  box.lo.fill(std::numeric_limits<double>::infinity());
  box.hi.fill(-std::numeric_limits<double>::infinity());
  for (const double* p : points) {
    for (int k = 0; k < 3; ++k) {
      box.lo[k] = std::min(box.lo[k], p[k]);
      box.hi[k] = std::max(box.hi[k], p[k]);
    }
  }
  return box;
}

BoxTree::BoxTree(const std::vector<Box>& boxes) {
  if (boxes.empty()) return;
  order_.resize(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) order_[i] = static_cast<int>(i);
  nodes_.reserve(boxes.size());  // median splits with leaves of 2..4 boxes: fewer nodes than boxes
  build(boxes);
  leaf_boxes_.resize(boxes.size());
  for (std::size_t s = 0; s < order_.size(); ++s) leaf_boxes_[s] = boxes[order_[s]];
}

// Without recursion (deep inputs must not overflow the call stack). Children are allocated as a
// pair so that the right child is always left + 1.
void BoxTree::build(const std::vector<Box>& boxes) {
  struct Task {
    int node, first, count;
  };
  // Box centres, 3 per box, computed once rather than in every comparison of every split.
  std::vector<double> centres(3 * boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (int k = 0; k < 3; ++k) centres[3 * i + k] = 0.5 * boxes[i].lo[k] + 0.5 * boxes[i].hi[k];
  nodes_.emplace_back();
  std::vector<Task> tasks{{0, 0, static_cast<int>(boxes.size())}};
  while (!tasks.empty()) {
    Task t = tasks.back();
    tasks.pop_back();
    Box box = boxes[order_[t.first]];
    for (int s = t.first + 1; s < t.first + t.count; ++s) box.include(boxes[order_[s]]);
    nodes_[t.node].box = box;
    if (t.count <= kLeafSize) {
      nodes_[t.node].first = t.first;
      nodes_[t.node].count = t.count;
      continue;
    }
    int axis = 0;
    for (int k = 1; k < 3; ++k)
      if (box.hi[k] - box.lo[k] > box.hi[axis] - box.lo[axis]) axis = k;
    int half = t.count / 2;
    const double* along = centres.data() + axis;
    std::nth_element(order_.begin() + t.first, order_.begin() + t.first + half,
                     order_.begin() + t.first + t.count,
                     [along](int i, int j) { return along[3 * i] < along[3 * j]; });
    int left = static_cast<int>(nodes_.size());
    nodes_.emplace_back();
    nodes_.emplace_back();
    nodes_[t.node].first = left;
    nodes_[t.node].count = 0;
    tasks.push_back({left, t.first, half});
    tasks.push_back({left + 1, t.first + half, t.count - half});
  }
}

}  // namespace tetmesh::plc
