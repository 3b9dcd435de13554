// Axis-aligned bounding-box tree over a fixed set of closed boxes.
//
// Boxes are min/max of input coordinates, so "boxes overlap" and "box contains point" are
// exact comparisons of doubles: a box test never misses a contact the exact predicates would
// find. Built once by median splits on the longest axis (O(n log n)), queried without
// allocation beyond a small stack; for_each_overlapping_pair joins the boxes with themselves
// by walking pairs of nodes, so each overlapping pair is met once.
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
  void include(const Box& other) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = other.lo[k] < lo[k] ? other.lo[k] : lo[k];
      hi[k] = other.hi[k] > hi[k] ? other.hi[k] : hi[k];
    }
  }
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

  // Calls visit(i, j) once for every unordered pair of distinct boxes i, j that overlap (i and
  // j in no particular order, pairs in no particular order): the self-join every box querying
  // the tree would give, at about half the cost and without the pairs' repeats.
  template <class Visit>
  void for_each_overlapping_pair(Visit&& visit) const;

 private:
  static constexpr int kLeafSize = 4;
  struct Node {
    Box box;
    int first = 0;  // leaf: first slot in order_; inner: index of the left child
    int count = 0;  // leaf: number of boxes; inner: 0 (right child = left child + 1)
  };
  void build(const std::vector<Box>& boxes);
  bool is_leaf(int node) const { return nodes_[node].count > 0; }
  double extent(int node) const {
    const Box& b = nodes_[node].box;
    return (b.hi[0] - b.lo[0]) + (b.hi[1] - b.lo[1]) + (b.hi[2] - b.lo[2]);
  }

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

template <class Visit>
void BoxTree::for_each_overlapping_pair(Visit&& visit) const {
  if (nodes_.empty()) return;
  struct Task {
    int a, b;  // a == b: pairs within one node; else pairs across two disjoint nodes
  };
  std::vector<Task> tasks{{0, 0}};
  while (!tasks.empty()) {
    const Task t = tasks.back();
    tasks.pop_back();
    const Node& na = nodes_[t.a];
    if (t.a == t.b) {
      if (na.count > 0) {
        for (int s = na.first; s < na.first + na.count; ++s)
          for (int u = s + 1; u < na.first + na.count; ++u)
            if (leaf_boxes_[s].overlaps(leaf_boxes_[u])) visit(order_[s], order_[u]);
      } else {
        tasks.push_back({na.first, na.first + 1});
        tasks.push_back({na.first + 1, na.first + 1});
        tasks.push_back({na.first, na.first});
      }
      continue;
    }
    const Node& nb = nodes_[t.b];
    if (!na.box.overlaps(nb.box)) continue;
    if (na.count > 0 && nb.count > 0) {
      for (int s = na.first; s < na.first + na.count; ++s) {
        if (!leaf_boxes_[s].overlaps(nb.box)) continue;
        for (int u = nb.first; u < nb.first + nb.count; ++u)
          if (leaf_boxes_[s].overlaps(leaf_boxes_[u])) visit(order_[s], order_[u]);
      }
      continue;
    }
    // Split the inner node, the larger one when both are.
    if (na.count == 0 && (nb.count > 0 || extent(t.a) >= extent(t.b))) {
      tasks.push_back({na.first + 1, t.b});
      tasks.push_back({na.first, t.b});
    } else {
      tasks.push_back({t.a, nb.first + 1});
      tasks.push_back({t.a, nb.first});
    }
  }
}

}  // namespace tetmesh::plc
