// Filling a polyhedral cavity with tets: the Delaunay tetrahedralization of the cavity's
// vertices, kept where it lies inside the cavity's boundary (facet recovery by cavity
// retriangulation, cavity_recovery.cpp; Si and Gaertner 2005).
//
// The cavity is given by its boundary: a closed surface made of oriented triangles, each listed
// so that (triangle, a point inside the cavity) is a positive tet (the kFaceCorners convention
// of tet_mesh.h: normals point inward), and of a flexible part (the facet region being
// recovered) whose triangulation the fill may choose: `on_region` tells whether a triangle of
// cavity vertices lies on it. The fill succeeds when every listed triangle is a face of the
// Delaunay tetrahedralization of `vertices`; the tets reached from their inner sides without
// crossing a listed triangle or one on the region are then the fill, checked exactly: they
// never reach the convex hull, and no listed triangle has one of them on its outer side. The
// caller checks that the region faces reached (`region_faces`) triangulate the region; with
// the positivity of Delaunay tets (on the same doubles) that makes the fill a
// tetrahedralization of exactly the cavity.
#pragma once

#include <array>
#include <functional>
#include <vector>

#include "cdt/cdt_mesh.h"
#include "delaunay/build_delaunay.h"

namespace tetmesh::cdt {

struct CavityFill {
  bool ok = false;
  std::vector<std::array<VertexId, 4>> tets;  // when ok: positive tets (mesh vertex ids)
  std::vector<int> missing;  // boundary triangles (indices) that are not Delaunay faces
  // When ok: the faces of the fill on the region, oriented from the fill's side (inward).
  std::vector<std::array<VertexId, 3>> region_faces;
};

// `vertices`: every vertex of the cavity (on its boundary or strictly inside), distinct.
// A cavity with one vertex off the region (most of them) is filled faster by cone_fill.
// `builder` (may be null: a builder for this call alone) makes the Delaunay tetrahedralization;
// one builder for many fills saves mapping a new mesh for each.
CavityFill fill_cavity(const CdtMesh& mesh, const std::vector<VertexId>& vertices,
                       const std::vector<std::array<VertexId, 3>>& boundary,
                       const std::function<bool(const std::array<VertexId, 3>&)>& on_region,
                       delaunay::DelaunayBuilder* builder = nullptr);

// A cavity with one vertex `apex` off the region: the cone from it over `base_up`, a
// triangulation of the region (triangles oriented towards the upper side; `below`: the cavity
// is under the facet, so they are turned to face it). Ok when every cone tet is positive and
// their outer faces are exactly `boundary` (inward, as fill_cavity takes it); then
// region_faces is the base, oriented into the cavity. No Delaunay build, no `missing`.
CavityFill cone_fill(const CdtMesh& mesh, VertexId apex,
                     const std::vector<std::array<VertexId, 3>>& base_up, bool below,
                     const std::vector<std::array<VertexId, 3>>& boundary);

}  // namespace tetmesh::cdt
