#include "plc/loose_points.h"

#include <algorithm>

#include "plc/box_tree.h"
#include "plc/projection.h"
#include "predicates/predicates.h"

namespace tetmesh::plc {

std::size_t adopt_loose_points(Plc& plc, const std::vector<FacetTriangle>& triangles) {
  const std::size_t nv = plc.num_vertices();
  std::vector<char> in_facet(nv, 0);
  for (const PlcFacet& f : plc.facets)
    for (const auto& poly : f.polygons)
      for (int v : poly) in_facet[static_cast<std::size_t>(v)] = 1;
  std::vector<int> loose;
  for (std::size_t v = 0; v < nv; ++v)
    if (!in_facet[v]) loose.push_back(static_cast<int>(v));
  if (loose.empty() || triangles.empty()) return 0;

  std::vector<Box> boxes;
  boxes.reserve(triangles.size());
  for (const FacetTriangle& t : triangles)
    boxes.push_back(Box::around({plc.point(t.v[0]), plc.point(t.v[1]), plc.point(t.v[2])}));
  const BoxTree tree(boxes);
  std::size_t adopted = 0;
  for (int v : loose) {
    const double* p = plc.point(v);
    const Box query = Box::around({p});
    int facet = -1;
    tree.for_each_overlap(query, [&](int i) {
      if (facet >= 0) return;
      const FacetTriangle& t = triangles[static_cast<std::size_t>(i)];
      const double* a = plc.point(t.v[0]);
      const double* b = plc.point(t.v[1]);
      const double* c = plc.point(t.v[2]);
      if (predicates::orient3d(a, b, c, p) != 0) return;
      const int axis = plc.facets[static_cast<std::size_t>(t.facet)].drop_axis;
      // Inside the closed triangle in the facet's exact projection, whichever its orientation.
      const double s0 = orient2d_dropped(a, b, p, axis);
      const double s1 = orient2d_dropped(b, c, p, axis);
      const double s2 = orient2d_dropped(c, a, p, axis);
      const bool inside = (s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0);
      if (inside) facet = t.facet;
    });
    if (facet < 0) continue;
    plc.facets[static_cast<std::size_t>(facet)].polygons.push_back({v});
    ++adopted;
  }
  return adopted;
}

}  // namespace tetmesh::plc
