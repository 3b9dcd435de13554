// Taking one Steiner point p back out of a segment or facet (-Y / -YY, suppress_steiner.h).
//
// Method. The subfaces around p form fans, one per facet side: a closed fan for a point inside
// a facet, a fan from a to b for a point splitting subsegments a-p and p-b. Each fan's outline
// is re-triangulated without p in its facet's plane (the best ear first), so the facet keeps
// its exact area and segment a-b becomes one edge again. The fans cut p's star (the tets around
// it) into sectors, the parts between two fans. Each sector is then re-filled as a cone over
// its boundary (the faces of its tets opposite p, plus the new fan triangles facing it):
//  - from one of its own boundary vertices, when every cone tet is positive (no new point);
//  - from the ghost vertex, when the sector is outside the convex hull and the new hull faces
//    stay locally convex;
//  - else from a new point q inside the sector: p moved off the facets into the sector, along
//    the sum of the fans' inward normals, by the largest of a few step lengths whose cone is
//    positive. q is an interior Steiner point (a PLC face is never split by it).
// Every cone tet is checked positive exactly on the double coordinates, so the mesh stays a
// valid tetrahedralization; nothing changes unless every sector succeeds.
#pragma once

#include <cstddef>
#include <string>

#include "cdt/cdt_mesh.h"
#include "cdt/recovery.h"
#include "plc/plc.h"

namespace tetmesh::cdt {

struct VertexRemoval {
  bool removed = false;
  std::size_t volume_points = 0;  // interior Steiner points it added
  std::string why;                // when not removed
};

// Ears peeled off one part of the star at most, before a new point is tried (fill_sector).
constexpr int kDefaultEars = 8;

// p: a Steiner point of kind OnSegment or OnFacet, with every subface marked (after
// Recovery::run()). More ears than the default can fill a thin part of the star that no point
// sees (suppress_steiner.cpp tries that last).
VertexRemoval remove_boundary_vertex(CdtMesh& mesh, const plc::Plc& plc, Recovery& recovery,
                                     VertexId p, int max_ears = kDefaultEars);

// p: an interior Steiner point that such a removal added. Removed when one corner of its star
// sees the whole star, or what is left of it after peeling at most max_ears ears (the star is
// then re-filled by those ears and a cone from that corner); else kept.
VertexRemoval remove_interior_vertex(CdtMesh& mesh, const plc::Plc& plc, Recovery& recovery,
                                     VertexId p, int max_ears = kDefaultEars);

}  // namespace tetmesh::cdt
