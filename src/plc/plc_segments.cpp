#include "plc/plc_segments.h"

#include <algorithm>
#include <array>
#include <utility>

namespace tetmesh::plc {

std::vector<Segment> collect_segments(const std::vector<PlcFacet>& facets) {
  std::vector<std::array<int, 3>> edges;  // (a, b, facet)
  for (std::size_t f = 0; f < facets.size(); ++f) {
    for (const auto& polygon : facets[f].polygons) {
      const std::size_t n = polygon.size();
      if (n < 2) continue;
      for (std::size_t i = 0; i < (n == 2 ? 1 : n); ++i) {
        int a = polygon[i], b = polygon[(i + 1) % n];
        edges.push_back({std::min(a, b), std::max(a, b), static_cast<int>(f)});
      }
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<Segment> segments;
  for (const auto& e : edges) {
    if (segments.empty() || segments.back().a != e[0] || segments.back().b != e[1])
      segments.push_back(Segment{e[0], e[1], {}});
    segments.back().facets.push_back(e[2]);
  }
  return segments;
}

}  // namespace tetmesh::plc
