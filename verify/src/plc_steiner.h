// Steiner points and tolerances for the PLC facts (plc_facets.h): which mesh vertices are
// Steiner points, how far off their facet or segment they may lie, and (with a tolerance)
// which facets the mesher merged. Used by build_plc_facets only.
#pragma once

#include "plc_facets.h"

namespace tetverify {

// Sets plc.steiner, num_steiner, scale, tolerant and bound from the request:
// bound = steiner_ulps * ulp(scale), or with a tolerance the larger of that and
// tolerance * (diagonal of the input points' bounding box).
void set_steiner_bound(Context& ctx, PlcFacets& plc);

// With a tolerance: a segment the mesh does not cover, all of whose facets (the facets that
// have the same edge) are coplanar within plc.bound, lies between facets the mesher merged:
// those facets join one group (plc.merge_group, plc.merged) and the segment is marked merged;
// exact groups (plc_coplanar.h) join as wholes. Without a tolerance merge_group holds the exact
// groups only.
void find_merged_facets(const Context& ctx, PlcFacets& plc);

}  // namespace tetverify
