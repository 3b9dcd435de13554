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

  std::vector<Intersection> found;
  std::vector<int> candidates;
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const FacetTriangle& a = triangles[i];
    candidates.clear();
    tree.for_each_overlap(boxes[i], [&](int j) {
      if (static_cast<std::size_t>(j) > i && triangles[j].facet != a.facet) candidates.push_back(j);
    });
    // Pairs in increasing order whatever the tree's layout, so max_reports cuts the same list.
    std::sort(candidates.begin(), candidates.end());
    const double* p[3] = {corner(a.v[0]), corner(a.v[1]), corner(a.v[2])};
    for (int j : candidates) {
      const FacetTriangle& b = triangles[j];
      const double* q[3] = {corner(b.v[0]), corner(b.v[1]), corner(b.v[2])};
      TriangleContact contact = triangle_contact(p, a.v, q, b.v);
      if (contact == TriangleContact::None) continue;
      found.push_back({static_cast<int>(i), j, to_string(contact)});
      if (max_reports != 0 && found.size() >= max_reports) return found;
    }
  }
  return found;
}

}  // namespace tetmesh::plc
