// Axis-aligned bounding-box tree over a fixed set of closed boxes.
//
// Boxes are min/max of input coordinates, so "boxes overlap" and "box contains point" are
// exact comparisons of doubles: a box test never misses a contact the exact predicates would
// find. Built once by median splits on the longest axis (O(n log n)), queried without
// allocation beyond a small stack.
#pragma once

#include <array>
#include <cstddef>
#include <initializer_list>
#include <vector>

namespace tetmesh::plc {

struct Box {
  std::array<double, 3> lo{}, hi{};

  // The smallest box holding the given points (each double[3]).
  static Box around(std::initializer_list<const double*> points);
  void include(const Box& other);
  bool overlaps(const Box& other) const {
    for (int k = 0; k < 3; ++k)
      if (hi[k] < other.lo[k] || other.hi[k] < lo[k]) return false;
    return true;
  }
};

class BoxTree {
 public:
  explicit BoxTree(const std::vector<Box>& boxes);

  // Calls visit(i) for every box i (index into the constructor's vector) that overlaps query,
  // each once, in no particular order.
  template <class Visit>
  void for_each_overlap(const Box& query, Visit&& visit) const;

 private:
  static constexpr int kLeafSize = 4;
  struct Node {
    Box box;
    int first = 0;  // leaf: first slot in order_; inner: index of the left child
    int count = 0;  // leaf: number of boxes; inner: 0 (right child = left child + 1)
  };
  void build(const std::vector<Box>& boxes);

  std::vector<Node> nodes_;
  std::vector<int> order_;       // box indices, each leaf owning a contiguous range
  std::vector<Box> leaf_boxes_;  // boxes in order_'s order, for cache-friendly leaf scans
};

template <class Visit>
void BoxTree::for_each_overlap(const Box& query, Visit&& visit) const {
  if (nodes_.empty()) return;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (!node.box.overlaps(query)) continue;
    if (node.count > 0) {
      for (int s = node.first; s < node.first + node.count; ++s)
        if (leaf_boxes_[s].overlaps(query)) visit(order_[s]);
    } else {
      stack[top++] = node.first;
      stack[top++] = node.first + 1;
    }
  }
}

}  // namespace tetmesh::plc
