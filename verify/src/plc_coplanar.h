// Exactly coplanar facets that the mesher merged (tetmesh -p by default, TetGen without -M):
// their shared edge is no longer a segment and mesh faces may cross it, while the boundary still
// covers exactly the input surface. Used by build_plc_facets only.
//
// Two facets join one group across an edge when (all exact, as src/plc/merge_coplanar.h states
// the mesher's rule; this is an independent implementation of that statement):
//   * the edge (by exact end point coordinates) is an edge of exactly these two facets and of no
//     other polygon (an edge in 3 or more facets stays a segment);
//   * each facet is one polygon of at least 3 corners without facet holes, and its points are
//     not all collinear;
//   * they carry the same marker (or the input has none);
//   * every point of one is exactly on the other's plane (exact orient3d);
//   * they lie on opposite sides of the edge (the sign of each polygon's exact signed area in
//     the common projection, times the direction in which it runs along the edge).
// Groups are the connected sets of facets so joined. A group's region is the union of its
// members: the constrained triangulation of the edges that are not between two members, whose
// triangles are in the region when their centroid is inside or on the border of some member.
#pragma once

#include "plc_facets.h"

namespace tetverify {

// Fills plc.coplanar_group, coplanar_groups, group_regions, group_perimeter and dropped_edges
// from the input alone (plc.regions must be built). With `merge` false every facet stays alone.
void find_coplanar_groups(Context& ctx, PlcFacets& plc, bool merge);

// Whether the polygon edge between input points a and b lies between two members of a group.
bool is_dropped_edge(Context& ctx, const PlcFacets& plc, int a, int b);

}  // namespace tetverify
