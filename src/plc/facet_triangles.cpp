#include "plc/facet_triangles.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "plc/projection.h"
#include "plc/triangulate_2d.h"
#include "predicates/predicates.h"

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

namespace {

// A facet that is one triangle with no holes (most facets of surface files): the triangle
// triangulate_2d gives it (its lone-triangle case: the sorted corners, turned counterclockwise
// in the projection), without building the graph. False when the facet is anything else or the
// shortcut cannot decide (collinear or non-finite corners: triangulate_2d settles those).
bool lone_triangle(const Plc& plc, const PlcFacet& facet, int f, std::vector<FacetTriangle>& out) {
  if (facet.polygons.size() != 1 || facet.polygons[0].size() != 3 || !facet.holes.empty())
    return false;
  int v[3] = {facet.polygons[0][0], facet.polygons[0][1], facet.polygons[0][2]};
  std::sort(v, v + 3);
  if (v[0] == v[1] || v[1] == v[2]) return false;
  Point2 q[3];
  for (int k = 0; k < 3; ++k) {
    q[k] = drop_axis(plc.point(v[k]), facet.drop_axis);
    if (!std::isfinite(q[k][0]) || !std::isfinite(q[k][1])) return false;
  }
  const double o = predicates::orient2d(q[0].data(), q[1].data(), q[2].data());
  if (o == 0) return false;
  if (o < 0) std::swap(v[1], v[2]);
  out.push_back(FacetTriangle{{v[0], v[1], v[2]}, f});
  return true;
}

}  // namespace

std::vector<FacetTriangle> facet_triangles(const Plc& plc) {
  std::vector<FacetTriangle> out;
  for (std::size_t f = 0; f < plc.facets.size(); ++f) {
    const PlcFacet& facet = plc.facets[f];
    if (lone_triangle(plc, facet, static_cast<int>(f), out)) continue;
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
