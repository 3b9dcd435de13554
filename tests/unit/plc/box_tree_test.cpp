#include "plc/box_tree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

namespace tetmesh::plc {
namespace {

// Random small boxes in a unit cube, some of them repeated and some flat (touching counts).
std::vector<Box> random_boxes(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> at(0, 1), size(0, 0.08);
  std::vector<Box> boxes;
  for (int i = 0; i < n; ++i) {
    if (i > 0 && i % 17 == 0) {
      boxes.push_back(boxes[static_cast<std::size_t>(i / 2)]);
      continue;
    }
    Box b;
    for (int k = 0; k < 3; ++k) {
      b.lo[k] = at(rng);
      b.hi[k] = b.lo[k] + (i % 5 == k ? 0.0 : size(rng));
    }
    boxes.push_back(b);
  }
  return boxes;
}

std::vector<std::pair<int, int>> brute_force_pairs(const std::vector<Box>& boxes) {
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j)
      if (boxes[i].overlaps(boxes[j])) pairs.emplace_back(static_cast<int>(i), static_cast<int>(j));
  return pairs;
}

TEST(BoxTree, OverlappingPairsAreTheBruteForcePairsEachOnce) {
  for (int n : {0, 1, 2, 5, 9, 64, 700}) {
    const std::vector<Box> boxes = random_boxes(n, 7u + static_cast<unsigned>(n));
    const BoxTree tree(boxes);
    std::vector<std::pair<int, int>> pairs;
    tree.for_each_overlapping_pair([&](int i, int j) {
      ASSERT_NE(i, j);
      pairs.emplace_back(std::min(i, j), std::max(i, j));
    });
    const std::size_t visited = pairs.size();
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    EXPECT_EQ(visited, pairs.size()) << n << " boxes: a pair was visited twice";
    EXPECT_EQ(pairs, brute_force_pairs(boxes)) << n << " boxes";
  }
}

TEST(BoxTree, OverlapQueriesMatchTheBruteForce) {
  const std::vector<Box> boxes = random_boxes(300, 3);
  const BoxTree tree(boxes);
  for (std::size_t q = 0; q < boxes.size(); q += 7) {
    std::vector<int> found;
    tree.for_each_overlap(boxes[q], [&](int i) { found.push_back(i); });
    std::sort(found.begin(), found.end());
    std::vector<int> expected;
    for (std::size_t i = 0; i < boxes.size(); ++i)
      if (boxes[i].overlaps(boxes[q])) expected.push_back(static_cast<int>(i));
    EXPECT_EQ(found, expected) << "query " << q;
  }
}

}  // namespace
}  // namespace tetmesh::plc
