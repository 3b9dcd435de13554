// Insertion order for incremental Delaunay: BRIO rounds, each along a Hilbert curve.
//
// Amenta, Choi and Rote ("Incremental constructions con BRIO", SoCG 2003): inserting points in
// random rounds of doubling size keeps the expected cavity sizes of a random order, while
// sorting each round along a space-filling curve keeps consecutive points close, so the walk
// from the last inserted tet is short. The shuffle uses our own fixed-seed generator (not
// std::shuffle, whose algorithm differs between standard libraries) so the order, and hence
// the output, is the same on every platform and run.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tetmesh::delaunay {

// Hilbert index of a point with integer coordinates in [0, 2^bits) (bits <= 21).
std::uint64_t hilbert_key(std::uint32_t x, std::uint32_t y, std::uint32_t z, int bits);

// Indices 0..n-1 of `points` (3 doubles each) in BRIO + Hilbert order. Rounds are
// [0, n/2^k), ..., [n/4, n/2), [n/2, n); the first has at most `min_round` points. Which
// points form a round is fixed by a Fisher-Yates shuffle driven by SplitMix64 from `seed`;
// inside a round the points are in increasing Hilbert key of their cell in one cubic
// 2^21-per-axis grid over the bounding box, equal keys in increasing point index.
// When `point_keys` is given it receives each point's Hilbert key (indexed by point). With
// threads >= 2 (and n >= 65536) the work is shared between two threads; the result is the
// same for any `threads`.
std::vector<std::uint32_t> brio_order(const double* points, std::size_t n,
                                      std::size_t min_round = 64, std::uint64_t seed = 1,
                                      std::vector<std::uint64_t>* point_keys = nullptr,
                                      unsigned threads = 1);

// The rounds brio_order uses: 0 = starts[0] < starts[1] < ... < starts.back() = n.
std::vector<std::size_t> brio_rounds(std::size_t n, std::size_t min_round = 64);

}  // namespace tetmesh::delaunay
