// tetverify::verify_mesh — independent checks of a tetrahedral mesh on CGAL's exact kernels.
//
// Inputs
//   mesh   the mesh to check (tetmesh::MeshData, 0-based): points (3 per point), tets (4 or 10
//          corners; only the first 4 are used), optional trifaces and neighbors (4 per tet,
//          neighbour k opposite corner k, -1 on the boundary).
//   input  the input the mesh was made from, or nullptr. When it has no facets it is a point
//          set: the domain is its convex hull. nullptr means "the mesh's own points are the
//          input point set" (the usual case for `tetgen file.node` outputs).
//   req    which check groups to run and their bounds.
// Output
//   One CheckResult per check, in a fixed order (see docs/verification.md for what each proves):
//   validity  indices, orientation, face_sharing, closed_boundary, neighbors, trifaces, volume
//   delaunay  delaunay, vertex_set, convex_hull, cgal_identity           (req.delaunay)
//   plc       conformity, segments, face_markers       (PLC input and req.plc_conformity)
//   -Y        boundary_steiner                         (PLC input and req.boundary_steiner)
//   cdt       constrained_delaunay                     (PLC input and req.cdt)
//   regions   regions, holes                           (PLC input and req.regions)
//   delaunay  (point sets only)
//   quality   radius_edge (req.max_radius_edge > 0), max_volume (req.max_volume > 0)
//   bounds    tet_volume_bounds, region_volume, facet_area, segment_length (req.size_bounds)
// Conventions
//   A tet (a, b, c, d) is positive when d lies on the positive side of the plane through a, b, c
//   (CGAL::orientation == POSITIVE, i.e. det(b-a, c-a, d-a) > 0). Debian's tetgen 1.6 writes
//   positive tets; every tet must be positive.
// Never throws for a broken mesh (that is a failed check; a mesh point that is not a finite
// number gives the one failed check "coordinates"). Throws tetmesh::Error{Input} for an input
// that refers to points it lacks or has non-finite coordinates, for a mesh or input point with
// a coordinate beyond 1e30 in magnitude ("coordinates too large to verify: ..."; the rounded
// measures and interval filters would overflow), and std::bad_alloc.
// PLC input: `input` has facets (polygons of point indices into input->points, facet holes),
// optionally facet_markers, holes, regions and .var constraints. Mesh vertices are matched to
// input points by exact coordinates, so the mesh may number its points differently.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "tetmesh/mesh_data.h"
#include "tetverify/check_result.h"

namespace tetverify {

struct VerifyRequest {
  bool validity = true;        // the structural checks and the exact volume
  bool delaunay = false;       // Delaunay checks for a point-set input
  // PLC inputs (-p). tetmesh -C: plc_conformity; -CC adds cdt (not after -q: TetGen optimises
  // -q meshes by flips, so they are not constrained Delaunay); -A: regions; -AA: regions and
  // region_attribute_mode = 2.
  bool plc_conformity = true;     // conformity, segments, face_markers
  bool cdt = false;               // constrained_delaunay
  // -Y (1) / -YY (2): boundary_steiner, no Steiner point (a vertex at no input point) on a
  // face or segment edge of a facet bounding the domain (-Y) or of any facet (-YY).
  int boundary_steiner = 0;
  bool regions = false;           // regions, holes
  int region_attribute_mode = 0;  // 2 (-AA): every region has a distinct nonzero attribute
  bool size_bounds = false;       // .vol per-tet, region (-a), .var facet area / segment length
  // Steiner points (mesh vertices at no input point's exact coordinates) on facets and
  // segments are rounded doubles: they may lie off their facet or segment by at most
  // steiner_ulps ulps of the largest |coordinate| of the input's bounding box (measured on
  // Debian tetgen -pM meshes: at most 0.25 ulp; docs/verification.md). Input points stay exact.
  double steiner_ulps = 8;
  // tetcheck --tolerance T (> 0): every point, input or Steiner, may lie T * (the input's
  // bounding-box diagonal) off its facet or segment; facets planar only within that distance
  // are accepted, and adjacent nearly coplanar facets whose shared edge the mesh dropped
  // count as merged (TetGen without -M). Areas and volume are then compared within bounds.
  double tolerance = 0;
  // Exactly coplanar edge-adjacent facets with one marker lie on opposite sides of an edge
  // that no other facet has: the mesher may merge them (tetmesh -p, TetGen -p; -M turns it
  // off), so the edge need not be a segment and faces may cross it. True: such facets are
  // checked as one (their union covered exactly, the edge not required); false (-M meshes):
  // every facet and edge on its own.
  bool merge_coplanar = true;
  // Names of the checks to run and report (tetcheck --checks); empty: all that the flags
  // above select. indices and orientation always run first (the others rely on them) but are
  // reported only when named.
  std::vector<std::string> checks;
  double max_radius_edge = 0;  // q: radius-edge ratio bound, compared exactly; <= 0: off
  double max_volume = 0;       // a: tet volume bound, compared exactly; <= 0: off
  std::size_t max_offenders = 10;  // offenders kept per check
};

std::vector<CheckResult> verify_mesh(const tetmesh::MeshData& mesh, const tetmesh::MeshData* input,
                                     const VerifyRequest& req);

}  // namespace tetverify
