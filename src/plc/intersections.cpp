#include "plc/intersections.h"

#include <algorithm>
#include <string>

#include "plc/box_tree.h"
#include "plc/triangle_intersection.h"
#include "tetmesh/error.h"

namespace tetmesh::plc {

std::vector<Intersection> find_intersections(const double* points, std::size_t num_points,
                                             const std::vector<FacetTriangle>& triangles,
                                             std::size_t max_reports) {
  for (const FacetTriangle& t : triangles)
    for (int v : t.v)
      if (v < 0 || static_cast<std::size_t>(v) >= num_points)
        throw Error(ErrorKind::Internal, "find_intersections: triangle corner " +
                                             std::to_string(v) + " is not one of " +
                                             std::to_string(num_points) + " points");
  auto corner = [points](int v) { return points + 3 * static_cast<std::size_t>(v); };
  std::vector<Box> boxes(triangles.size());
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const FacetTriangle& t = triangles[i];
    boxes[i] = Box::around({corner(t.v[0]), corner(t.v[1]), corner(t.v[2])});
  }
  BoxTree tree(boxes);

  // Every overlapping pair once, tested as (lower index, higher index); the hits are then put
  // in increasing order, so the answer does not depend on the tree's layout. With max_reports,
  // only the smallest pairs so far are kept (at most twice max_reports at any time).
  struct Hit {
    int a, b;
    TriangleContact contact;
    bool operator<(const Hit& o) const { return a != o.a ? a < o.a : b < o.b; }
  };
  std::vector<Hit> hits;
  auto keep_smallest = [&hits, max_reports] {
    std::sort(hits.begin(), hits.end());
    if (max_reports != 0 && hits.size() > max_reports) hits.resize(max_reports);
  };
  tree.for_each_overlapping_pair([&](int i, int j) {
    if (triangles[i].facet == triangles[j].facet) return;
    if (i > j) std::swap(i, j);
    const FacetTriangle& a = triangles[i];
    const FacetTriangle& b = triangles[j];
    const double* p[3] = {corner(a.v[0]), corner(a.v[1]), corner(a.v[2])};
    const double* q[3] = {corner(b.v[0]), corner(b.v[1]), corner(b.v[2])};
    const TriangleContact contact = triangle_contact(p, a.v, q, b.v);
    if (contact == TriangleContact::None) return;
    hits.push_back({i, j, contact});
    if (max_reports != 0 && hits.size() >= 2 * max_reports) keep_smallest();
  });
  keep_smallest();
  std::vector<Intersection> found;
  found.reserve(hits.size());
  for (const Hit& h : hits) found.push_back({h.a, h.b, to_string(h.contact)});
  return found;
}

}  // namespace tetmesh::plc
