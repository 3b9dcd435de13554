// Checks one face read from a surface or mesh file and turns it into a facet polygon.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "tetmesh/mesh_data.h"

namespace tetmesh::io {

// Names the item for messages, e.g. "x.off:12: face 3"; called only when there is an error, so
// readers pay nothing for messages on good input.
using DescribeItem = std::function<std::string()>;

// `corners` are 0-based vertex indices as read (any value, even negative or huge). Throws
// Error{Input} "<item> refers to vertex 40; only 8 vertices exist" for an index out of range
// (printed in the file's own numbering, `first_number`), and "<item> has fewer than 3 distinct
// corners" for a degenerate face. Consecutive repeats (a quad written as "0 1 2 2") are
// dropped, since a zero-length polygon edge means nothing to the mesher.
std::vector<int> make_polygon(const std::vector<long long>& corners, std::size_t num_points,
                              int first_number, const DescribeItem& describe);

// The same index check for one corner of a non-polygon item (edge, tetrahedron).
int checked_vertex(long long corner, std::size_t num_points, int first_number,
                   const DescribeItem& describe);

// Replaces the points and facets of `m` with a surface read from a file numbered from 0 that has
// no point attributes, point markers or facet markers (OFF, PLY, STL); `sources` says where each
// facet was read.
void install_surface(MeshData& m, std::vector<double>&& points, std::vector<Facet>&& facets,
                     FacetSources&& sources);

}  // namespace tetmesh::io
