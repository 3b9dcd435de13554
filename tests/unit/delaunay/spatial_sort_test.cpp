#include "delaunay/spatial_sort.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <utility>

#include "unit/delaunay/point_sets.h"

namespace tetmesh::delaunay {
namespace {

// Skilling's "Programming the Hilbert curve" (2004) written out bit by bit, as the reference
// for the table-driven hilbert_key.
std::uint64_t reference_hilbert_key(std::uint32_t x, std::uint32_t y, std::uint32_t z, int bits) {
  std::uint32_t X[3] = {x, y, z};
  const std::uint32_t top = 1u << (bits - 1);
  for (std::uint32_t q = top; q > 1; q >>= 1) {
    for (int i = 0; i < 3; ++i) {
      if (X[i] & q) {
        X[0] ^= q - 1;
      } else {
        const std::uint32_t t = (X[0] ^ X[i]) & (q - 1);
        X[0] ^= t;
        X[i] ^= t;
      }
    }
  }
  X[1] ^= X[0];
  X[2] ^= X[1];
  std::uint32_t t = 0;
  for (std::uint32_t q = top; q > 1; q >>= 1)
    if (X[2] & q) t ^= q - 1;
  std::uint64_t key = 0;
  for (int b = bits - 1; b >= 0; --b)
    for (int i = 0; i < 3; ++i) key = key << 1 | (((X[i] ^ t) >> b) & 1u);
  return key;
}

// What brio_order promises, computed the slow, obvious way: the Hilbert key of each point's
// cell in one cubic 2^21 grid over the bounding box; a Fisher-Yates shuffle driven by
// SplitMix64; each round sorted by (key, point index).
std::vector<std::uint64_t> reference_keys(const std::vector<double>& p) {
  const std::size_t n = p.size() / 3;
  if (n == 0) return {};
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a) lo[a] = hi[a] = p[a];
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[3 * i + a]);
      hi[a] = std::max(hi[a], p[3 * i + a]);
    }
  const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  const double cells = static_cast<double>((1u << 21) - 1);
  const double scale = extent > 0 ? cells / extent : 0.0;
  std::vector<std::uint64_t> keys(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t g[3];
    for (int a = 0; a < 3; ++a)
      g[a] = static_cast<std::uint32_t>(std::clamp((p[3 * i + a] - lo[a]) * scale, 0.0, cells));
    keys[i] = reference_hilbert_key(g[0], g[1], g[2], 21);
  }
  return keys;
}

std::vector<std::uint32_t> reference_order(const std::vector<double>& p, std::uint64_t seed) {
  const std::size_t n = p.size() / 3;
  std::vector<std::uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
  testing::Random r(seed);  // SplitMix64, the generator brio_order documents
  for (std::size_t i = n - 1; i > 0 && n > 0; --i) std::swap(order[i], order[r.next() % (i + 1)]);
  const std::vector<std::uint64_t> keys = reference_keys(p);
  const std::vector<std::size_t> starts = brio_rounds(n);
  for (std::size_t k = 0; k + 1 < starts.size(); ++k) {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> round;
    for (std::size_t i = starts[k]; i < starts[k + 1]; ++i)
      round.push_back({keys[order[i]], order[i]});
    std::sort(round.begin(), round.end());
    for (std::size_t i = starts[k]; i < starts[k + 1]; ++i) order[i] = round[i - starts[k]].second;
  }
  return order;
}

// brio_order on one and two threads, with and without keys, against the reference.
void expect_reference_order(const std::vector<double>& p, const char* name) {
  const std::size_t n = p.size() / 3;
  const std::vector<std::uint32_t> expected = reference_order(p, 1);
  const std::vector<std::uint64_t> expected_keys = reference_keys(p);
  for (unsigned threads : {1u, 2u}) {
    std::vector<std::uint64_t> keys = {42};  // stale contents must be replaced
    EXPECT_TRUE(brio_order(p.data(), n, 64, 1, &keys, threads) == expected)
        << name << ", " << threads << " thread(s), with keys";
    EXPECT_TRUE(keys == expected_keys) << name << ", " << threads << " thread(s)";
    EXPECT_TRUE(brio_order(p.data(), n, 64, 1, nullptr, threads) == expected)
        << name << ", " << threads << " thread(s), without keys";
  }
}

TEST(HilbertKey, MatchesBitByBitSkillingForEveryLevelCount) {
  testing::Random r(9);
  for (int bits = 1; bits <= 21; ++bits) {
    const std::uint32_t mask = (1u << bits) - 1;
    if (bits <= 4) {
      for (std::uint32_t x = 0; x <= mask; ++x)
        for (std::uint32_t y = 0; y <= mask; ++y)
          for (std::uint32_t z = 0; z <= mask; ++z)
            ASSERT_EQ(hilbert_key(x, y, z, bits), reference_hilbert_key(x, y, z, bits))
                << bits << " bits, cell " << x << " " << y << " " << z;
      continue;
    }
    for (int k = 0; k < 20000; ++k) {
      const std::uint32_t x = r.next() & mask, y = r.next() & mask, z = r.next() & mask;
      ASSERT_EQ(hilbert_key(x, y, z, bits), reference_hilbert_key(x, y, z, bits))
          << bits << " bits, cell " << x << " " << y << " " << z;
    }
    EXPECT_EQ(hilbert_key(mask, mask, mask, bits), reference_hilbert_key(mask, mask, mask, bits));
  }
}

