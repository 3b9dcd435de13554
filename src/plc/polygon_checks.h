// The checks one facet polygon must pass, each throwing a one-line Error{Input} that names the
// facet and polygon (numbered from first_number) and the points (input numbers).
#pragma once

#include <vector>

#include "plc/merge_points.h"
#include "tetmesh/mesh_data.h"

namespace tetmesh::plc {

struct PolygonRef {
  int facet = 0, polygon = 0, first_number = 0;
  const FacetSources* sources = nullptr;  // where the facet was read (messages), or none
};

// The polygon's corners as merged vertex ids. Refuses an index out of range, a corner given
// twice, an edge whose ends were merged (zero length) and two other corners that were merged.
std::vector<int> polygon_vertices(const std::vector<int>& corners, const MergedPoints& merged,
                                  const PolygonRef& ref);

// A polygon of 3 or more corners whose corners are all collinear has zero area (exact).
void check_polygon_area(const std::vector<double>& points, const std::vector<int>& polygon,
                        const PolygonRef& ref);

// Refuses a polygon touching itself in its facet's projection (dropping axis): a corner on an
// edge it does not bound, or two edges without a common corner crossing. Exact orient2d.
void check_polygon_simple(const std::vector<double>& points, const std::vector<int>& polygon,
                          int axis, const MergedPoints& merged, const PolygonRef& ref);

}  // namespace tetmesh::plc
