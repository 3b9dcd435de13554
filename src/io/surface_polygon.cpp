#include "io/surface_polygon.h"

#include <algorithm>

#include "tetmesh/error.h"

namespace tetmesh::io {

int checked_vertex(long long corner, std::size_t num_points, int first_number,
                   const DescribeItem& describe) {
  if (corner < 0 || static_cast<unsigned long long>(corner) >= num_points) {
    throw Error(ErrorKind::Input, describe() + " refers to vertex " +
                                      std::to_string(corner + first_number) + "; only " +
                                      std::to_string(num_points) + " vertices exist");
  }
  return static_cast<int>(corner);
}

std::vector<int> make_polygon(const std::vector<long long>& corners, std::size_t num_points,
                              int first_number, const DescribeItem& describe) {
  std::vector<int> polygon;
  polygon.reserve(corners.size());
  for (long long c : corners) {
    int v = checked_vertex(c, num_points, first_number, describe);
    if (polygon.empty() || polygon.back() != v) polygon.push_back(v);
  }
  while (polygon.size() > 1 && polygon.front() == polygon.back()) polygon.pop_back();

  // After dropping repeats, neighbours differ: a third distinct corner is any corner that is
  // neither of the first two.
  bool enough = polygon.size() >= 3 && std::any_of(polygon.begin() + 2, polygon.end(), [&](int v) {
                  return v != polygon[0] && v != polygon[1];
                });
  if (!enough) {
    std::string list;
    for (std::size_t i = 0; i < corners.size() && i < 8; ++i)
      list += (i ? " " : "") + std::to_string(corners[i] + first_number);
    if (corners.size() > 8) list += " ...";
    throw Error(ErrorKind::Input, describe() + " has fewer than 3 distinct corners (" + list + ")");
  }
  return polygon;
}

void install_surface(MeshData& m, std::vector<double>&& points, std::vector<Facet>&& facets,
                     FacetSources&& sources) {
  m.first_number = 0;
  m.points = std::move(points);
  m.num_point_attributes = 0;
  m.point_attributes.clear();
  m.point_markers.clear();
  m.facets = std::move(facets);
  m.facet_markers.clear();
  m.facet_sources = std::move(sources);
}

}  // namespace tetmesh::io