TEST(HilbertKey, VisitsEveryCellOnceThroughFaceAdjacentSteps) {
  const int bits = 3, side = 1 << bits;
  std::vector<std::array<int, 3>> cell(side * side * side, {-1, -1, -1});
  for (int x = 0; x < side; ++x)
    for (int y = 0; y < side; ++y)
      for (int z = 0; z < side; ++z) {
        const std::uint64_t k = hilbert_key(x, y, z, bits);
        ASSERT_LT(k, cell.size());
        ASSERT_EQ(cell[k][0], -1) << "key " << k << " used twice";
        cell[k] = {x, y, z};
      }
  for (std::size_t k = 1; k < cell.size(); ++k) {
    int d = 0;
    for (int a = 0; a < 3; ++a) d += std::abs(cell[k][a] - cell[k - 1][a]);
    EXPECT_EQ(d, 1) << "keys " << k - 1 << " and " << k << " are not neighbours";
  }
}

TEST(BrioOrder, IsAPermutationAndDeterministic) {
  const auto p = testing::uniform_points(5000, 3);
  const auto a = brio_order(p.data(), 5000);
  const auto b = brio_order(p.data(), 5000);
  EXPECT_EQ(a, b);
  auto s = a;
  std::sort(s.begin(), s.end());
  for (std::uint32_t i = 0; i < 5000; ++i) ASSERT_EQ(s[i], i);
  EXPECT_NE(brio_order(p.data(), 5000, 64, 2), a);  // the seed matters
}

TEST(BrioOrder, LastRoundIsHalfThePointsInCurveOrder) {
  const auto p = testing::uniform_points(4096, 5);
  const auto o = brio_order(p.data(), 4096);
  // Consecutive points of one round are close: mean step far below the random mean (~0.66).
  double sum = 0;
  for (std::size_t i = 2049; i < 4096; ++i) {
    double d = 0;
    for (int k = 0; k < 3; ++k) d += std::pow(p[3 * o[i] + k] - p[3 * o[i - 1] + k], 2);
    sum += std::sqrt(d);
  }
  EXPECT_LT(sum / 2047, 0.15);
}

TEST(BrioRounds, HalveFromTheEndDownToAtMostMinRound) {
  for (std::size_t n : {0, 1, 64, 65, 1000, 1000000}) {
    const std::vector<std::size_t> s = brio_rounds(n, 64);
    ASSERT_GE(s.size(), 2u);
    EXPECT_EQ(s.front(), 0u);
    EXPECT_EQ(s.back(), n);
    EXPECT_LE(s[1], std::max<std::size_t>(n, 1) > 64 ? 64u : n) << n << " points";
    for (std::size_t k = 1; k + 1 < s.size(); ++k) EXPECT_EQ(s[k], s[k + 1] / 2) << n << " points";
  }
}

// The sizes reach the two-thread path (65536 points and more) and the bucket sorts' special
// cases: buckets of thousands (tight clusters), equal keys (duplicates, one point repeated).
TEST(BrioOrder, EqualsShuffleThenSortOfKeyAndIndexPerRound) {
  for (std::size_t n : {0, 1, 5, 64, 65, 1000})
    expect_reference_order(testing::uniform_points(n, 21), "uniform, small");
  // One round (n <= 64) has its own path: ties and a single repeated point there too.
  const std::vector<double> repeats = testing::duplicate_heavy_points(15, 25);
  ASSERT_LE(repeats.size(), 3u * 64);
  expect_reference_order(repeats, "duplicates, one round");
  expect_reference_order(std::vector<double>(3 * 40, 0.25), "one point 40 times");
  expect_reference_order(testing::uniform_points(70000, 22), "uniform 70000");
  expect_reference_order(testing::clustered_points(90000, 23), "clustered 90000");
  expect_reference_order(testing::duplicate_heavy_points(30000, 24), "duplicates");
  expect_reference_order(testing::lattice_points(42), "lattice 42^3");
  expect_reference_order(std::vector<double>(3 * 70000, 0.5), "one point 70000 times");
}

TEST(BrioOrder, TiesKeepPointOrderAndCallsRepeat) {
  // Every point 4 times: inside each round, equal keys must come in increasing point index.
  std::vector<double> p;
  const std::vector<double> base = testing::uniform_points(20000, 31);
  for (int copy = 0; copy < 4; ++copy) p.insert(p.end(), base.begin(), base.end());
  const std::size_t n = p.size() / 3;
  std::vector<std::uint64_t> keys;
  const auto o = brio_order(p.data(), n, 64, 1, &keys, 2);
  EXPECT_EQ(o, brio_order(p.data(), n, 64, 1, nullptr, 2));
  EXPECT_EQ(o, brio_order(p.data(), n, 64, 1, nullptr, 1));
  const std::vector<std::size_t> starts = brio_rounds(n);
  std::size_t ties = 0;
  for (std::size_t r = 0; r + 1 < starts.size(); ++r)
    for (std::size_t i = starts[r] + 1; i < starts[r + 1]; ++i) {
      ASSERT_LE(keys[o[i - 1]], keys[o[i]]) << "round " << r << " position " << i;
      if (keys[o[i - 1]] == keys[o[i]]) {
        ++ties;
        ASSERT_LT(o[i - 1], o[i]) << "tie at position " << i;
      }
    }
  EXPECT_GT(ties, 1000u);  // the case is really exercised
}

}  // namespace
}  // namespace tetmesh::delaunay
