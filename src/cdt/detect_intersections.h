// -d: lists the intersecting facets of a PLC instead of meshing it (TetGen's -pd diagnosis).
#pragma once

#include "tetmesh/mesh_data.h"
#include "tetmesh/options.h"
#include "tetmesh/tetrahedralize.h"

namespace tetmesh::cdt {

// Inputs: the PLC in `in` (points and facets, as read from .poly .smesh .off .ply .stl .mesh).
// Output: a MeshData with no tets holding every input point (with its attributes and markers)
// and, as trifaces, each facet triangle that intersects a triangle of another facet, once, in
// the input's point numbering (0-based); triface_markers are their facets' markers (0 when
// the input has none). No trifaces means nothing intersects.
// `log` gets one block per intersecting pair of triangles, facets and corners numbered as in
// the file (from first_number):
//     "  Facet #2 intersects facet #9 at triangles: (bar.poly:14, bar.poly:28)"
//     "    (   5,    8,    6) and (   9,   14,   10)"
// (the places from in.facet_sources, after TetGen's line; left out when unknown),
// then "!! Found N pairs of faces are intersecting." or "No faces are intersecting.".
// Throws Error{Input} for what build_plc refuses (bad index, degenerate polygon, not planar).
MeshData detect_intersections(const Options& options, const MeshData& in, const LogSink& log);

}  // namespace tetmesh::cdt
