#include "plc/facet_triangles.h"

#include <algorithm>

#include "plc/projection.h"
#include "plc/triangulate_2d.h"

namespace tetmesh::plc {

FacetGraph facet_graph(const Plc& plc, const PlcFacet& facet) {
  FacetGraph g;
  std::vector<int>& verts = g.verts;
  for (const auto& polygon : facet.polygons) verts.insert(verts.end(), polygon.begin(), polygon.end());
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  auto local = [&](int v) {
    return static_cast<int>(std::lower_bound(verts.begin(), verts.end(), v) - verts.begin());
  };
  for (int v : verts) {
    const Point2 q = drop_axis(plc.point(v), facet.drop_axis);
    g.graph.xy.insert(g.graph.xy.end(), q.begin(), q.end());
  }
  for (const auto& polygon : facet.polygons) {
    const std::size_t n = polygon.size();
    if (n < 2) continue;
    for (std::size_t i = 0; i < (n == 2 ? 1 : n); ++i) {
      g.graph.edges.push_back(local(polygon[i]));
      g.graph.edges.push_back(local(polygon[(i + 1) % n]));
    }
  }
  for (std::size_t h = 0; h + 2 < facet.holes.size(); h += 3) {
    const Point2 q = drop_axis(&facet.holes[h], facet.drop_axis);
    g.graph.holes.insert(g.graph.holes.end(), q.begin(), q.end());
  }
  return g;
}

std::vector<FacetTriangle> facet_triangles(const Plc& plc) {
  std::vector<FacetTriangle> out;
  for (std::size_t f = 0; f < plc.facets.size(); ++f) {
    const PlcFacet& facet = plc.facets[f];
    const FacetGraph g = facet_graph(plc, facet);
    const std::vector<int>& verts = g.verts;
    const Graph2d& graph = g.graph;
    const std::vector<int> tris = triangulate_2d(graph);
    for (std::size_t i = 0; i + 2 < tris.size(); i += 3) {
      FacetTriangle t;
      for (int k = 0; k < 3; ++k) t.v[k] = verts[static_cast<std::size_t>(tris[i + k])];
      t.facet = static_cast<int>(f);
      out.push_back(t);
    }
  }
  return out;
}

}  // namespace tetmesh::plc
