#include "plc/plc_segments.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>

namespace tetmesh::plc {

// Edges are bucketed by their smaller end (a counting sort), so only each vertex's few edges
// are sorted: the same order as sorting every (a, b, facet) triple, in linear time.
std::vector<Segment> collect_segments(const std::vector<PlcFacet>& facets) {
  int num_vertices = 0;
  std::size_t num_edges = 0;
  for (const PlcFacet& facet : facets)
    for (const auto& polygon : facet.polygons) {
      for (int v : polygon) num_vertices = std::max(num_vertices, v + 1);
      num_edges += polygon.size() < 2 ? 0 : (polygon.size() == 2 ? 1 : polygon.size());
    }
  auto for_each_edge = [&facets](auto&& visit) {
    for (std::size_t f = 0; f < facets.size(); ++f) {
      for (const auto& polygon : facets[f].polygons) {
        const std::size_t n = polygon.size();
        if (n < 2) continue;
        for (std::size_t i = 0; i < (n == 2 ? 1 : n); ++i) {
          const int a = polygon[i], b = polygon[(i + 1) % n];
          visit(std::min(a, b), std::max(a, b), static_cast<int>(f));
        }
      }
    }
  };
  std::vector<std::size_t> start(static_cast<std::size_t>(num_vertices) + 1, 0);
  for_each_edge([&](int a, int, int) { ++start[static_cast<std::size_t>(a) + 1]; });
  for (std::size_t v = 0; v < static_cast<std::size_t>(num_vertices); ++v) start[v + 1] += start[v];
  // (b, facet) of each edge in its bucket, as one key that sorts like the pair.
  std::vector<std::uint64_t> keys(num_edges);
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for_each_edge([&](int a, int b, int f) {
    keys[fill[static_cast<std::size_t>(a)]++] =
        (static_cast<std::uint64_t>(static_cast<std::uint32_t>(b)) << 32) |
        static_cast<std::uint32_t>(f);
  });
  std::vector<Segment> segments;
  segments.reserve(num_edges);  // at most one per edge key
  for (std::size_t a = 0; a < static_cast<std::size_t>(num_vertices); ++a) {
    const auto first = keys.begin() + static_cast<std::ptrdiff_t>(start[a]);
    const auto last = keys.begin() + static_cast<std::ptrdiff_t>(start[a + 1]);
    std::sort(first, last);
    for (auto it = first; it != last; ++it) {
      if (it != first && *it == *(it - 1)) continue;
      const int b = static_cast<int>(*it >> 32), f = static_cast<int>(*it & 0xffffffffu);
      if (segments.empty() || segments.back().a != static_cast<int>(a) ||
          segments.back().b != b) {
        segments.push_back(Segment{static_cast<int>(a), b, {}});
        segments.back().facets.reserve(2);  // most segments bound two facets
      }
      segments.back().facets.push_back(f);
    }
  }
  return segments;
}

}  // namespace tetmesh::plc
