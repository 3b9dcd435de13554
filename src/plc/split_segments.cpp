#include "plc/split_segments.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>

#include "plc/box_tree.h"
#include "plc/projection.h"

namespace tetmesh::plc {
namespace {

std::uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

template <class Visit>
void for_each_edge(const std::vector<int>& polygon, Visit&& visit) {
  const std::size_t n = polygon.size();
  if (n < 2) return;
  for (std::size_t i = 0; i < (n == 2 ? 1 : n); ++i) visit(polygon[i], polygon[(i + 1) % n]);
}

}  // namespace

std::size_t split_edges_at_vertices(const std::vector<double>& points,
                                    std::vector<PlcFacet>& facets) {
  auto at = [&](int v) { return points.data() + 3 * static_cast<std::size_t>(v); };
  // The distinct edges, sorted: bucketed by their smaller end (a counting sort), each vertex's
  // few keys then sorted in place.
  const std::size_t num_points = points.size() / 3;
  std::vector<std::size_t> start(num_points + 1, 0);
  for (const PlcFacet& facet : facets)
    for (const auto& polygon : facet.polygons)
      for_each_edge(polygon, [&](int a, int b) { ++start[static_cast<std::size_t>(std::min(a, b)) + 1]; });
  for (std::size_t v = 0; v < num_points; ++v) start[v + 1] += start[v];
  std::vector<std::uint64_t> keys(start[num_points]);
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (const PlcFacet& facet : facets)
      for (const auto& polygon : facet.polygons)
        for_each_edge(polygon, [&](int a, int b) {
          keys[fill[static_cast<std::size_t>(std::min(a, b))]++] = edge_key(a, b);
        });
  }
  for (std::size_t v = 0; v < num_points; ++v)
    std::sort(keys.begin() + static_cast<std::ptrdiff_t>(start[v]),
              keys.begin() + static_cast<std::ptrdiff_t>(start[v + 1]));
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  if (keys.empty()) return 0;
  auto ends = [](std::uint64_t key) {
    return std::pair<int, int>(static_cast<int>(key >> 32), static_cast<int>(key & 0xffffffffu));
  };

  std::vector<Box> boxes(keys.size());
  for (std::size_t e = 0; e < keys.size(); ++e) {
    auto [a, b] = ends(keys[e]);
    boxes[e] = Box::around({at(a), at(b)});
  }
  BoxTree tree(boxes);
  std::vector<std::pair<int, int>> inside;  // (edge, vertex)
  const int num_vertices = static_cast<int>(points.size() / 3);
  for (int v = 0; v < num_vertices; ++v) {
    tree.for_each_overlap(Box::around({at(v)}), [&](int e) {
      auto [a, b] = ends(keys[e]);
      if (v == a || v == b) return;
      if (collinear_3d(at(a), at(b), at(v)) && strictly_between(at(a), at(b), at(v)))
        inside.emplace_back(e, v);
    });
  }
  if (inside.empty()) return 0;

  // Each split edge's inner vertices in order from its smaller end: along any axis on which
  // the ends differ, coordinates of collinear points are monotone, so this order is exact.
  std::sort(inside.begin(), inside.end(), [&](const auto& x, const auto& y) {
    if (x.first != y.first) return x.first < y.first;
    auto [a, b] = ends(keys[x.first]);
    int k = 0;
    while (k < 2 && at(a)[k] == at(b)[k]) ++k;
    bool rising = at(a)[k] < at(b)[k];
    double cx = at(x.second)[k], cy = at(y.second)[k];
    return rising ? cx < cy : cx > cy;
  });
  auto inner_vertices = [&](int a, int b, std::vector<int>& out) {
    out.clear();
    std::uint64_t key = edge_key(a, b);
    int e = static_cast<int>(std::lower_bound(keys.begin(), keys.end(), key) - keys.begin());
    auto first = std::lower_bound(inside.begin(), inside.end(), std::pair<int, int>(e, -1),
                                  [](const auto& x, const auto& y) { return x.first < y.first; });
    for (auto it = first; it != inside.end() && it->first == e; ++it) out.push_back(it->second);
    if (a > b) std::reverse(out.begin(), out.end());  // listed from the smaller end
  };

  std::vector<int> between;
  for (PlcFacet& facet : facets) {
    std::vector<std::vector<int>> polygons;
    for (const auto& polygon : facet.polygons) {
      const std::size_t n = polygon.size();
      if (n == 1) {
        polygons.push_back(polygon);
        continue;
      }
      if (n == 2) {
        inner_vertices(polygon[0], polygon[1], between);
        int from = polygon[0];
        for (int v : between) {
          polygons.push_back({from, v});
          from = v;
        }
        polygons.push_back({from, polygon[1]});
        continue;
      }
      std::vector<int> split;
      for (std::size_t i = 0; i < n; ++i) {
        split.push_back(polygon[i]);
        inner_vertices(polygon[i], polygon[(i + 1) % n], between);
        split.insert(split.end(), between.begin(), between.end());
      }
      polygons.push_back(std::move(split));
    }
    facet.polygons = std::move(polygons);
  }
  return inside.size();
}

}  // namespace tetmesh::plc
