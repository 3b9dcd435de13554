#include "delaunay/spatial_sort.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <future>
#include <memory>
#include <thread>
#include <utility>

#include "memory/huge_pages.h"

namespace tetmesh::delaunay {
namespace {

constexpr int kHilbertBits = 21;  // 3 * 21 = 63 bits of key
constexpr int kKeyBits = 3 * kHilbertBits;

// SplitMix64 (Steele, Lea, Flood 2014): tiny, fixed, good enough for shuffling.
std::uint64_t next_random(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// ---- Hilbert key as a finite-state machine -------------------------------------------------
//
// J. Skilling, "Programming the Hilbert curve" (AIP Conf. Proc. 707, 2004) turns the axes into
// the "transposed" Hilbert index level by level, most significant first. What level b does to
// the bits below b is a signed permutation of the axes (swap the low bits of axis 0 and axis i,
// or invert those of axis 0), and the final Gray-code step XORs every level with the parity of
// the third transposed axis over the levels above it. So one level's 3 key bits depend only on
// its 3 input bits and a state = (signed axis permutation, parity), and the key is a walk
// through a small table. Skilling's loop branches on every input bit (60 unpredictable
// branches a point); the table walk takes two levels a step and has no branches.
struct Orientation {
  std::array<std::uint8_t, 3> axis{0, 1, 2};  // transposed axis j reads input axis axis[j]
  std::array<std::uint8_t, 3> flip{0, 0, 0};  // ... inverted when flip[j]
  std::uint8_t parity = 0;                    // Gray-code parity of the levels above
  // A distinct number below 1024 for each state (2 bits an axis, 1 a flip, 1 the parity).
  constexpr unsigned code() const {
    return static_cast<unsigned>(axis[0] | axis[1] << 2 | axis[2] << 4 | flip[0] << 6 |
                                 flip[1] << 7 | flip[2] << 8 | parity << 9);
  }
};

constexpr void swap_bytes(std::uint8_t& a, std::uint8_t& b) {  // std::swap is constexpr from C++20
  const std::uint8_t t = a;
  a = b;
  b = t;
}

// One level of Skilling's algorithm. `octant` = x << 2 | y << 1 | z (the level's input bits);
// returns the level's 3 key bits and updates `s` for the levels below.
constexpr unsigned hilbert_level(Orientation& s, unsigned octant) {
  unsigned v[3] = {0, 0, 0};
  for (int j = 0; j < 3; ++j) v[j] = ((octant >> (2 - s.axis[j])) & 1u) ^ s.flip[j];
  for (int i = 0; i < 3; ++i) {
    if (v[i]) {
      s.flip[0] ^= 1;
    } else {
      swap_bytes(s.axis[0], s.axis[i]);
      swap_bytes(s.flip[0], s.flip[i]);
    }
  }
  const unsigned g0 = v[0], g1 = v[1] ^ v[0], g2 = v[2] ^ v[1] ^ v[0];  // Gray decode
  const unsigned p = s.parity;
  s.parity ^= static_cast<std::uint8_t>(g2);
  return ((g0 ^ p) << 2) | ((g1 ^ p) << 1) | (g2 ^ p);
}

// Entries are (next state << 6) | key bits, so (entry & ~63) | next input bits indexes the
// next step directly. States are numbered in the order they are first reached from state 0.
// Built at compile time (at run time it was most of a small -p run's instructions).
constexpr int kMaxHilbertStates = 96;  // signed axis permutations (48) times the parity
struct HilbertTable {
  std::array<std::uint16_t, 8> first{};  // one level from the start state (odd level counts)
  // Two levels: [state * 64 + (octant_hi << 3 | octant_lo)].
  std::array<std::uint16_t, 64 * kMaxHilbertStates> pair{};
  int states = 0;
};

constexpr HilbertTable build_hilbert_table() {
  std::array<Orientation, kMaxHilbertStates> states{};
  int count = 1;
  std::array<std::uint16_t, 1024> number_of{};  // state numbers by code, 0 = not reached yet
  number_of[states[0].code()] = 1;
  HilbertTable t;
  auto number = [&](const Orientation& s) {
    std::uint16_t& n = number_of[s.code()];
    if (n == 0) {
      states[static_cast<std::size_t>(count++)] = s;
      n = static_cast<std::uint16_t>(count);
    }
    return static_cast<unsigned>(n - 1);
  };
  for (unsigned o = 0; o < 8; ++o) {
    Orientation s;
    const unsigned digit = hilbert_level(s, o);
    t.first[o] = static_cast<std::uint16_t>(number(s) << 6 | digit);
  }
  for (int k = 0; k < count; ++k) {  // count grows while new states appear
    for (unsigned o = 0; o < 64; ++o) {
      Orientation s = states[static_cast<std::size_t>(k)];
      const unsigned hi = hilbert_level(s, o >> 3);
      const unsigned lo = hilbert_level(s, o & 7u);
      const unsigned next = number(s);
      t.pair[static_cast<std::size_t>(64 * k) + o] =
          static_cast<std::uint16_t>(next << 6 | hi << 3 | lo);
    }
  }
  t.states = count;
  return t;
}

constexpr HilbertTable kHilbertTable = build_hilbert_table();

const HilbertTable& hilbert_table() { return kHilbertTable; }

// Spreads the low 21 bits of v to bits 0, 3, 6, ... (the usual "magic bits" interleave).
inline std::uint64_t spread_bits(std::uint32_t v) {
  std::uint64_t x = v & 0x1FFFFFu;
  x = (x | x << 32) & 0x001F00000000FFFFull;
  x = (x | x << 16) & 0x001F0000FF0000FFull;
  x = (x | x << 8) & 0x100F00F00F00F00Full;
  x = (x | x << 4) & 0x10C30C30C30C30C3ull;
  x = (x | x << 2) & 0x1249249249249249ull;
  return x;
}

inline std::uint64_t morton(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  return spread_bits(x) << 2 | spread_bits(y) << 1 | spread_bits(z);
}

std::uint64_t table_key(const HilbertTable& t, std::uint64_t m, int bits) {
  std::uint64_t key = 0;
  unsigned entry = 0;  // state 0, no key bits
  int b = bits;
  if (b & 1) {
    --b;
    entry = t.first[(m >> (3 * b)) & 7u];
    key = entry & 7u;
  }
  while (b > 0) {
    b -= 2;
    entry = t.pair[(entry & ~63u) | ((m >> (3 * b)) & 63u)];
    key = key << 6 | (entry & 63u);
  }
  return key;
}

// ---- Keys of the input points ---------------------------------------------------------------

// One cubic grid over the bounding box: the same scale on every axis keeps the curve isotropic.
struct Grid {
  double lo[3];
  double scale;
};

constexpr double kCells = static_cast<double>((1u << kHilbertBits) - 1);

Grid bounding_grid(const double* points, std::size_t n) {
  Grid g;
  double hi[3];
  for (int a = 0; a < 3; ++a) g.lo[a] = hi[a] = points[a];
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) {
      g.lo[a] = std::min(g.lo[a], points[3 * i + a]);
      hi[a] = std::max(hi[a], points[3 * i + a]);
    }
  const double extent = std::max({hi[0] - g.lo[0], hi[1] - g.lo[1], hi[2] - g.lo[2]});
  g.scale = extent > 0 && std::isfinite(extent) ? kCells / extent : 0.0;
  return g;
}

inline std::uint64_t point_morton(const double* p, const Grid& g) {
  std::uint32_t c[3];
  for (int a = 0; a < 3; ++a)
    c[a] = static_cast<std::uint32_t>(std::clamp((p[a] - g.lo[a]) * g.scale, 0.0, kCells));
  return morton(c[0], c[1], c[2]);
}

// Keys of points [begin, end). The table walk is a chain of dependent loads; four walks in
// lockstep overlap their latencies (1M keys: 21 ms one at a time, 13 ms four at a time).
void compute_keys(const double* points, std::size_t begin, std::size_t end, const Grid& g,
                  std::uint64_t* keys) {
  const HilbertTable& t = hilbert_table();
  constexpr int kLanes = 4;
  static_assert(kHilbertBits % 2 == 1, "the walk below starts with one single level");
  std::size_t i = begin;
  for (; i + kLanes <= end; i += kLanes) {
    std::uint64_t m[kLanes], key[kLanes];
    unsigned entry[kLanes];
    for (int u = 0; u < kLanes; ++u) {
      m[u] = point_morton(points + 3 * (i + u), g);
      entry[u] = t.first[m[u] >> (kKeyBits - 3)];
      key[u] = entry[u] & 7u;
    }
    for (int b = kKeyBits - 3; b > 0;) {
      b -= 6;
      for (int u = 0; u < kLanes; ++u) {
        entry[u] = t.pair[(entry[u] & ~63u) | ((m[u] >> b) & 63u)];
        key[u] = key[u] << 6 | (entry[u] & 63u);
      }
    }
    for (int u = 0; u < kLanes; ++u) keys[i + u] = key[u];
  }
  for (; i < end; ++i) keys[i] = table_key(t, point_morton(points + 3 * i, g), kHilbertBits);
}

// ---- Sorting one bucket ---------------------------------------------------------------------

struct Keyed {
  std::uint64_t key;
  std::uint32_t point;
};

constexpr std::size_t kInsertionSortMax = 16;
constexpr int kMaxDigitBits = 8;

// Sorts a[0, n) by key, stably, knowing that the keys agree above bit `bits`. Stable all the
// way, so equal keys stay in the order they came (point order): the result is the (key, point)
// order whatever the bucket sizes. MSD radix with a digit about as wide as log2(n), so the
// sub-buckets are tiny; constant digits cost one counting pass. `tmp` has room for n entries.
void sort_bucket(Keyed* a, std::size_t n, int bits, Keyed* tmp) {
  if (n <= kInsertionSortMax) {
    for (std::size_t i = 1; i < n; ++i) {
      const Keyed x = a[i];
      std::size_t j = i;
      for (; j > 0 && a[j - 1].key > x.key; --j) a[j] = a[j - 1];
      a[j] = x;
    }
    return;
  }
  int width = 1;
  while (width < kMaxDigitBits && (std::size_t{1} << width) < n) ++width;
  std::uint32_t count[(1u << kMaxDigitBits) + 1];
  while (bits > 0) {
    const int shift = std::max(0, bits - width);
    const std::size_t digits = std::size_t{1} << (bits - shift);
    const std::uint64_t mask = digits - 1;
    std::fill(count, count + digits + 1, 0u);
    for (std::size_t i = 0; i < n; ++i) ++count[((a[i].key >> shift) & mask) + 1];
    bits = shift;
    if (std::find(count + 1, count + digits + 1, n) != count + digits + 1) continue;
    for (std::size_t d = 1; d <= digits; ++d) count[d] += count[d - 1];
    for (std::size_t i = 0; i < n; ++i) tmp[count[(a[i].key >> shift) & mask]++] = a[i];
    std::copy(tmp, tmp + n, a);  // count[d] is now where digit d ends
    std::size_t from = 0;
    for (std::size_t d = 0; d < digits; ++d) {
      if (count[d] - from > 1) sort_bucket(a + from, count[d] - from, bits, tmp);
      from = count[d];
    }
    return;
  }
  // All keys equal: already in point order.
}

// A hint to start loading *p; compilers without the builtin just skip it.
inline void prefetch(const void* p) {
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(p);
#else
  (void)p;
#endif
}

// Runs f(0) and f(1), on two threads when `two`.
template <class F>
void run_halves(bool two, F&& f) {
  if (!two) {
    f(0);
    f(1);
    return;
  }
  std::thread other([&] { f(1); });
  f(0);
  other.join();
}

}  // namespace

std::uint64_t hilbert_key(std::uint32_t x, std::uint32_t y, std::uint32_t z, int bits) {
  return table_key(hilbert_table(), morton(x, y, z), bits);
}

std::vector<std::size_t> brio_rounds(std::size_t n, std::size_t min_round) {
  // Halve from the end until the first round is small.
  std::vector<std::size_t> starts;
  std::size_t begin = n;
  while (begin > min_round) {
    begin /= 2;
    starts.push_back(begin);
  }
  starts.push_back(0);
  std::reverse(starts.begin(), starts.end());
  starts.push_back(n);
  return starts;
}

// Every round is sorted by (key, point index), as a std::sort of (key, index) pairs would, but
// in linear time and with little fresh memory (first touches of memory are slow here):
//   1. shuffle `order` and note each point's round; meanwhile compute the keys in input order
//      (sequential reads of the points);
//   2. counting sort of the point indices, in index order, into `order` by bucket = (round,
//      top bits of the key), about kBucketSize points a bucket;
//   3. sort each bucket by key (stably) in a small buffer.
// Every step is stable and the buckets are independent, so the result is the same on one
// thread or two.
namespace {

// One round (n <= min_round, the facets triangulate_2d meshes): the shuffle decides nothing and
// there is one bucket, so the order is the points by (key, index); a stable insertion sort
// from index order gives it without the rounds' and buckets' arrays.
std::vector<std::uint32_t> single_round_order(const double* points, std::size_t n,
                                              std::vector<std::uint64_t>* point_keys,
                                              std::vector<std::uint32_t> order) {
  std::vector<std::uint64_t> own_keys;
  std::vector<std::uint64_t>& keys = point_keys ? *point_keys : own_keys;
  keys.resize(n);
  compute_keys(points, 0, n, bounding_grid(points, n), keys.data());
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t p = static_cast<std::uint32_t>(i);
    std::size_t j = i;
    for (; j > 0 && keys[order[j - 1]] > keys[p]; --j) order[j] = order[j - 1];
    order[j] = p;
  }
  return order;
}

}  // namespace

