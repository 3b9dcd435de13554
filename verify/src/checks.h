// The individual checks; verify_mesh() runs them in this order (later checks reuse what
// earlier ones stored in the Context). Each file check_<name>.cpp holds one group.
#pragma once

#include <cstdio>
#include <string>

#include "context.h"
#include "tetverify/check_result.h"

namespace tetverify {

// Shared by the checks' messages: x with `digits` significant digits ("%g" style).
inline std::string number_text(double x, int digits = 9) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

// Counts of local_delaunay_faces().
struct LocalDelaunayCounts {
  long long tested = 0, cospherical = 0, skipped_not_positive = 0, constraints = 0;
};

// The exact local Delaunay test of every interior face whose two tets are positive (the apex of
// one strictly inside the other's circumsphere is an offender, its message starting with
// `failure`). With `plc`, faces on input facets are constraints and are only counted.
// Used by delaunay (check_delaunay.cpp) and constrained_delaunay (check_cdt.cpp).
LocalDelaunayCounts local_delaunay_faces(Context& ctx, Offenders& out, const std::string& failure,
                                         const PlcFacets* plc);

// Screens run before everything else (check_inputs.cpp): "coordinates" fails when a mesh point
// is not finite (the caller then runs nothing else); check_input_plc throws Error{Input} when
// the input refers to points it lacks or has non-finite coordinates.
CheckResult check_finite_points(const tetmesh::MeshData& mesh, std::size_t max_offenders);
void check_input_plc(const tetmesh::MeshData& input);

// validity (check_indices.cpp, check_orientation.cpp, check_faces.cpp, check_boundary.cpp,
// check_volume.cpp)
CheckResult check_indices(Context& ctx);
CheckResult check_orientation(Context& ctx);
CheckResult check_face_sharing(Context& ctx);
CheckResult check_closed_boundary(Context& ctx);
CheckResult check_neighbors(Context& ctx);
CheckResult check_trifaces(Context& ctx);
CheckResult check_volume(Context& ctx);

// Delaunay for point sets (check_delaunay.cpp, check_hull.cpp)
CheckResult check_delaunay(Context& ctx);
CheckResult check_vertex_set(Context& ctx);
CheckResult check_convex_hull(Context& ctx);
CheckResult check_cgal_identity(Context& ctx);

// quality (check_quality.cpp)
CheckResult check_radius_edge(Context& ctx);
CheckResult check_max_volume(Context& ctx);

// PLC inputs (check_conformity.cpp, check_cdt.cpp, check_regions.cpp, check_markers.cpp,
// check_bounds.cpp)
CheckResult check_conformity(Context& ctx);
CheckResult check_segments(Context& ctx);
CheckResult check_face_markers(Context& ctx);
CheckResult check_constrained_delaunay(Context& ctx);
CheckResult check_regions(Context& ctx);
CheckResult check_holes(Context& ctx);
CheckResult check_tet_volume_bounds(Context& ctx);
CheckResult check_region_volume(Context& ctx);
CheckResult check_facet_area(Context& ctx);
CheckResult check_segment_length(Context& ctx);
// -Y / -YY (check_boundary_steiner.cpp)
CheckResult check_boundary_steiner(Context& ctx);

}  // namespace tetverify