std::vector<std::uint32_t> brio_order(const double* points, std::size_t n, std::size_t min_round,
                                      std::uint64_t seed, std::vector<std::uint64_t>* point_keys,
                                      unsigned threads) {
  std::vector<std::uint32_t> order;
  memory::reserve_huge(order, n);
  order.resize(n);
  if (n == 0) {
    if (point_keys) point_keys->clear();
    return order;
  }
  if (n <= min_round) return single_round_order(points, n, point_keys, std::move(order));
  const bool two = threads >= 2 && n >= 65536;  // below that a thread costs more than it saves
  const std::vector<std::size_t> starts = brio_rounds(n, min_round);
  const std::size_t rounds = starts.size() - 1;

  std::vector<std::uint64_t> own_keys;
  std::vector<std::uint64_t>& keys = point_keys ? *point_keys : own_keys;
  memory::reserve_huge(keys, n);
  keys.resize(n);
  std::unique_ptr<std::uint8_t[]> round_of(new std::uint8_t[n]);  // by point

  // 1. Thread 0 shuffles (Fisher-Yates with our own generator), thread 1 finds the grid; then
  // both compute keys, thread 1 the larger share (the shuffle takes about as long as the
  // bounding box and 3/8 of the keys).
  auto shuffle = [&] {
    for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
    std::uint64_t state = seed;
    for (std::size_t i = n - 1; i > 0; --i) {
      const std::size_t j = static_cast<std::size_t>(next_random(state) % (i + 1));
      std::swap(order[i], order[j]);
    }
    for (std::size_t r = 0; r < rounds; ++r)
      for (std::size_t i = starts[r]; i < starts[r + 1]; ++i)
        round_of[order[i]] = static_cast<std::uint8_t>(r);
  };
  if (two) {
    const std::size_t key_split = n / 8 * 5;
    std::promise<Grid> grid_promise;
    std::shared_future<Grid> grid = grid_promise.get_future().share();
    run_halves(true, [&](int h) {
      if (h == 0) {
        shuffle();
        compute_keys(points, key_split, n, grid.get(), keys.data());
      } else {
        grid_promise.set_value(bounding_grid(points, n));
        compute_keys(points, 0, key_split, grid.get(), keys.data());
      }
    });
  } else {
    shuffle();
    compute_keys(points, 0, n, bounding_grid(points, n), keys.data());
  }

  // 2. Round r gets 2^bucket_bits[r] buckets, one per value of the key's top bits.
  constexpr std::size_t kBucketSize = 64;
  std::vector<int> bucket_bits(rounds);
  std::vector<std::size_t> first_bucket(rounds + 1, 0);
  for (std::size_t r = 0; r < rounds; ++r) {
    int b = 0;
    while (b < 24 && (kBucketSize << b) < starts[r + 1] - starts[r]) ++b;
    bucket_bits[r] = b;
    first_bucket[r + 1] = first_bucket[r] + (std::size_t{1} << b);
  }
  const std::size_t buckets = first_bucket[rounds];
  auto bucket_of = [&](std::size_t p) {
    const std::size_t r = round_of[p];
    return first_bucket[r] + static_cast<std::size_t>(keys[p] >> (kKeyBits - bucket_bits[r]));
  };
  // Each half counts its own points and writes them after the first half's, so the result
  // does not depend on the split.
  const std::size_t mid = n / 2;
  std::vector<std::uint32_t> next[2] = {std::vector<std::uint32_t>(buckets, 0),
                                        std::vector<std::uint32_t>(buckets, 0)};
  run_halves(two, [&](int h) {
    std::uint32_t* c = next[h].data();
    for (std::size_t p = h ? mid : 0, end = h ? n : mid; p < end; ++p) ++c[bucket_of(p)];
  });
  std::vector<std::size_t> bucket_start(buckets + 1);
  std::size_t sum = 0;
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::uint32_t c0 = next[0][b], c1 = next[1][b];
    bucket_start[b] = sum;
    next[0][b] = static_cast<std::uint32_t>(sum);  // now where each half writes next
    next[1][b] = static_cast<std::uint32_t>(sum + c0);
    sum += c0 + c1;
  }
  bucket_start[buckets] = n;
  run_halves(two, [&](int h) {
    std::uint32_t* c = next[h].data();
    for (std::size_t p = h ? mid : 0, end = h ? n : mid; p < end; ++p)
      order[c[bucket_of(p)]++] = static_cast<std::uint32_t>(p);
  });

  // 3. The halves split the buckets near the middle point.
  const std::size_t split_bucket = static_cast<std::size_t>(
      std::lower_bound(bucket_start.begin(), bucket_start.end(), mid) - bucket_start.begin());
  std::vector<Keyed> buffers[2];  // a bucket, then sort_bucket's scratch (allocated here, so
                                  // that a bad_alloc is thrown on the caller's thread)
  for (int h = 0; h < 2; ++h) {
    std::size_t largest = 0;
    for (std::size_t b = h ? split_bucket : 0; b < (h ? buckets : split_bucket); ++b)
      largest = std::max(largest, bucket_start[b + 1] - bucket_start[b]);
    buffers[h].resize(2 * largest);
  }
  run_halves(two, [&](int h) {
    const std::size_t b_begin = h ? split_bucket : 0, b_end = h ? buckets : split_bucket;
    std::vector<Keyed>& buffer = buffers[h];
    std::size_t r = 0;
    for (std::size_t b = b_begin; b < b_end; ++b) {
      while (first_bucket[r + 1] <= b) ++r;
      std::uint32_t* bucket = order.data() + bucket_start[b];
      const std::size_t size = bucket_start[b + 1] - bucket_start[b];
      for (std::size_t i = 0; i < size; ++i) buffer[i] = {keys[bucket[i]], bucket[i]};
      // The keys are read in random order: ask for the next bucket's while this one sorts
      // (a third off this step's time on 1M points).
      if (b + 1 < b_end)
        for (std::size_t i = bucket_start[b + 1]; i < bucket_start[b + 2]; ++i)
          prefetch(&keys[order[i]]);
      sort_bucket(buffer.data(), size, kKeyBits - bucket_bits[r], buffer.data() + size);
      for (std::size_t i = 0; i < size; ++i) bucket[i] = buffer[i].point;
    }
  });
  return order;
}

}  // namespace tetmesh::delaunay
